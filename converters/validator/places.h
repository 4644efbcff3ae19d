// Start tags in the source text, as offsets for the fixer's byte-preserving edits. XmlDocument puts
// lineOf()/columnOf() at the '<' of a start tag, also one written over several lines
// (JoeHAnimKick1a.x3d); the search back from the reported line below is only reached where it
// cannot (documents past 65535 lines, where libxml2's line of the tag's end is kept).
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
