#include "pha/name_syntax.h"

#include <algorithm>
#include <numeric>

namespace hanim::pha {

namespace {
bool isStart(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool isPart(char c) { return isStart(c) || (c >= '0' && c <= '9') || c == '-'; }
}  // namespace

bool isNameComponent(std::string_view s) {
  if (s.empty() || !isStart(s[0])) return false;
  return std::all_of(s.begin() + 1, s.end(), isPart);
}

std::vector<std::string> splitDotted(std::string_view s) {
  std::vector<std::string> r;
  size_t start = 0;
  for (;;) {
    const size_t dot = s.find('.', start);
    r.emplace_back(s.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return r;
}

std::string dottedNameProblem(std::string_view s) {
  if (s.empty()) return "the name is empty";
  if (s.front() == '/' || s.front() == '\\' || (s.size() > 1 && s[1] == ':'))
    return "an absolute path cannot be used; write a dotted name relative to ROOT";
  if (s.find("..") != std::string_view::npos) return "'..' cannot be used: a name never leaves ROOT";
  if (s.find('/') != std::string_view::npos || s.find('\\') != std::string_view::npos)
    return "a path separator cannot be used; separate directories with dots (a.b.File)";
  for (const std::string& c : splitDotted(s)) {
    if (c.empty()) return "a component is empty";
    if (!isNameComponent(c)) return "component '" + c + "' does not match [A-Za-z_][A-Za-z0-9_-]*";
  }
  return {};
}

std::vector<std::string> nearestNames(std::string_view name, const std::vector<std::string>& candidates, size_t max) {
  const size_t limit = std::max<size_t>(2, name.size() / 3);
  std::vector<std::pair<size_t, size_t>> scored;  // (distance, candidate index)
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i] == name) continue;
    const size_t d = editDistance(name, candidates[i], limit);
    if (d <= limit) scored.emplace_back(d, i);
  }
  std::stable_sort(scored.begin(), scored.end(), [](auto& x, auto& y) { return x.first < y.first; });
  std::vector<std::string> r;
  for (const auto& [d, i] : scored) {
    if (r.size() == max) break;
    if (std::find(r.begin(), r.end(), candidates[i]) == r.end()) r.push_back(candidates[i]);
  }
  return r;
}

std::string quotedList(const std::vector<std::string>& names) {
  std::string r;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) r += i + 1 == names.size() ? " or " : ", ";
    r += "'" + names[i] + "'";
  }
  return r;
}

}  // namespace hanim::pha
