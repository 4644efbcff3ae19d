#include "core/diagnostics.h"

namespace hanim {

const char* severityName(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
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

Diagnostic& Diagnostics::add(Severity s, std::string file, int line, int column, std::string message, std::string rule) {
  items.push_back(Diagnostic{s, std::move(file), line, column, std::move(message), std::move(rule), {}, {}});
  return items.back();
}

size_t Diagnostics::count(Severity s) const {
  size_t n = 0;
  for (const Diagnostic& d : items) n += d.severity == s;
  return n;
}

void Diagnostics::append(const Diagnostics& other) { items.insert(items.end(), other.items.begin(), other.items.end()); }

std::string Diagnostics::format() const {
  std::string r;
  for (const Diagnostic& d : items) r += d.format() + '\n';
  return r;
}

}  // namespace hanim
