// Tokens of ClassicVRML (X3D 19776-2) and VRML97 (ISO 14772-1) text: words (identifiers and
// keywords), numbers, strings, brackets, braces and the period of `ROUTE a.b TO c.d`. Commas are
// white space, `#` starts a comment to the end of the line (outside strings). Every token keeps its
// byte offset, line and column (1-based, in bytes) for diagnostics and for byte-preserving edits.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace hanim::x3d {

enum class TokenKind { End, Word, Number, String, OpenBracket, CloseBracket, OpenBrace, CloseBrace, Period };

struct Token {
  TokenKind kind = TokenKind::End;
  /// The token as written; for a String, the text between the quotes with its escapes.
  std::string_view text;
  size_t offset = 0;  ///< of the token's first byte (a String's opening quote)
  int line = 0, column = 0;
};

class VrmlLexer {
 public:
  /// `text` must outlive the lexer; `name` is the file named in errors.
  VrmlLexer(std::string_view text, const std::string& name);

  /// The next token (End at the end of the text), consumed. Throws InputError (rule "vrml") on an
  /// unterminated string or a character that cannot start a token.
  Token next();
  /// The token next() would return, not consumed.
  const Token& peek();
  /// The token after peek(), not consumed.
  const Token& peek2();

  const std::string& name() const { return name_; }

  /// Reads a run of numbers at the current place straight into `out` (the XML encoding's text:
  /// separated by single spaces, hex integers as decimal), skipping white space, commas and
  /// comments; stops before the first token that is not a number. Tokens peeked but not consumed
  /// are read again. Returns 0 when no number was read, 1 for one number, more for several (then
  /// not necessarily their count); `last` gets the last one.
  int appendNumbers(std::string& out, Token& last);

 private:
  std::string_view text_;
  std::string name_;
  size_t pos_ = 0;
  int line_ = 1;
  size_t lineStart_ = 0;
  Token ahead_[2];
  int buffered_ = 0;

  Token scan();
  void skipSpace();
  bool startsNumber(size_t p) const;
};

/// Appends the number token `text` to `out` as the XML encoding writes it: hex integers (0x1F,
/// -0x2) in decimal, anything else as written.
void appendNumberText(std::string& out, std::string_view text);

/// The SFString value of a String token's text (escapes \" and \\ resolved; a backslash before any
/// other character stands for that character).
std::string unescapeString(std::string_view text);

}  // namespace hanim::x3d
