#include "core/diagnostics.h"

#include <algorithm>
#include <map>

namespace hanim {

namespace {

/// The length of the well-formed UTF-8 sequence at text[i], or 0 (RFC 3629: no overlong forms,
/// no surrogates, nothing beyond U+10FFFF).
size_t sequenceAt(std::string_view t, size_t i) {
  const auto b = [&](size_t k) { return uint8_t(t[i + k]); };
  const uint8_t c = b(0);
  if (c < 0x80) return 1;
  const size_t left = t.size() - i;
  const auto cont = [&](size_t k) { return k < left && (b(k) & 0xC0) == 0x80; };
  if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    if (!cont(1) || !cont(2)) return 0;
    if ((c == 0xE0 && b(1) < 0xA0) || (c == 0xED && b(1) >= 0xA0)) return 0;
    return 3;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    if (!cont(1) || !cont(2) || !cont(3)) return 0;
    if ((c == 0xF0 && b(1) < 0x90) || (c == 0xF4 && b(1) >= 0x90)) return 0;
    return 4;
  }
  return 0;
}

}  // namespace

std::string validUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const size_t n = sequenceAt(text, i);
    if (n == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

std::string inputExcerpt(std::string_view text, size_t maxBytes) {
  size_t end = 0;
  while (end < text.size()) {
    const size_t n = std::max<size_t>(sequenceAt(text, end), 1);
    if (end + n > maxBytes) break;
    end += n;
  }
  return validUtf8(text.substr(0, end));
}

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
