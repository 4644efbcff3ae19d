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
/// From `p`, the first byte of a number, the end of the stretch of text that the byte loop of
/// appendNumbers would copy unchanged but for its commas: whole numbers (each starting as
/// startsNumber says, none hex: no 'x' or 'X' at all) separated by one space or by ", " (a comma
/// right after a number, then one space). Looked at sixteen bytes at a time; p when the stretch holds
/// no whole number. `commas` tells whether it holds a comma.
size_t plainRun(const char* t, size_t p, size_t n, bool& commas) {
  auto bits = [](__m128i m) { return unsigned(_mm_movemask_epi8(m)); };
  const __m128i flip = _mm_set1_epi8(char(0x80)), above20 = _mm_set1_epi8(char(0x20 ^ 0x80));
  const __m128i nine = _mm_set1_epi8(9), zero = _mm_set1_epi8('0');
  unsigned carryBody = 0, carryComma = 0, anyComma = 0;
  size_t q = p, stop = p;
  for (;; q += 16) {
    if (q + 17 > n) {  // the last bytes of the text: ended as if at a byte of a number
      stop = q;
      break;
    }
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t + q));
    const __m128i next = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t + q + 1));
    auto eq = [&](char c) { return _mm_cmpeq_epi8(b, _mm_set1_epi8(c)); };
    // a number's bytes (the classes kDigit and kBody): 0x21..0x7e and 0x80..0xff except []{}"#,
    const __m128i above = _mm_cmpgt_epi8(_mm_xor_si128(b, flip), above20);
    const __m128i excluded =
        _mm_or_si128(_mm_or_si128(_mm_or_si128(eq('['), eq(']')), _mm_or_si128(eq('{'), eq('}'))),
                     _mm_or_si128(_mm_or_si128(eq('"'), eq('#')), _mm_or_si128(eq(','), eq(char(0x7f)))));
    const unsigned body = bits(_mm_andnot_si128(excluded, above));
    const unsigned space = bits(eq(' ')), comma = bits(eq(','));
    const __m128i d = _mm_sub_epi8(b, zero), dn = _mm_sub_epi8(next, zero);
    const unsigned digit = bits(_mm_cmpeq_epi8(_mm_min_epu8(d, nine), d));
    const unsigned digitNext = bits(_mm_cmpeq_epi8(_mm_min_epu8(dn, nine), dn));
    const unsigned dotNext = bits(_mm_cmpeq_epi8(next, _mm_set1_epi8('.')));
    const unsigned spaceNext = bits(_mm_cmpeq_epi8(next, _mm_set1_epi8(' ')));
    const unsigned sign = bits(_mm_or_si128(eq('+'), eq('-'))), dot = bits(eq('.'));
    const unsigned hex = bits(_mm_or_si128(eq('x'), eq('X')));
    const unsigned bodyBefore = (body << 1) | carryBody, commaBefore = (comma << 1) | carryComma;
    const unsigned starts = body & ~bodyBefore;
    // startsNumber: a digit, or + - . before a digit, or + - before '.'
    const unsigned valid = digit | ((sign | dot) & digitNext) | (sign & dotNext);
    const unsigned other = ~(body | space | comma) & 0xffffu;
    const unsigned badComma = comma & ~(bodyBefore & spaceNext);
    const unsigned badSpace = space & ~(bodyBefore | commaBefore);
    const unsigned problem = other | badComma | badSpace | hex | (starts & ~valid);
    if (problem) {
      stop = q + size_t(__builtin_ctz(problem));
      anyComma |= comma;
      break;
    }
    anyComma |= comma;
    carryBody = body >> 15;
    carryComma = comma >> 15;
  }
  // Back to the end of the last whole number before `stop` (a number cut there is left out).
  auto isBody = [&](size_t i) { return kClasses.of[static_cast<unsigned char>(t[i])] >= kDigit; };
  size_t end = stop;
  if (isBody(stop))
    while (end > p && isBody(end - 1)) --end;
  while (end > p && (t[end - 1] == ' ' || t[end - 1] == ',')) --end;
  commas = anyComma != 0 && std::memchr(t + p, ',', end - p) != nullptr;
  return end;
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
      // The common case: a stretch of plain numbers, copied at once (without its commas).
      bool commas = false;
      const size_t end = plainRun(t, pos_, n, commas);
      if (end > pos_) {
        const size_t len = end - pos_;
        if (w + len + 17 > out.size()) out.resize(2 * (w + len + 17));
        char* o = out.data();
        if (w) o[w++] = ' ';
        if (commas) {
          // the pieces between the commas, sixteen bytes at a time (the bytes written past a piece's
          // end are written over by the next piece or cut off at the end)
          size_t i = pos_;
          while (i < end && i + 16 <= n) {
            const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(t + i));
            _mm_storeu_si128(reinterpret_cast<__m128i*>(o + w), v);
            const unsigned c = unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(v, _mm_set1_epi8(','))));
            size_t k = c ? size_t(__builtin_ctz(c)) : 16;
            if (k > end - i) k = end - i;
            w += k;
            i += c && k < end - i ? k + 1 : k;
          }
          for (; i < end; ++i) {
            o[w] = t[i];
            w += t[i] != ',';
          }
        } else {
          std::memcpy(o + w, t + pos_, len);
          w += len;
        }
        size_t lastStart = end;
        while (lastStart > pos_ && kClasses.of[static_cast<unsigned char>(t[lastStart - 1])] >= kDigit) --lastStart;
        count += lastStart > pos_ ? 2 : 1;
        last.kind = TokenKind::Number;
        last.text = text_.substr(lastStart, end - lastStart);
        last.offset = lastStart;
        last.line = line_;
        last.column = int(lastStart - lineStart_) + 1;
        pos_ = end;
        continue;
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
