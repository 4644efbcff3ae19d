#include "tests/pha/schema/structural_fault.h"

#include <string>

namespace hanim::pha::test {

namespace {

bool contains(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }

}  // namespace

bool isStructuralFault(const Diagnostic& d) {
  const std::string& rule = d.rule;
  const std::string& m = d.message;
  // The schema lists every element and attribute and allows no text: unknown ones and stray text.
  if (rule == "D4.3") return true;
  // The root must be `pha` with `tickLength`; `pha` holds only load, include and procedure.
  if (rule == "R4.2" || rule == "R4.3") return true;
  // `src` is a required attribute of load and include, and its value the dotted-name pattern.
  if (rule == "R4.4" || rule == "R4.5" || rule == "D4.5") return true;
  // `name` and `duration` are required attributes of call.
  if (rule == "R4.8") return true;
  // Literal numbers and repeat counts are the schema's number and count patterns (an overflowing
  // literal such as 1e999 has the pattern's syntax and would be misjudged; no test program has one).
  if (rule == "D4.8") return true;
  // A body is one or more steps (procedure, sequence, parallel).
  if (rule == "D4.7") return true;
  // A procedure's name is required and follows the name pattern; that it is unique in its module
  // ("defined twice") is beyond a schema.
  if (rule == "R4.6") return !contains(m, "twice");
  // In a parallel: branches are sequence or call, and joints="" names no joint (a list of one or
  // more names).
  if (rule == "R9") return contains(m, "not allowed") || contains(m, "names no joint");
  // A call's weight is one of the four function names or a number.
  if (rule == "R7.6") return contains(m, "neither");
  // Language 2. `else` comes right after an `if` (its only error).
  if (rule == "R10.7") return true;
  // `param` comes before every step, and its name follows the variable pattern; a param named
  // twice is beyond a schema.
  // A default is any text to the schema; that it holds no expression is the parser's to say.
  if (rule == "R10.1") return !contains(m, "twice") && !contains(m, "unique") && !contains(m, "literal value");
  // virtual and override are "true" or "false"; what they may override is the linker's to say.
  if (rule == "R10.12") return contains(m, "\"true\" or \"false\"");
  // Everything else (names resolved, ranges D4.4, types and expressions R10.3/R10.5, shadowing
  // R10.6, recursion R5.3) needs more than the document's shape.
  return false;
}

}  // namespace hanim::pha::test
