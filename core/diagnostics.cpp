#include "core/diagnostics.h"

#include <algorithm>
#include <map>

namespace hanim {

const char* severityName(Severity s) {
  switch (s) {
    case Severity::Note:
      return "note";
    case Severity::Warning:
      return "warning";
    case Severity::Error:
      return "error";
  }
  return "error";
}

std::string Diagnostic::format() const {
  std::string r;
  if (!file.empty()) {
    r += file;
    if (line > 0) {
      r += ':' + std::to_string(line);
      if (column > 0) r += ':' + std::to_string(column);
    }
    r += ": ";
  }
  r += severityName(severity);
  r += ": ";
  r += message;
  if (!rule.empty()) r += " [" + rule + "]";
  return r;
}

Diagnostic& Diagnostics::add(Severity s, std::string file, int line, int column, std::string message,
                             std::string rule) {
  checkRuleId(rule);
  items.push_back(Diagnostic{s, std::move(file), line, column, std::move(message), std::move(rule), {}, {}});
  return items.back();
}

size_t Diagnostics::count(Severity s) const {
  size_t n = 0;
  for (const Diagnostic& d : items) n += d.severity == s;
  return n;
}

void Diagnostics::append(const Diagnostics& other) {
  items.insert(items.end(), other.items.begin(), other.items.end());
}

void Diagnostics::sortByPlace(const std::string& mainFile) {
  std::map<std::string, size_t> rank{{mainFile, 0}, {std::string(), 0}};
  for (const Diagnostic& d : items) rank.emplace(d.file, rank.size());
  std::stable_sort(items.begin(), items.end(), [&](const Diagnostic& a, const Diagnostic& b) {
    const size_t ra = rank[a.file], rb = rank[b.file];
    if (ra != rb) return ra < rb;
    if (a.line != b.line) return a.line < b.line;
    return a.column < b.column;
  });
}

std::string Diagnostics::format() const {
  std::string r;
  for (const Diagnostic& d : items) r += d.format() + '\n';
  return r;
}

}  // namespace hanim
