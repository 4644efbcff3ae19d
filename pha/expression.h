// The expression language of PHA language 2 (pha-spec.md R10.3, R10.5): values, the parser of one
// `{EXPR}` and its evaluation. The attribute templates that hold expressions are pha/template.h.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hanim::pha {

/// A value (R10.3): a number (IEEE double), a string, or a boolean (only as the result of a
/// comparison or of and/or/not).
struct Value {
  enum Kind : uint8_t { Number, String, Boolean } kind = Number;
  double number = 0;
  std::string text;
  bool flag = false;

  static Value ofNumber(double v) { return Value{Number, v, {}, false}; }
  static Value ofString(std::string s) { return Value{String, 0, std::move(s), false}; }
  static Value ofBoolean(bool b) { return Value{Boolean, 0, {}, b}; }
  /// R10.3: a literal attribute value that is a D4.8 number is a number, anything else a string.
  static Value ofLiteral(std::string_view text);

  bool operator==(const Value& o) const;
  bool operator<(const Value& o) const;  ///< any strict order (for keys)
  /// As written into text (R10.4): numbers in shortest round-trip form, strings as they are,
  /// booleans as true/false.
  std::string toText() const;
  /// As shown in messages and JSON-like listings: numbers as toText, strings in single quotes.
  std::string shown() const;
  /// "number" | "string" | "boolean".
  const char* kindName() const;
};

/// One node of a parsed expression (kept in Expression::nodes; children by index).
struct ExprNode {
  enum Op : uint8_t {
    Num,
    Str,
    Name,
    Neg,
    Not,
    And,
    Or,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
    Add,
    Sub,
    Mul,
    Div,
    Min,
    Max,
    Round,
    Floor,
    Ceil
  } op = Num;
  int32_t a = -1, b = -1;  ///< operands (indices into nodes)
  double number = 0;       ///< Num
  std::string text;        ///< Str: the string; Name: the name
  uint32_t offset = 0;     ///< where the node starts in the expression text (0-based)
};

/// A parsed expression: the text between `{` and `}` of an attribute.
struct Expression {
  std::vector<ExprNode> nodes;
  int32_t root = -1;
  /// The names it reads (params, lets, loop variables), each once, in order of first use, with the
  /// offset of the first use.
  std::vector<std::pair<std::string, uint32_t>> names;
};

/// A syntax error: what is wrong and where (0-based offset into the expression text).
struct ExpressionError {
  std::string message;
  uint32_t offset = 0;
};

/// Parses `text` (R10.5). Returns the expression, or nullopt with `error` set.
std::optional<Expression> parseExpression(std::string_view text, ExpressionError& error);

/// The names an expression may read and their values.
using NameLookup = std::function<const Value*(const std::string&)>;

/// Evaluates `e` (R10.5): IEEE double arithmetic; division by zero, a non-finite result, an
/// unknown name, a type mismatch (no truthiness) are errors. Returns the value, or nullopt with
/// `error` set (offset = the node where it went wrong).
std::optional<Value> evaluate(const Expression& e, const NameLookup& names, ExpressionError& error);

/// Whether `name` is a valid param/let/var name (R10.1: [A-Za-z_][A-Za-z0-9_]*, not a keyword
/// and/or/not).
bool isVariableName(std::string_view name);

}  // namespace hanim::pha
