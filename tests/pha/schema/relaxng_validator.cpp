#include "tests/pha/schema/relaxng_validator.h"

#include <gtest/gtest.h>
#include <libxml/relaxng.h>

#include <map>
#include <memory>

namespace hanim::pha::test {

namespace {

// libxml2 changed the error callback's parameter from xmlErrorPtr to const xmlError*; a generic
// lambda converts to whichever the headers declare.
constexpr auto collectMessage = [](void* user, auto* error) {
  if (!error || !error->message) return;
  std::string message = error->message;
  while (!message.empty() && message.back() == '\n') message.pop_back();
  static_cast<std::vector<std::string>*>(user)->push_back("line " + std::to_string(error->line) + ": " + message);
};

struct CompiledSchema {
  xmlRelaxNGPtr schema = nullptr;
  std::vector<std::string> messages;  ///< why it did not compile
  ~CompiledSchema() {
    if (schema) xmlRelaxNGFree(schema);
  }
};

const CompiledSchema& compiled(const std::string& path) {
  static std::map<std::string, std::unique_ptr<CompiledSchema>> cache;
  std::unique_ptr<CompiledSchema>& entry = cache[path];
  if (!entry) {
    entry = std::make_unique<CompiledSchema>();
    xmlRelaxNGParserCtxtPtr parser = xmlRelaxNGNewParserCtxt(path.c_str());
    xmlRelaxNGSetParserStructuredErrors(parser, collectMessage, &entry->messages);
    entry->schema = xmlRelaxNGParse(parser);
    xmlRelaxNGFreeParserCtxt(parser);
  }
  return *entry;
}

}  // namespace

std::string SchemaVerdict::text() const {
  std::string r;
  for (const std::string& m : messages) r += m + "\n";
  return r;
}

std::string phaSchemaPath() { return std::string(HANIM_SOURCE_DIR) + "/pha/schema/pha.rng"; }

SchemaVerdict validateWithSchema(xmlDoc* doc, const std::string& schemaPath) {
  SchemaVerdict verdict;
  const CompiledSchema& c = compiled(schemaPath);
  if (!c.schema) {
    std::string why;
    for (const std::string& m : c.messages) why += m + "\n";
    ADD_FAILURE() << schemaPath << " does not compile as RELAX NG:\n" << why;
    verdict.messages = c.messages;
    return verdict;
  }
  xmlRelaxNGValidCtxtPtr validator = xmlRelaxNGNewValidCtxt(c.schema);
  xmlRelaxNGSetValidStructuredErrors(validator, collectMessage, &verdict.messages);
  verdict.valid = xmlRelaxNGValidateDoc(validator, doc) == 0;
  xmlRelaxNGFreeValidCtxt(validator);
  return verdict;
}

}  // namespace hanim::pha::test
