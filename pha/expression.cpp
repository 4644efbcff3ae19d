#include "pha/expression.h"

#include "core/diagnostics.h"

#include "pha/name_syntax.h"
#include "pha/parser.h"

#include <charconv>
#include <cmath>

namespace hanim::pha {

Value Value::ofLiteral(std::string_view text) {
  if (auto v = parseDouble(text)) return ofNumber(*v);
  return ofString(std::string(text));
}

bool Value::operator==(const Value& o) const {
  if (kind != o.kind) return false;
  switch (kind) {
    case Number:
      return number == o.number;
    case String:
      return text == o.text;
    case Boolean:
      return flag == o.flag;
  }
  return false;
}

bool Value::operator<(const Value& o) const {
  if (kind != o.kind) return kind < o.kind;
  switch (kind) {
    case Number:
      return number < o.number;
    case String:
      return text < o.text;
    case Boolean:
      return flag < o.flag;
  }
  return false;
}

std::string Value::toText() const {
  switch (kind) {
    case Number: {
      char buf[40];
      const double v = number == 0 ? 0.0 : number;  // "-0" is written 0
      auto r = std::to_chars(buf, buf + sizeof buf, v);
      return std::string(buf, r.ptr);
    }
    case String:
      return text;
    case Boolean:
      return flag ? "true" : "false";
  }
  return {};
}

std::string Value::shown() const {
  if (kind != String) return toText();
  std::string r = "'";
  for (char c : text) r += c == '\'' ? std::string("''") : std::string(1, c);
  return r + "'";
}

const char* Value::kindName() const {
  switch (kind) {
    case Number:
      return "number";
    case String:
      return "string";
    case Boolean:
      return "boolean";
  }
  return "";
}

namespace {

/// The bytes of the UTF-8 character that starts with `lead` (1 for a byte that starts none).
size_t utf8Length(uint8_t lead) { return lead < 0xC0 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4; }

bool isAlpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// Longest expression text: it bounds the depth of the tree (left-assoc chains like 1+1+...+1 nest
/// one level per operator), so evaluation never runs deep on the C++ stack.
constexpr size_t kMaxLength = 4096;

const char* const kFunctions[] = {"min", "max", "round", "floor", "ceil"};

class ExprParser {
 public:
  ExprParser(std::string_view s, ExpressionError& err) : s_(s), err_(err) {}

  std::optional<Expression> run() {
    if (s_.size() > kMaxLength)
      return fail("the expression is longer than " + std::to_string(kMaxLength) + " characters", kMaxLength);
    skip();
    if (pos_ == s_.size()) return fail("an empty expression; write a value, a name or a comparison", pos_);
    const int32_t r = orExpr();
    if (r < 0) return std::nullopt;
    skip();
    if (pos_ != s_.size())
      return fail(
          "unexpected '" + inputExcerpt(s_.substr(pos_), utf8Length(uint8_t(s_[pos_]))) + "' after the expression",
          pos_);
    e_.root = r;
    return std::move(e_);
  }

 private:
  std::nullopt_t fail(std::string message, size_t at) {
    if (err_.message.empty()) err_ = ExpressionError{std::move(message), uint32_t(at)};
    return std::nullopt;
  }
  int32_t failed(std::string message, size_t at) {
    fail(std::move(message), at);
    return -1;
  }

  void skip() {
    while (pos_ < s_.size() && isSpace(s_[pos_])) ++pos_;
  }

  // A keyword (and/or/not) at pos_, not followed by a name character.
  bool keyword(std::string_view k) {
    skip();
    if (s_.compare(pos_, k.size(), k) != 0) return false;
    const size_t end = pos_ + k.size();
    if (end < s_.size() && (isAlpha(s_[end]) || isDigit(s_[end]))) return false;
    pos_ = end;
    return true;
  }

  int32_t node(ExprNode::Op op, int32_t a, int32_t b, size_t at) {
    ExprNode n;
    n.op = op, n.a = a, n.b = b, n.offset = uint32_t(at);
    e_.nodes.push_back(std::move(n));
    return int32_t(e_.nodes.size() - 1);
  }

  // Guards the C++ stack against deeply nested input: "((((..." or "- - - -".
  struct Depth {
    explicit Depth(ExprParser& p) : p_(p) { ++p_.depth_; }
    ~Depth() { --p_.depth_; }
    ExprParser& p_;
  };
  bool tooDeep(size_t at) {
    if (depth_ <= 200) return false;
    fail("the expression nests deeper than 200 levels", at);
    return true;
  }

  int32_t orExpr() {
    int32_t l = andExpr();
    while (l >= 0) {
      const size_t at = (skip(), pos_);
      if (!keyword("or")) break;
      const int32_t r = andExpr();
      if (r < 0) return -1;
      l = node(ExprNode::Or, l, r, at);
    }
    return l;
  }
  int32_t andExpr() {
    int32_t l = notExpr();
    while (l >= 0) {
      const size_t at = (skip(), pos_);
      if (!keyword("and")) break;
      const int32_t r = notExpr();
      if (r < 0) return -1;
      l = node(ExprNode::And, l, r, at);
    }
    return l;
  }
  int32_t notExpr() {
    Depth d(*this);
    const size_t at = (skip(), pos_);
    if (tooDeep(at)) return -1;
    if (keyword("not")) {
      const int32_t a = notExpr();
      return a < 0 ? -1 : node(ExprNode::Not, a, -1, at);
    }
    return comparison();
  }
  int32_t comparison() {
    int32_t l = additive();
    while (l >= 0) {
      skip();
      const size_t at = pos_;
      ExprNode::Op op;
      size_t len = 1;
      auto two = [&](const char* t) { return s_.compare(pos_, 2, t) == 0; };
      if (two("!="))
        op = ExprNode::Ne, len = 2;
      else if (two("<="))
        op = ExprNode::Le, len = 2;
      else if (two(">="))
        op = ExprNode::Ge, len = 2;
      else if (two("=="))
        return failed("'==' is written '=' in PHA expressions", at);
      else if (pos_ < s_.size() && s_[pos_] == '=')
        op = ExprNode::Eq;
      else if (pos_ < s_.size() && s_[pos_] == '<')
        op = ExprNode::Lt;
      else if (pos_ < s_.size() && s_[pos_] == '>')
        op = ExprNode::Gt;
      else
        break;
      pos_ += len;
      const int32_t r = additive();
      if (r < 0) return -1;
      l = node(op, l, r, at);
    }
    return l;
  }
  int32_t additive() {
    int32_t l = multiplicative();
    while (l >= 0) {
      skip();
      if (pos_ >= s_.size() || (s_[pos_] != '+' && s_[pos_] != '-')) break;
      const size_t at = pos_;
      const ExprNode::Op op = s_[pos_++] == '+' ? ExprNode::Add : ExprNode::Sub;
      const int32_t r = multiplicative();
      if (r < 0) return -1;
      l = node(op, l, r, at);
    }
    return l;
  }
  int32_t multiplicative() {
    int32_t l = unary();
    while (l >= 0) {
      skip();
      if (pos_ >= s_.size() || (s_[pos_] != '*' && s_[pos_] != '/')) break;
      const size_t at = pos_;
      const ExprNode::Op op = s_[pos_++] == '*' ? ExprNode::Mul : ExprNode::Div;
      const int32_t r = unary();
      if (r < 0) return -1;
      l = node(op, l, r, at);
    }
    return l;
  }
  int32_t unary() {
    Depth d(*this);
    skip();
    const size_t at = pos_;
    if (tooDeep(at)) return -1;
    if (pos_ < s_.size() && s_[pos_] == '-') {
      ++pos_;
      const int32_t a = unary();
      return a < 0 ? -1 : node(ExprNode::Neg, a, -1, at);
    }
    return primary();
  }
  int32_t primary() {
    skip();
    const size_t at = pos_;
    if (pos_ == s_.size()) return failed("the expression ends where a value was expected", at);
    const char c = s_[pos_];
    if (c == '(') {
      ++pos_;
      const int32_t inner = orExpr();
      if (inner < 0) return -1;
      skip();
      if (pos_ >= s_.size() || s_[pos_] != ')') return failed("')' expected (to close the '(' here)", at);
      ++pos_;
      return inner;
    }
    if (c == '\'') {
      std::string text;
      ++pos_;
      for (;;) {
        if (pos_ >= s_.size()) return failed("a string that is not closed with '", at);
        if (s_[pos_] == '\'') {
          if (pos_ + 1 < s_.size() && s_[pos_ + 1] == '\'') {
            text += '\'', pos_ += 2;
            continue;
          }
          ++pos_;
          break;
        }
        text += s_[pos_++];
      }
      const int32_t n = node(ExprNode::Str, -1, -1, at);
      e_.nodes[size_t(n)].text = std::move(text);
      return n;
    }
    if (c == '"') return failed("strings are written in single quotes: 'limp'", at);
    if (isDigit(c) || (c == '.' && pos_ + 1 < s_.size() && isDigit(s_[pos_ + 1]))) {
      size_t end = pos_;
      while (end < s_.size() && isDigit(s_[end])) ++end;
      if (end < s_.size() && s_[end] == '.') {
        ++end;
        while (end < s_.size() && isDigit(s_[end])) ++end;
      }
      if (end < s_.size() && (s_[end] == 'e' || s_[end] == 'E')) {
        size_t e = end + 1;
        if (e < s_.size() && (s_[e] == '+' || s_[e] == '-')) ++e;
        if (e < s_.size() && isDigit(s_[e])) {
          while (e < s_.size() && isDigit(s_[e])) ++e;
          end = e;
        }
      }
      if (end < s_.size() && (isAlpha(s_[end]))) return failed("a number followed by letters", at);
      auto v = parseDouble(s_.substr(pos_, end - pos_));
      if (!v) return failed("the number '" + std::string(s_.substr(pos_, end - pos_)) + "' is not finite", at);
      pos_ = end;
      const int32_t n = node(ExprNode::Num, -1, -1, at);
      e_.nodes[size_t(n)].number = *v;
      return n;
    }
    if (isAlpha(c)) {
      size_t end = pos_;
      while (end < s_.size() && (isAlpha(s_[end]) || isDigit(s_[end]))) ++end;
      const std::string name(s_.substr(pos_, end - pos_));
      if (name == "and" || name == "or" || name == "not") return failed("'" + name + "' needs a value before it", at);
      pos_ = end;
      skip();
      if (pos_ < s_.size() && s_[pos_] == '(') return function(name, at);
      const int32_t n = node(ExprNode::Name, -1, -1, at);
      e_.nodes[size_t(n)].text = name;
      bool seen = false;
      for (const auto& [known, off] : e_.names) seen = seen || known == name;
      if (!seen) e_.names.emplace_back(name, uint32_t(at));
      return n;
    }
    return failed("unexpected '" + std::string(1, c) + "' where a value was expected", at);
  }

  int32_t function(const std::string& name, size_t at) {
    ExprNode::Op op;
    int arity = 1;
    if (name == "min")
      op = ExprNode::Min, arity = 2;
    else if (name == "max")
      op = ExprNode::Max, arity = 2;
    else if (name == "round")
      op = ExprNode::Round;
    else if (name == "floor")
      op = ExprNode::Floor;
    else if (name == "ceil")
      op = ExprNode::Ceil;
    else {
      std::vector<std::string> all(std::begin(kFunctions), std::end(kFunctions));
      const auto near = nearestNames(name, all, 1);
      return failed("unknown function '" + name + "'" +
                        (near.empty() ? "; the functions are min, max, round, floor and ceil"
                                      : "; did you mean '" + near.front() + "'?"),
                    at);
    }
    ++pos_;  // '('
    const int32_t a = orExpr();
    if (a < 0) return -1;
    int32_t b = -1;
    skip();
    if (arity == 2) {
      if (pos_ >= s_.size() || s_[pos_] != ',') return failed(name + "() takes two values: " + name + "(a, b)", pos_);
      ++pos_;
      b = orExpr();
      if (b < 0) return -1;
      skip();
    }
    if (pos_ >= s_.size() || s_[pos_] != ')')
      return failed(
          pos_ < s_.size() && s_[pos_] == ',' ? name + "() takes one value" : "')' expected to close " + name + "(",
          pos_);
    ++pos_;
    return node(op, a, b, at);
  }

  std::string_view s_;
  ExpressionError& err_;
  Expression e_;
  size_t pos_ = 0;
  int depth_ = 0;
};

class Evaluator {
 public:
  Evaluator(const Expression& e, const NameLookup& names, ExpressionError& err) : e_(e), names_(names), err_(err) {}

  std::optional<Value> run() { return eval(e_.root); }

 private:
  std::nullopt_t fail(std::string message, const ExprNode& n) {
    err_ = ExpressionError{std::move(message), n.offset};
    return std::nullopt;
  }

  // A number operand. Numeric subtrees (literals, names, arithmetic and the functions) are worked
  // out here without making a Value per node; anything else is evaluated and its kind checked.
  std::optional<double> number(int32_t i, const char* what) {
    const ExprNode& n = e_.nodes[size_t(i)];
    switch (n.op) {
      case ExprNode::Num:
        return n.number;
      case ExprNode::Name: {
        const Value* v = names_(n.text);
        if (!v) {
          fail("unknown name '" + n.text + "'", n);
          return std::nullopt;
        }
        if (v->kind == Value::Number) return v->number;
        break;  // the message below, from the value
      }
      case ExprNode::Neg:
      case ExprNode::Add:
      case ExprNode::Sub:
      case ExprNode::Mul:
      case ExprNode::Div:
      case ExprNode::Min:
      case ExprNode::Max:
      case ExprNode::Round:
      case ExprNode::Floor:
      case ExprNode::Ceil:
        return arithmetic(n);
      default:
        break;
    }
    auto v = eval(i);
    if (!v) return std::nullopt;
    if (v->kind != Value::Number) {
      fail(std::string(what) + " needs a number, not the " + v->kindName() + " " + v->shown(), e_.nodes[size_t(i)]);
      return std::nullopt;
    }
    return v->number;
  }
  std::optional<bool> boolean(int32_t i, const char* what) {
    auto v = eval(i);
    if (!v) return std::nullopt;
    if (v->kind != Value::Boolean) {
      fail(std::string(what) + " needs a comparison (true or false), not the " + v->kindName() + " " + v->shown() +
               "; numbers and strings are not true or false by themselves",
           e_.nodes[size_t(i)]);
      return std::nullopt;
    }
    return v->flag;
  }

  std::optional<double> failNumber(std::string message, const ExprNode& n) {
    fail(std::move(message), n);
    return std::nullopt;
  }

  // The arithmetic nodes (unary minus, + - * /, min max round floor ceil), as a number.
  std::optional<double> arithmetic(const ExprNode& n) {
    switch (n.op) {
      case ExprNode::Neg: {
        auto a = number(n.a, "'-'");
        if (!a) return std::nullopt;
        return -*a;
      }
      case ExprNode::Add:
      case ExprNode::Sub:
      case ExprNode::Mul:
      case ExprNode::Div: {
        const char* what = n.op == ExprNode::Add   ? "'+'"
                           : n.op == ExprNode::Sub ? "'-'"
                           : n.op == ExprNode::Mul ? "'*'"
                                                   : "'/'";
        auto a = number(n.a, what);
        if (!a) return std::nullopt;
        auto b = number(n.b, what);
        if (!b) return std::nullopt;
        if (n.op == ExprNode::Div && *b == 0) return failNumber("division by zero", n);
        const double r = n.op == ExprNode::Add   ? *a + *b
                         : n.op == ExprNode::Sub ? *a - *b
                         : n.op == ExprNode::Mul ? *a * *b
                                                 : *a / *b;
        if (!std::isfinite(r)) return failNumber("the result is not a finite number", n);
        return r;
      }
      case ExprNode::Min:
      case ExprNode::Max: {
        const char* what = n.op == ExprNode::Min ? "min()" : "max()";
        auto a = number(n.a, what);
        if (!a) return std::nullopt;
        auto b = number(n.b, what);
        if (!b) return std::nullopt;
        return n.op == ExprNode::Min ? std::min(*a, *b) : std::max(*a, *b);
      }
      case ExprNode::Round:
      case ExprNode::Floor:
      case ExprNode::Ceil: {
        auto a = number(n.a, n.op == ExprNode::Round ? "round()" : n.op == ExprNode::Floor ? "floor()" : "ceil()");
        if (!a) return std::nullopt;
        const double r = n.op == ExprNode::Round   ? std::round(*a)
                         : n.op == ExprNode::Floor ? std::floor(*a)
                                                   : std::ceil(*a);
        return r == 0 ? 0.0 : r;
      }
      default:
        break;
    }
    return failNumber("internal: not an arithmetic node", n);
  }

  std::optional<Value> eval(int32_t i) {
    const ExprNode& n = e_.nodes[size_t(i)];
    switch (n.op) {
      case ExprNode::Num:
        return Value::ofNumber(n.number);
      case ExprNode::Str:
        return Value::ofString(n.text);
      case ExprNode::Name: {
        const Value* v = names_(n.text);
        if (!v) return fail("unknown name '" + n.text + "'", n);
        return *v;
      }
      case ExprNode::Not: {
        auto a = boolean(n.a, "'not'");
        if (!a) return std::nullopt;
        return Value::ofBoolean(!*a);
      }
      case ExprNode::And:
      case ExprNode::Or: {
        const char* what = n.op == ExprNode::And ? "'and'" : "'or'";
        auto a = boolean(n.a, what);
        if (!a) return std::nullopt;
        auto b = boolean(n.b, what);
        if (!b) return std::nullopt;
        return Value::ofBoolean(n.op == ExprNode::And ? (*a && *b) : (*a || *b));
      }
      case ExprNode::Eq:
      case ExprNode::Ne: {
        auto a = eval(n.a);
        if (!a) return std::nullopt;
        auto b = eval(n.b);
        if (!b) return std::nullopt;
        const bool numbers = a->kind == Value::Number && b->kind == Value::Number;
        const bool strings = a->kind == Value::String && b->kind == Value::String;
        if (!numbers && !strings)
          return fail(std::string(n.op == ExprNode::Eq ? "'='" : "'!='") +
                          " compares two numbers or two strings, not the " + a->kindName() + " " + a->shown() +
                          " and the " + b->kindName() + " " + b->shown(),
                      n);
        return Value::ofBoolean((*a == *b) == (n.op == ExprNode::Eq));
      }
      case ExprNode::Lt:
      case ExprNode::Le:
      case ExprNode::Gt:
      case ExprNode::Ge: {
        const char* what = n.op == ExprNode::Lt   ? "'<'"
                           : n.op == ExprNode::Le ? "'<='"
                           : n.op == ExprNode::Gt ? "'>'"
                                                  : "'>='";
        auto a = number(n.a, what);
        if (!a) return std::nullopt;
        auto b = number(n.b, what);
        if (!b) return std::nullopt;
        const bool r = n.op == ExprNode::Lt   ? *a < *b
                       : n.op == ExprNode::Le ? *a <= *b
                       : n.op == ExprNode::Gt ? *a > *b
                                              : *a >= *b;
        return Value::ofBoolean(r);
      }
      case ExprNode::Neg:
      case ExprNode::Add:
      case ExprNode::Sub:
      case ExprNode::Mul:
      case ExprNode::Div:
      case ExprNode::Min:
      case ExprNode::Max:
      case ExprNode::Round:
      case ExprNode::Floor:
      case ExprNode::Ceil: {
        auto r = arithmetic(n);
        if (!r) return std::nullopt;
        return Value::ofNumber(*r);
      }
    }
    return fail("internal: unknown expression node", n);
  }

  const Expression& e_;
  const NameLookup& names_;
  ExpressionError& err_;
};

}  // namespace

std::optional<Expression> parseExpression(std::string_view text, ExpressionError& error) {
  error = {};
  return ExprParser(text, error).run();
}

std::optional<Value> evaluate(const Expression& e, const NameLookup& names, ExpressionError& error) {
  error = {};
  if (e.root < 0) {
    error.message = "internal: an empty expression";
    return std::nullopt;
  }
  return Evaluator(e, names, error).run();
}

bool isVariableName(std::string_view name) {
  if (name.empty() || !isAlpha(name[0])) return false;
  for (char c : name)
    if (!isAlpha(c) && !isDigit(c)) return false;
  return name != "and" && name != "or" && name != "not";
}

}  // namespace hanim::pha
