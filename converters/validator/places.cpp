#include "converters/validator/places.h"

#include <algorithm>

namespace hanim::validate {

namespace {
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
}  // namespace

SourceLocator::SourceLocator(const XmlDocument& doc) : doc_(doc) {
  lineStarts_.push_back(0);
  const std::string& t = doc.text();
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] == '\n') lineStarts_.push_back(i + 1);
}

size_t SourceLocator::startTag(const xmlNode* e) const {
  const std::string& text = doc_.text();
  const int line = lineOf(e);
  if (!e || e->doc != doc_.get() || line <= 0 || size_t(line) > lineStarts_.size()) return std::string::npos;
  if (const int col = doc_.columnOf(e); col > 0) return lineStarts_[line - 1] + col - 1;
  // Search back from the end of the reported line: no '<' can occur inside the tag itself.
  const std::string open = "<" + std::string(reinterpret_cast<const char*>(e->name));
  size_t end = size_t(line) < lineStarts_.size() ? lineStarts_[line] : text.size();
  while (end > 0) {
    const size_t p = text.rfind(open, end - 1);
    if (p == std::string::npos) return p;
    const char after = p + open.size() < text.size() ? text[p + open.size()] : ' ';
    if (isSpace(after) || after == '>' || after == '/') return p;
    end = p;
  }
  return std::string::npos;
}

std::pair<int, int> SourceLocator::lineColumn(const xmlNode* e) const {
  const size_t p = startTag(e);
  if (p == std::string::npos) return {0, 0};
  const auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), p);
  const size_t line = size_t(it - lineStarts_.begin());
  return {int(line), int(p - lineStarts_[line - 1]) + 1};
}

}  // namespace hanim::validate
