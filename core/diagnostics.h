// Diagnostics shared by every tool: `FILE:LINE:COL: error|warning|note: MESSAGE [RULE]`
// (architecture.md §4), collected in a list and printed GCC style or as JSON.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hanim {

enum class Severity { Note, Warning, Error };

const char* severityName(Severity s);

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;  ///< path as given by the user; "" when not about a file
  int line = 0;      ///< 1-based; 0 = unknown
  int column = 0;    ///< 1-based; 0 = unknown
  std::string message;
  std::string rule;        ///< rule id (`R4.11`, `name.alias`, ...); "" = none
  std::string node;        ///< optional: DEF or name of the node concerned
  std::string suggestion;  ///< optional: replacement the user may want

  /// `file:line:col: severity: message [rule]` (parts that are unknown are left out).
  std::string format() const;
};

class Diagnostics {
 public:
  std::vector<Diagnostic> items;

  Diagnostic& add(Severity s, std::string file, int line, int column, std::string message, std::string rule = {});
  Diagnostic& error(std::string file, int line, int column, std::string message, std::string rule = {}) {
    return add(Severity::Error, std::move(file), line, column, std::move(message), std::move(rule));
  }
  Diagnostic& warning(std::string file, int line, int column, std::string message, std::string rule = {}) {
    return add(Severity::Warning, std::move(file), line, column, std::move(message), std::move(rule));
  }
  Diagnostic& note(std::string file, int line, int column, std::string message, std::string rule = {}) {
    return add(Severity::Note, std::move(file), line, column, std::move(message), std::move(rule));
  }
  size_t count(Severity s) const;
  bool hasErrors() const { return count(Severity::Error) > 0; }
  void append(const Diagnostics& other);
  /// Puts the diagnostics in input order: those about `mainFile` (or no file) first, then each
  /// other file in the order it first appears; within a file by line, then column (line 0, a
  /// finding about the whole file, first). Stable: equal places keep their order.
  void sortByPlace(const std::string& mainFile);
  /// All diagnostics, one formatted line each.
  std::string format() const;
};

/// `text` as valid UTF-8: every byte that does not belong to a well-formed UTF-8 sequence (an
/// overlong form, a surrogate, beyond U+10FFFF, a cut sequence) replaced by U+FFFD. Messages and
/// JSON reports quote input through it.
std::string validUtf8(std::string_view text);

/// At most `maxBytes` bytes of the start of `text`, for a message that quotes the input ("not a
/// number near '...'"): cut before a UTF-8 sequence that would not fit, and made valid UTF-8
/// (validUtf8).
std::string inputExcerpt(std::string_view text, size_t maxBytes);

/// Aborts when HANIM_STRICT_RULES=1 and a non-empty `rule` is not in core's rule catalogue
/// (core/rules.h); every Diagnostic and InputError core makes passes through it.
void checkRuleId(std::string_view rule);

/// An input problem that stops processing of one file; carries its place.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, int column, const std::string& message, std::string rule = {})
      : std::runtime_error(message), diagnostic{Severity::Error, std::move(file), line, column,
                                                message,         std::move(rule), {},   {}} {
    checkRuleId(diagnostic.rule);
  }
  Diagnostic diagnostic;
};

}  // namespace hanim
