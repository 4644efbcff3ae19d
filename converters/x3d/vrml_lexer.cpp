// ClassicVRML / VRML97 tokens (vrml_lexer.h).
#include "converters/x3d/vrml_lexer.h"

#include "core/diagnostics.h"

namespace hanim::x3d {

namespace {

/// Characters that end a word or number (besides white space and control characters).
bool isDelimiter(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',' || c == '[' || c == ']' || c == '{' || c == '}' ||
         c == '"' || c == '#';
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

VrmlLexer::VrmlLexer(std::string_view text, const std::string& name) : text_(text), name_(name) {}

void VrmlLexer::skipSpace() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++pos_;
      ++line_;
      lineStart_ = pos_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
      ++pos_;
    } else if (c == '#') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      return;
    }
  }
}

Token VrmlLexer::scan() {
  skipSpace();
  Token t;
  t.offset = pos_;
  t.line = line_;
  t.column = int(pos_ - lineStart_) + 1;
  if (pos_ >= text_.size()) return t;
  const char c = text_[pos_];
  auto single = [&](TokenKind k) {
    t.kind = k;
    t.text = text_.substr(pos_, 1);
    ++pos_;
    return t;
  };
  switch (c) {
    case '[':
      return single(TokenKind::OpenBracket);
    case ']':
      return single(TokenKind::CloseBracket);
    case '{':
      return single(TokenKind::OpenBrace);
    case '}':
      return single(TokenKind::CloseBrace);
    default:
      break;
  }
  if (c == '"') {
    size_t p = pos_ + 1;
    int line = line_;
    size_t lineStart = lineStart_;
    while (p < text_.size() && text_[p] != '"') {
      if (text_[p] == '\\' && p + 1 < text_.size()) ++p;
      if (text_[p] == '\n') ++line, lineStart = p + 1;
      ++p;
    }
    if (p >= text_.size())
      throw InputError(name_, t.line, t.column, "VRML: unterminated string (no closing '\"')", "vrml");
    t.kind = TokenKind::String;
    t.text = text_.substr(pos_ + 1, p - pos_ - 1);
    pos_ = p + 1;
    line_ = line;
    lineStart_ = lineStart;
    return t;
  }
  if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
    throw InputError(name_, t.line, t.column,
                     "VRML: control character " + std::to_string(int(static_cast<unsigned char>(c))) + " in the text",
                     "vrml");
  const bool number = isDigit(c) || ((c == '+' || c == '-' || c == '.') && pos_ + 1 < text_.size() &&
                                     (isDigit(text_[pos_ + 1]) || (text_[pos_ + 1] == '.' && c != '.')));
  if (c == '.' && !number) return single(TokenKind::Period);
  size_t p = pos_;
  if (number) {
    while (p < text_.size() && !isDelimiter(text_[p]) && static_cast<unsigned char>(text_[p]) >= 0x20) ++p;
    t.kind = TokenKind::Number;
  } else {
    // Identifiers stop at '.', which separates a node from its field in ROUTE, IMPORT and EXPORT.
    while (p < text_.size() && !isDelimiter(text_[p]) && text_[p] != '.' &&
           static_cast<unsigned char>(text_[p]) >= 0x20)
      ++p;
    t.kind = TokenKind::Word;
  }
  t.text = text_.substr(pos_, p - pos_);
  pos_ = p;
  return t;
}

Token VrmlLexer::next() {
  if (buffered_ > 0) {
    Token t = ahead_[0];
    ahead_[0] = ahead_[1];
    --buffered_;
    return t;
  }
  return scan();
}

const Token& VrmlLexer::peek() {
  if (buffered_ == 0) {
    ahead_[0] = scan();
    buffered_ = 1;
  }
  return ahead_[0];
}

const Token& VrmlLexer::peek2() {
  peek();
  if (buffered_ == 1) {
    ahead_[1] = scan();
    buffered_ = 2;
  }
  return ahead_[1];
}

std::string unescapeString(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) ++i;
    out += text[i];
  }
  return out;
}

}  // namespace hanim::x3d
