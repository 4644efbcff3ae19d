#include "pha/edit/source_outline.h"

#include <cstring>

namespace hanim::pha::edit {

const OutlineAttribute* OutlineElement::attribute(std::string_view n) const {
  for (const OutlineAttribute& a : attributes)
    if (a.name == n) return &a;
  return nullptr;
}

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool isNameChar(char c) { return !isSpace(c) && c != '=' && c != '>' && c != '/' && c != '<' && c != '"' && c != '\''; }

class Scanner {
 public:
  explicit Scanner(std::string_view t) : t_(t) {}

  Outline run() {
    Outline o;
    std::vector<uint32_t> open;  // elements whose end tag is still to come
    while (p_ < t_.size()) {
      if (t_[p_] != '<') {
        const size_t lt = t_.find('<', p_);
        p_ = lt == std::string_view::npos ? t_.size() : lt;
        continue;
      }
      if (starts("<!--")) {
        skipPast("-->");
      } else if (starts("<![CDATA[")) {
        skipPast("]]>");
      } else if (starts("<?")) {
        skipPast("?>");
      } else if (starts("<!")) {
        skipDeclaration();
      } else if (starts("</")) {
        const size_t lt = p_;
        p_ += 2;
        const std::string name = readName();
        skipSpace();
        expect('>');
        if (open.empty() || o.elements[open.back()].name != name)
          throw OutlineError("end tag '" + name + "' does not close the open element", lt);
        OutlineElement& e = o.elements[open.back()];
        e.contentEnd = lt;
        e.end = p_;
        open.pop_back();
      } else {
        const uint32_t index = uint32_t(o.elements.size());
        if (open.empty() && index > 0) throw OutlineError("a second root element", p_);
        OutlineElement e;
        e.begin = p_++;
        e.name = readName();
        if (e.name.empty()) throw OutlineError("an element without a name", e.begin);
        for (;;) {
          skipSpace();
          if (p_ >= t_.size()) throw OutlineError("start tag '" + e.name + "' is not closed", e.begin);
          if (t_[p_] == '>') {
            ++p_;
            break;
          }
          if (starts("/>")) {
            p_ += 2;
            e.selfClosing = true;
            break;
          }
          OutlineAttribute a;
          a.begin = p_;
          a.name = readName();
          if (a.name.empty()) throw OutlineError("an attribute without a name", p_);
          skipSpace();
          expect('=');
          skipSpace();
          if (p_ >= t_.size() || (t_[p_] != '"' && t_[p_] != '\''))
            throw OutlineError("attribute '" + a.name + "' has no quoted value", p_);
          a.quote = t_[p_++];
          a.valueBegin = p_;
          const size_t q = t_.find(a.quote, p_);
          if (q == std::string_view::npos) throw OutlineError("attribute '" + a.name + "' is not closed", a.begin);
          a.valueEnd = q;
          p_ = q + 1;
          e.attributes.push_back(std::move(a));
        }
        e.startTagEnd = p_;
        if (!open.empty()) {
          e.parent = open.back();
          o.elements[open.back()].children.push_back(index);
        }
        if (e.selfClosing) {
          e.contentEnd = e.end = p_;
          o.elements.push_back(std::move(e));
        } else {
          o.elements.push_back(std::move(e));
          open.push_back(index);
        }
      }
    }
    if (!open.empty()) throw OutlineError("element '" + o.elements[open.back()].name + "' is not closed", t_.size());
    if (o.elements.empty()) throw OutlineError("no root element", 0);
    return o;
  }

 private:
  bool starts(const char* s) const { return t_.compare(p_, std::strlen(s), s) == 0; }
  void skipPast(const char* s) {
    const size_t at = t_.find(s, p_);
    if (at == std::string_view::npos) throw OutlineError(std::string("no closing '") + s + "'", p_);
    p_ = at + std::strlen(s);
  }
  void skipDeclaration() {  // <!DOCTYPE ...>, with quoted strings and one level of [ ... ]
    const size_t start = p_;
    char quote = 0;
    int bracket = 0;
    for (++p_; p_ < t_.size(); ++p_) {
      const char c = t_[p_];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '[') {
        ++bracket;
      } else if (c == ']') {
        --bracket;
      } else if (c == '>' && bracket <= 0) {
        ++p_;
        return;
      }
    }
    throw OutlineError("a declaration is not closed", start);
  }
  void skipSpace() {
    while (p_ < t_.size() && isSpace(t_[p_])) ++p_;
  }
  std::string readName() {
    const size_t b = p_;
    while (p_ < t_.size() && isNameChar(t_[p_])) ++p_;
    return std::string(t_.substr(b, p_ - b));
  }
  void expect(char c) {
    if (p_ >= t_.size() || t_[p_] != c) throw OutlineError(std::string("expected '") + c + "'", p_);
    ++p_;
  }

  std::string_view t_;
  size_t p_ = 0;
};

void appendUtf8(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += char(0xE0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xF0 | (cp >> 18));
    out += char(0x80 | ((cp >> 12) & 0x3F));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  }
}

}  // namespace

Outline Outline::scan(std::string_view text) { return Scanner(text).run(); }

std::string decodeAttributeValue(std::string_view raw) {
  std::string out;
  out.reserve(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] != '&') {
      out += raw[i];
      continue;
    }
    const size_t semi = raw.find(';', i);
    if (semi == std::string_view::npos) {
      out += raw.substr(i);
      break;
    }
    const std::string_view ref = raw.substr(i + 1, semi - i - 1);
    if (ref == "lt") {
      out += '<';
    } else if (ref == "gt") {
      out += '>';
    } else if (ref == "amp") {
      out += '&';
    } else if (ref == "quot") {
      out += '"';
    } else if (ref == "apos") {
      out += '\'';
    } else if (ref.size() > 1 && ref[0] == '#') {
      const bool hex = ref[1] == 'x';
      uint32_t cp = 0;
      for (size_t k = hex ? 2 : 1; k < ref.size(); ++k) {
        const char c = ref[k];
        const int d = c >= '0' && c <= '9'          ? c - '0'
                      : hex && c >= 'a' && c <= 'f' ? c - 'a' + 10
                      : hex && c >= 'A' && c <= 'F' ? c - 'A' + 10
                                                    : -1;
        if (d < 0 || cp > 0x10FFFF) {
          cp = 0xFFFD;
          break;
        }
        cp = cp * (hex ? 16 : 10) + uint32_t(d);
      }
      appendUtf8(out, cp > 0x10FFFF ? 0xFFFD : cp);
    } else {
      out += raw.substr(i, semi - i + 1);
    }
    i = semi;
  }
  return out;
}

std::pair<int, int> lineAndColumn(std::string_view text, size_t offset) {
  int line = 1;
  size_t lineStart = 0;
  for (size_t i = 0; i < offset && i < text.size(); ++i)
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  return {line, int(offset - lineStart) + 1};
}

}  // namespace hanim::pha::edit
