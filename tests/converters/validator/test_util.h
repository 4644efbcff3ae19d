// Helpers for the hanim-validate tests: run the validator on a file or on text, find diagnostics by
// rule, and locate text in a source independently of the validator (to know the expected line).
#pragma once

#include "converters/validator/validator.h"
#include "converters/x3d/scene.h"

#include "tests/support/test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace hanim::test {

inline std::vector<Diagnostic> allDiagnostics(const validate::FileReport& r) {
  std::vector<Diagnostic> d;
  for (const auto& h : r.humanoids) d.insert(d.end(), h.diagnostics.items.begin(), h.diagnostics.items.end());
  return d;
}

inline std::vector<Diagnostic> withRule(const validate::FileReport& r, const std::string& rule) {
  std::vector<Diagnostic> d;
  for (const Diagnostic& x : allDiagnostics(r))
    if (x.rule == rule) d.push_back(x);
  return d;
}

inline size_t countSeverity(const validate::FileReport& r, Severity s) {
  size_t n = 0;
  for (const auto& h : r.humanoids) n += h.diagnostics.count(s);
  return n;
}

/// Validates X3D text (as if it were the file `name`).
inline validate::FileReport validateText(const std::string& text, const std::string& name = "mutant.x3d",
                                         const validate::Options& o = {}) {
  auto scene = x3d::Scene::loadMemory(text, name);
  return validate::validateScene(*scene, o);
}

/// 1-based line of the first occurrence of `needle` in `text` (0 when absent).
inline int lineOf(const std::string& text, const std::string& needle) {
  const size_t p = text.find(needle);
  if (p == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(p), '\n'));
}

/// Replaces the only occurrence of `from` (fails the test when it is not exactly one).
inline std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
  const size_t p = text.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  if (p == std::string::npos) return text;
  EXPECT_EQ(text.find(from, p + 1), std::string::npos) << "not unique: " << from;
  return text.replace(p, from.size(), to);
}

inline std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (size_t p = text.find(from); p != std::string::npos; p = text.find(from, p + to.size()))
    text.replace(p, from.size(), to);
  return text;
}

/// True when some diagnostic of `rule` sits on `line`.
inline bool hasAt(const validate::FileReport& r, const std::string& rule, int line) {
  for (const Diagnostic& d : withRule(r, rule))
    if (d.line == line) return true;
  return false;
}

inline std::string dump(const validate::FileReport& r) {
  std::string s;
  for (const Diagnostic& d : allDiagnostics(r)) s += d.format() + "\n";
  return s;
}

}  // namespace hanim::test
