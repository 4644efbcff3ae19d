#include "pha/expression.h"
#include "tests/fuzz/harness/harness.h"

#include <stdexcept>
#include <string>

namespace hanim::fuzz {

void phaExpression(std::string_view bytes) {
  pha::ExpressionError err;
  const auto e = pha::parseExpression(bytes, err);
  if (!e) {
    if (err.message.empty() || err.offset > bytes.size()) throw std::logic_error("a syntax error without its place");
    return;
  }
  // Names of each kind; anything else is unknown (an error, not a crash).
  const pha::Value n = pha::Value::ofNumber(3), x = pha::Value::ofNumber(-0.5), z = pha::Value::ofNumber(0),
                   s = pha::Value::ofString("limp"), big = pha::Value::ofNumber(1e308);
  const pha::NameLookup lookup = [&](const std::string& name) -> const pha::Value* {
    if (name == "n" || name == "steps") return &n;
    if (name == "x") return &x;
    if (name == "z" || name == "i") return &z;
    if (name == "style") return &s;
    if (name == "big") return &big;
    return nullptr;
  };
  for (const auto& [name, offset] : e->names)
    if (offset > bytes.size()) throw std::logic_error("a name's place outside the expression");
  const auto v = pha::evaluate(*e, lookup, err);
  if (v) {
    (void)v->toText();
    (void)v->shown();
  } else if (err.offset > bytes.size()) {
    throw std::logic_error("an evaluation error's place outside the expression");
  }
}

}  // namespace hanim::fuzz
