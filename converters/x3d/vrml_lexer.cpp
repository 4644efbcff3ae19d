// ClassicVRML / VRML97 tokens (vrml_lexer.h).
#include "converters/x3d/vrml_lexer.h"

#include "core/diagnostics.h"

#include <charconv>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hanim::x3d {

namespace {

/// Characters that end a word or number (besides white space and control characters).
struct DelimiterTable {
  bool is[256] = {};
  DelimiterTable() {
    for (unsigned char c : std::string_view(" \t\n\r,[]{}\"#")) is[c] = true;
  }
};
const DelimiterTable kDelimiters;
inline bool isDelimiter(char c) { return kDelimiters.is[static_cast<unsigned char>(c)]; }

/// Character classes for the number runs: white space (and commas), newline, '#', then the
/// characters a number may hold (digits, then anything else that is no delimiter or control).
enum : uint8_t { kStop = 0, kSpace, kNewline, kHash, kDigit, kBody };
struct ClassTable {
  uint8_t of[256] = {};
  ClassTable() {
    for (int c = 0x21; c < 0x7f; ++c) of[c] = kBody;
    for (int c = 0x80; c < 0x100; ++c) of[c] = kBody;
    for (int c = '0'; c <= '9'; ++c) of[c] = kDigit;
    for (unsigned char c : std::string_view("[]{}\"")) of[c] = kStop;
    of[' '] = of['\t'] = of['\r'] = of[','] = kSpace;
    of['\n'] = kNewline;
    of['#'] = kHash;
  }
};
const ClassTable kClasses;

bool isDigit(char c) { return c >= '0' && c <= '9'; }

#if defined(__SSE2__)
/// The numbers at the start of the 16 bytes at `s` (the first byte starts a number) that the loop
/// of appendNumbers would copy as written: numbers whose first byte starts a number (as
/// startsNumber), no hex (no 'x' or 'X'), separated by single spaces, the last one ending before a
/// byte inside the 16 that is not a number's. Returns the length of that prefix (0: none), with the
/// count of its numbers and the position of the last one's first byte.
inline size_t plainNumbers(const char* s, int& count, size_t& lastStart) {
  const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s));
  auto eq = [&](char c) { return _mm_cmpeq_epi8(b, _mm_set1_epi8(c)); };
  auto bits = [](__m128i m) { return unsigned(_mm_movemask_epi8(m)); };
  // a number's bytes (kDigit and kBody): 0x21..0x7e and 0x80..0xff except []{}"#,
  const __m128i above = _mm_cmpgt_epi8(_mm_xor_si128(b, _mm_set1_epi8(char(0x80))), _mm_set1_epi8(char(0x20 ^ 0x80)));
  const __m128i excluded =
      _mm_or_si128(_mm_or_si128(_mm_or_si128(eq('['), eq(']')), _mm_or_si128(eq('{'), eq('}'))),
                   _mm_or_si128(_mm_or_si128(eq('"'), eq('#')), _mm_or_si128(eq(','), eq(char(0x7f)))));
  const unsigned body = bits(_mm_andnot_si128(excluded, above));
  const unsigned space = bits(eq(' '));
  const unsigned other = ~(body | space) & 0xffffu;
  const unsigned hex = bits(_mm_or_si128(eq('x'), eq('X')));
  const __m128i d = _mm_sub_epi8(b, _mm_set1_epi8('0'));
  const unsigned digit = bits(_mm_cmpeq_epi8(_mm_min_epu8(d, _mm_set1_epi8(9)), d));
  const unsigned sign = bits(_mm_or_si128(eq('+'), eq('-')));
  const unsigned dot = bits(eq('.'));
  const unsigned starts = body & ~(body << 1);
  // startsNumber: a digit, or + - . before a digit, or + - before '.' (the byte after the 16 is not
  // looked at: a number starting at the last byte counts only when it is a digit)
  const unsigned valid = digit | ((sign | dot) & (digit >> 1)) | (sign & (dot >> 1));
  const unsigned stop = other | (starts & ~valid) | hex | (space & (space >> 1)) | 0x10000u;
  const unsigned before = (stop & -stop) - 1;  // the bytes before the first stop
  const unsigned ends = body & ~(body >> 1) & 0x7fffu & before;
  if (!ends) return 0;
  const int lastEnd = 31 - __builtin_clz(ends);
  const unsigned taken = (2u << lastEnd) - 1;
  count = __builtin_popcount(starts & taken);
  lastStart = size_t(31 - __builtin_clz(starts & taken));
  return size_t(lastEnd) + 1;
}
#endif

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
  const bool number = startsNumber(pos_);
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

bool VrmlLexer::startsNumber(size_t p) const {
  const char c = text_[p];
  return isDigit(c) || ((c == '+' || c == '-' || c == '.') && p + 1 < text_.size() &&
                        (isDigit(text_[p + 1]) || (text_[p + 1] == '.' && c != '.')));
}

int VrmlLexer::appendNumbers(std::string& out, Token& last) {
  if (buffered_ > 0) {  // read the peeked tokens again from the text
    const Token& t = ahead_[0];
    pos_ = t.offset;
    line_ = t.line;
    lineStart_ = t.offset - size_t(t.column - 1);
    buffered_ = 0;
  }
  // Each number is copied as written (hex integers in decimal), one space between numbers: the
  // text the XML encoding of the same field holds. Written through a pointer into `out`, grown
  // as needed and cut to length at the end.
  int count = 0;
  const size_t n = text_.size();
  const char* t = text_.data();
  size_t w = out.size();
  out.resize(w + 256);
  while (pos_ < n) {
    const uint8_t k = kClasses.of[static_cast<unsigned char>(t[pos_])];
    if (k == kSpace) {
      ++pos_;
    } else if (k == kNewline) {
      ++pos_;
      ++line_;
      lineStart_ = pos_;
    } else if (k == kHash) {
      while (pos_ < n && t[pos_] != '\n') ++pos_;
    } else if (k >= kDigit && startsNumber(pos_)) {
#if defined(__SSE2__)
      // The common case: several plain numbers separated by single spaces, copied at once.
      if (pos_ + 16 <= n) {
        int plain = 0;
        size_t lastStart = 0;
        if (const size_t len = plainNumbers(t + pos_, plain, lastStart)) {
          if (w + 17 > out.size()) out.resize(2 * (w + 17));
          char* o = out.data();
          if (w) o[w++] = ' ';
          std::memcpy(o + w, t + pos_, 16);
          w += len;
          count += plain;
          last.kind = TokenKind::Number;
          last.text = text_.substr(pos_ + lastStart, len - lastStart);
          last.offset = pos_ + lastStart;
          last.line = line_;
          last.column = int(pos_ + lastStart - lineStart_) + 1;
          pos_ += len;
          continue;
        }
      }
#endif
      size_t p = pos_ + 1;
      while (p < n && kClasses.of[static_cast<unsigned char>(t[p])] >= kDigit) ++p;
      const size_t len = p - pos_;
      // 0x1F, -0x1F, +0x1F: the only numbers that are not copied as written
      const size_t sign = t[pos_] == '-' || t[pos_] == '+';
      const bool hex =
          len > sign + 2 && t[pos_ + sign] == '0' && (t[pos_ + sign + 1] == 'x' || t[pos_ + sign + 1] == 'X');
      last.kind = TokenKind::Number;
      last.text = text_.substr(pos_, len);
      last.offset = pos_;
      last.line = line_;
      last.column = int(pos_ - lineStart_) + 1;
      ++count;
      if (hex) {
        out.resize(w);
        if (!out.empty()) out += ' ';
        appendNumberText(out, last.text);
        w = out.size();
        out.resize(w + 256);
      } else {
        if (w + len + 1 > out.size()) out.resize(2 * (w + len + 1));
        char* o = out.data();
        if (w) o[w++] = ' ';
        std::memcpy(o + w, t + pos_, len);
        w += len;
      }
      pos_ = p;
    } else {
      break;
    }
  }
  out.resize(w);
  return count;
}

void appendNumberText(std::string& out, std::string_view s) {
  std::string_view digits = s;
  const bool negative = !digits.empty() && digits[0] == '-';
  if (!digits.empty() && (digits[0] == '-' || digits[0] == '+')) digits.remove_prefix(1);
  if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
    uint64_t v = 0;
    auto r = std::from_chars(digits.data() + 2, digits.data() + digits.size(), v, 16);
    if (r.ec == std::errc() && r.ptr == digits.data() + digits.size()) {
      if (negative) out += '-';
      out += std::to_string(v);
      return;
    }
  }
  out.append(s.data(), s.size());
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
