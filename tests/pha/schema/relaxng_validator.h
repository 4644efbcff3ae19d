// The PHA schema (pha/schema/pha.rng, pha-spec R10.15) as the tests use it: libxml2's RELAX NG
// validator, compiled once, judging parsed documents.
#pragma once

#include <libxml/tree.h>

#include <string>
#include <vector>

namespace hanim::pha::test {

/// The verdict on one document: valid, or the validator's messages ("line N: message").
struct SchemaVerdict {
  bool valid = false;
  std::vector<std::string> messages;
  /// The messages, one per line.
  std::string text() const;
};

/// The path of the committed schema in the source tree.
std::string phaSchemaPath();

/// Validates `doc` against the schema at `schemaPath` (compiled on first use and kept; a schema
/// that does not compile fails the calling test with the compiler's messages).
SchemaVerdict validateWithSchema(xmlDoc* doc, const std::string& schemaPath = phaSchemaPath());

}  // namespace hanim::pha::test
