// Start tags in the source text. libxml2 gives an element the line where its start tag *ends*, so a
// tag written over several lines (JoeHAnimKick1a.x3d) would point at its last attribute and get no
// column; diagnostics and the fixer want the '<'.
#pragma once

#include "core/xml_document.h"

#include <string>
#include <vector>

namespace hanim::validate {

class SourceLocator {
 public:
  explicit SourceLocator(const XmlDocument& doc);
  /// Offset of the '<' of e's start tag in doc.text(), or std::string::npos.
  size_t startTag(const xmlNode* e) const;
  /// 1-based line and column of that '<' (0, 0 when not found).
  std::pair<int, int> lineColumn(const xmlNode* e) const;

 private:
  const XmlDocument& doc_;
  std::vector<size_t> lineStarts_;
};

}  // namespace hanim::validate
