#include "pha/parser.h"

#include "pha/name_syntax.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <unordered_map>

namespace hanim::pha {

const std::string& Location::fileName() const {
  static const std::string empty;
  return file ? *file : empty;
}

const Template* Call::templateOf(std::string_view attribute) const {
  for (const Template& t : templates)
    if (t.attribute == attribute) return &t;
  return nullptr;
}

const Template* Sequence::templateOf(std::string_view attribute) const {
  for (const Template& t : templates)
    if (t.attribute == attribute) return &t;
  return nullptr;
}

const Param* Procedure::findParam(std::string_view name) const {
  for (const Param& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

const Procedure* Module::find(const std::string& name) const {
  for (const Procedure& p : procedures)
    if (p.name == name) return &p;
  return nullptr;
}

namespace {

bool isXmlSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isXmlSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && isXmlSpace(s.back())) s.remove_suffix(1);
  return s;
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::optional<double> parseDouble(std::string_view text) {
  const std::string_view s = trim(text);
  // Grammar of xsd:double without the special values: [+-]? (d+ (. d*)? | . d+) ([eE] [+-]? d+)?
  size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  size_t intDigits = 0, fracDigits = 0;
  while (i < s.size() && isDigit(s[i])) ++i, ++intDigits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && isDigit(s[i])) ++i, ++fracDigits;
  }
  if (intDigits + fracDigits == 0) return std::nullopt;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    size_t expDigits = 0;
    while (i < s.size() && isDigit(s[i])) ++i, ++expDigits;
    if (expDigits == 0) return std::nullopt;
  }
  if (i != s.size()) return std::nullopt;
  // strtod is locale-dependent only in the decimal point; the tools never call setlocale, so the
  // "C" locale's '.' applies.
  const std::string copy(s);
  errno = 0;
  const double v = std::strtod(copy.c_str(), nullptr);
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<uint64_t> parseCount(std::string_view text) {
  std::string_view s = trim(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  uint64_t v = 0;
  for (char c : s) {
    if (!isDigit(c)) return std::nullopt;
    const uint64_t d = uint64_t(c - '0');
    v = v > (UINT64_MAX - d) / 10 ? UINT64_MAX : v * 10 + d;
  }
  return v;
}

namespace {

class Parser {
 public:
  Parser(const XmlDocument& doc, Diagnostics& diags)
      : doc_(doc), diags_(diags), file_(std::make_shared<const std::string>(doc.name())) {}

  Module run(const std::string& dottedName) {
    Module m;
    m.path = *file_;
    m.dottedName = dottedName;
    const xmlNode* root = doc_.root();
    if (!root) {
      diags_.error(*file_, 1, 1, "the file has no root element; a PHA module starts with <pha tickLength=\"...\">",
                   "R4.2");
      return m;
    }
    m.where = where(root);
    if (nodeName(root) != "pha") {
      error(root,
            "the root element must be 'pha', not '" + std::string(nodeName(root)) + "'" +
                didYouMean(nodeName(root), {"pha"}),
            "R4.2");
      return m;
    }
    checkAttributes(root, {"tickLength", "extends"});
    if (auto base = attribute(root, "extends")) {
      const std::string problem = dottedNameProblem(*base);
      if (!problem.empty())
        error(root, "extends=\"" + *base + "\": " + problem, "D4.5");
      else
        m.extends = *base;
      m.extendsWhere = where(root);
    }
    if (auto t = attribute(root, "tickLength")) {
      if (auto v = positive(root, "tickLength", *t)) m.tickLength = *v;
    } else {
      error(root, "'pha' must have a tickLength attribute (the length of one tick in seconds)", "R4.2");
    }
    std::set<std::string> names;
    forChildren(root, "pha", {"load", "include", "procedure"}, "R4.3", [&](const xmlNode* c, std::string_view name) {
      if (name == "load") {
        m.loads.push_back(Load{where(c), source(c)});
      } else if (name == "include") {
        m.includes.push_back(Include{where(c), source(c)});
      } else {
        Procedure p = procedure(c);
        if (!p.name.empty() && !names.insert(p.name).second) {
          const Procedure* first = m.find(p.name);
          error(c,
                "procedure '" + p.name + "' is defined twice in this module (first at line " +
                    std::to_string(first ? first->where.line : 0) + "); names are unique in a module",
                "R4.6");
        } else {
          m.procedures.push_back(std::move(p));
        }
      }
    });
    return m;
  }

 private:
  Location where(const xmlNode* n) { return Location{file_, lineOf(n), column(n)}; }

  void error(const xmlNode* n, const std::string& message, const std::string& rule) {
    diags_.error(*file_, lineOf(n), column(n), message, rule);
  }

  // The column of an element's start tag. XmlDocument::columnOf scans all earlier siblings for
  // each element, which is quadratic in a procedure of 10,000 calls; the parser visits start tags
  // in document order, so it keeps, per line, where the last tag found on it ended and searches on
  // from there (linear). Results are cached per node (an element may be asked for twice).
  int column(const xmlNode* n) {
    if (auto it = columns_.find(n); it != columns_.end()) return it->second;
    const int line = lineOf(n);
    int col = 0;
    const std::string& text = doc_.text();
    if (lineStarts_.empty()) {
      lineStarts_.push_back(0);
      for (size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') lineStarts_.push_back(i + 1);
    }
    if (line > 0 && size_t(line) <= lineStarts_.size() && n->name) {
      const size_t start = lineStarts_[size_t(line) - 1];
      const size_t end = size_t(line) < lineStarts_.size() ? lineStarts_[size_t(line)] : text.size();
      size_t& from = searchFrom_[line];
      if (from < start) from = start;
      const std::string tag = "<" + std::string(nodeName(n));
      for (size_t pos = text.find(tag, from); pos != std::string::npos && pos < end; pos = text.find(tag, pos + 1)) {
        const char after = pos + tag.size() < text.size() ? text[pos + tag.size()] : ' ';
        if (after == ' ' || after == '\t' || after == '\n' || after == '\r' || after == '>' || after == '/') {
          col = int(pos - start) + 1;
          from = pos + tag.size();
          break;
        }
      }
    }
    columns_.emplace(n, col);
    return col;
  }

  static std::string didYouMean(std::string_view name, const std::vector<std::string>& valid) {
    const std::vector<std::string> near = nearestNames(name, valid, 1);
    return near.empty() ? std::string() : "; did you mean '" + near.front() + "'?";
  }

  static std::string listNames(const std::vector<std::string>& names) {
    std::string r;
    for (size_t i = 0; i < names.size(); ++i) r += (i ? (i + 1 == names.size() ? " and " : ", ") : "") + names[i];
    return r;
  }

  void checkAttributes(const xmlNode* n, const std::vector<std::string>& allowed) {
    for (const xmlAttr* a = n->properties; a; a = a->next) {
      const std::string name = reinterpret_cast<const char*>(a->name);
      bool ok = false;
      for (const std::string& s : allowed) ok = ok || s == name;
      if (ok) continue;
      std::string message = "unknown attribute '" + name + "' on '" + std::string(nodeName(n)) + "'";
      const std::string hint = didYouMean(name, allowed);
      message += hint.empty() ? (allowed.empty() ? std::string("; it takes no attributes")
                                                 : "; valid attributes: " + listNames(allowed))
                              : hint;
      error(n, message, "D4.3");
      if (!hint.empty()) diags_.items.back().suggestion = nearestNames(name, allowed, 1).front();
    }
  }

  // Calls f(child, name) for each allowed element child; reports other elements and stray text.
  template <class F>
  void forChildren(const xmlNode* n, const char* parent, const std::vector<std::string>& allowed, const char* rule,
                   F f) {
    for (const xmlNode* c = n->children; c; c = c->next) {
      if (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) {
        const char* text = reinterpret_cast<const char*>(c->content);
        if (text && !trim(text).empty()) {
          diags_.error(*file_, c->line > 0 ? int(c->line) : lineOf(n), 0,
                       "unexpected text '" + inputExcerpt(trim(text), 40) + "' inside '" + parent + "'", "D4.3");
        }
        continue;
      }
      if (c->type != XML_ELEMENT_NODE) continue;  // comments, processing instructions
      const std::string_view name = nodeName(c);
      bool ok = false;
      for (const std::string& s : allowed) ok = ok || s == name;
      if (ok) {
        f(c, name);
        continue;
      }
      std::string message = "'" + std::string(name) + "' is not allowed in '" + parent + "'";
      const std::string hint = didYouMean(name, allowed);
      message += allowed.empty() ? std::string("; it has no child elements")
                 : hint.empty()  ? "; its children are " + listNames(allowed)
                                 : hint;
      error(c, message, allowed.empty() ? "D4.3" : rule);
      if (!hint.empty()) diags_.items.back().suggestion = nearestNames(name, allowed, 1).front();
    }
  }

  void noChildren(const xmlNode* n) {
    forChildren(n, reinterpret_cast<const char*>(n->name), {}, "D4.3", [](const xmlNode*, std::string_view) {});
  }

  std::optional<double> number(const xmlNode* n, const char* attr, const std::string& text) {
    auto v = parseDouble(text);
    if (!v) {
      error(n,
            std::string(attr) + "=\"" + text +
                "\" is not a finite number (write e.g. 2, 1.5, .5 or 1e0; INF and NaN are refused)",
            "D4.8");
    }
    return v;
  }
  std::optional<double> positive(const xmlNode* n, const char* attr, const std::string& text) {
    auto v = number(n, attr, text);
    if (v && !(*v > 0)) {
      error(n, std::string(attr) + "=\"" + text + "\" must be > 0", "D4.4");
      return std::nullopt;
    }
    return v;
  }
  std::optional<double> nonNegative(const xmlNode* n, const char* attr, const std::string& text) {
    auto v = number(n, attr, text);
    if (v && *v < 0) {
      error(n, std::string(attr) + "=\"" + text + "\" must be >= 0", "D4.4");
      return std::nullopt;
    }
    if (v && *v == 0) v = 0.0;  // "-0" is 0
    return v;
  }

  std::string source(const xmlNode* n) {
    checkAttributes(n, {"src"});
    noChildren(n);
    auto src = attribute(n, "src");
    if (!src) {
      error(n, "'" + std::string(nodeName(n)) + "' must have a src attribute (a dotted name such as dir.subdir.File)",
            nodeName(n) == "load" ? "R4.4" : "R4.5");
      return {};
    }
    const std::string problem = dottedNameProblem(*src);
    if (!problem.empty()) {
      error(n, "src=\"" + *src + "\": " + problem, "D4.5");
      return {};
    }
    return *src;
  }

  // ---- language 2: templates, expressions and scopes (R10.1-R10.8) ----

  // Where the value of attribute `attr` of `n` starts (line, column of its first character), found
  // in the document text after the element's start tag; the element's place when not found.
  Location valueWhere(const xmlNode* n, std::string_view attr) {
    Location at = where(n);
    const std::string& text = doc_.text();
    if (at.line <= 0 || size_t(at.line) > lineStarts_.size() || at.column <= 0) return at;
    size_t pos = lineStarts_[size_t(at.line) - 1] + size_t(at.column) - 1;
    const size_t tagEnd = text.find('>', pos);
    for (;;) {
      pos = text.find(attr, pos + 1);
      if (pos == std::string::npos || pos > tagEnd) return at;
      if (!isXmlSpace(text[pos - 1])) continue;
      size_t q = pos + attr.size();
      while (q < text.size() && isXmlSpace(text[q])) ++q;
      if (q >= text.size() || text[q] != '=') continue;
      ++q;
      while (q < text.size() && isXmlSpace(text[q])) ++q;
      if (q >= text.size() || (text[q] != '"' && text[q] != '\'')) continue;
      ++q;
      const auto line = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), q) - lineStarts_.begin();
      return Location{file_, int(line), int(q - lineStarts_[size_t(line) - 1]) + 1};
    }
  }

  // The place of character `offset` of a value that starts at `at` (values rarely span lines; an
  // entity such as &lt; counts as one character, as in the value).
  static Location shifted(const Location& at, uint32_t offset) {
    Location r = at;
    if (r.column > 0) r.column += int(offset);
    return r;
  }

  void errorAt(const Location& at, const std::string& message, const std::string& rule) {
    diags_.error(at.fileName(), at.line, at.column, message, rule);
  }

  // An attribute value that holds '{' or '}' is a template (R10.4). Returns nullopt for a plain
  // value; a template whose pieces are all literal ("a{{b") gives its unescaped text in `literal`.
  // Syntax errors are reported (R10.4, R10.5) and give an empty template.
  std::optional<Template> templateOf(const xmlNode* n, const char* attr, const std::string& text,
                                     std::string* literal) {
    if (text.find_first_of("{}") == std::string::npos) return std::nullopt;
    Template t;
    t.attribute = attr;
    t.text = text;
    t.where = valueWhere(n, attr);
    std::string lit;
    size_t litStart = 0;
    bool ok = true;
    for (size_t i = 0; i < text.size();) {
      const char c = text[i];
      if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c) {
        lit += c, i += 2;
        continue;
      }
      if (c == '}') {
        errorAt(shifted(t.where, uint32_t(i)),
                std::string(attr) + "=\"" + text + "\": a '}' without its '{' (write }} for a literal brace)", "R10.4");
        ok = false;
        break;
      }
      if (c != '{') {
        lit += c, ++i;
        continue;
      }
      // An expression: up to the '}' that is not inside a quoted string.
      size_t j = i + 1;
      bool quoted = false;
      while (j < text.size() && (quoted || text[j] != '}')) {
        if (text[j] == '\'') quoted = !quoted;
        ++j;
      }
      if (j >= text.size()) {
        errorAt(
            shifted(t.where, uint32_t(i)),
            std::string(attr) + "=\"" + text + "\": the '{' here is not closed with '}' (write {{ for a literal brace)",
            "R10.4");
        ok = false;
        break;
      }
      if (!lit.empty()) t.pieces.push_back(Template::Piece{std::move(lit), std::nullopt, uint32_t(litStart)});
      lit.clear();
      ExpressionError err;
      auto e = parseExpression(std::string_view(text).substr(i + 1, j - i - 1), err);
      if (!e) {
        errorAt(shifted(t.where, uint32_t(i + 1 + err.offset)), std::string(attr) + "=\"" + text + "\": " + err.message,
                "R10.5");
        ok = false;
      } else {
        t.pieces.push_back(Template::Piece{{}, std::move(*e), uint32_t(i + 1)});
      }
      i = j + 1;
      litStart = i;
    }
    if (!lit.empty()) t.pieces.push_back(Template::Piece{std::move(lit), std::nullopt, uint32_t(litStart)});
    bool literalOnly = ok;
    for (const Template::Piece& p : t.pieces) literalOnly = literalOnly && !p.expr;
    if (literalOnly) {
      *literal = t.pieces.empty() ? std::string() : t.pieces[0].literal;
      return std::nullopt;
    }
    language2_ = true;
    if (!ok) t.pieces.clear();
    checkNames(t);
    return t;
  }

  // A value attribute that is always a template (arg/let value, if test, repeat count): literal
  // text becomes a one-piece template.
  Template valueTemplate(const xmlNode* n, const char* attr, const std::string& text) {
    std::string literal;
    if (auto t = templateOf(n, attr, text, &literal)) return std::move(*t);
    if (text.find_first_of("{}") == std::string::npos) literal = text;
    Template t;
    t.attribute = attr;
    t.text = text;
    t.where = valueWhere(n, attr);
    t.pieces.push_back(Template::Piece{literal, std::nullopt, 0});
    return t;
  }

  // Every name an expression reads must be visible where it is written (D10.1: scopes are lexical).
  void checkNames(const Template& t) {
    for (const Template::Piece& p : t.pieces) {
      if (!p.expr) continue;
      for (const auto& [name, offset] : p.expr->names) {
        if (visible(name)) continue;
        std::vector<std::string> all;
        for (const auto& [n, kind] : scope_) all.push_back(n);
        const auto near = nearestNames(name, all, 1);
        std::string message = t.attribute + "=\"" + t.text + "\": unknown name '" + name + "'";
        if (!near.empty())
          message += "; did you mean '" + near.front() + "'?";
        else if (all.empty())
          message += "; no param, let or loop variable is visible here";
        else
          message += "; visible here: " + quotedList(all);
        errorAt(shifted(t.where, p.offset + offset), message, "R10.5");
        if (!near.empty()) diags_.items.back().suggestion = near.front();
      }
    }
  }

  bool visible(const std::string& name) const {
    for (const auto& [n, kind] : scope_)
      if (n == name) return true;
    return false;
  }

  // R10.6: a new name must not be visible already (names are immutable; no shadowing).
  bool bind(const xmlNode* n, const std::string& name, const char* kind, const char* rule) {
    for (const auto& [known, knownKind] : scope_) {
      if (known != name) continue;
      error(n,
            std::string(kind) + " '" + name + "' is already visible here as a " + knownKind +
                "; names are bound once (choose another name)",
            rule);
      return false;
    }
    scope_.emplace_back(name, kind);
    return true;
  }

  bool variableName(const xmlNode* n, const char* element, const std::string& name, const char* rule) {
    if (isVariableName(name)) return true;
    error(n, std::string(element) + " name '" + name + "' must match [A-Za-z_][A-Za-z0-9_]* and not be and, or or not",
          rule);
    return false;
  }

  // ---- procedures and bodies ----

  Procedure procedure(const xmlNode* n) {
    Procedure p;
    p.where = where(n);
    checkAttributes(n, {"name", "virtual", "override"});
    if (auto name = attribute(n, "name")) {
      if (!isNameComponent(*name)) {
        error(n, "procedure name '" + *name + "' must match [A-Za-z_][A-Za-z0-9_-]* (no dots: dots separate modules)",
              "R4.6");
      } else {
        p.name = *name;
      }
    } else {
      error(n, "'procedure' must have a name attribute", "R4.6");
    }
    p.isVirtual = flag(n, "virtual");
    p.isOverride = flag(n, "override");
    language2_ = false;
    scope_.clear();
    // R10.1: params come first.
    const xmlNode* c = n->children;
    for (; c; c = c->next) {
      if (c->type != XML_ELEMENT_NODE) {
        if (c->type == XML_TEXT_NODE && c->content && !trim(reinterpret_cast<const char*>(c->content)).empty()) break;
        continue;
      }
      if (nodeName(c) != "param") break;
      param(c, p);
    }
    p.steps = body(n, c, "procedure");
    if (!hasStep(p.steps)) error(n, "procedure '" + p.name + "' holds no call; a procedure has one or more", "D4.7");
    p.language2 = language2_ || !p.params.empty();
    scope_.clear();
    return p;
  }

  bool flag(const xmlNode* n, const char* attr) {
    auto v = attribute(n, attr);
    if (!v) return false;
    if (*v == "true") return true;
    if (*v != "false") error(n, std::string(attr) + "=\"" + *v + "\" must be \"true\" or \"false\"", "R10.12");
    return false;
  }

  void param(const xmlNode* n, Procedure& p) {
    checkAttributes(n, {"name", "default"});
    noChildren(n);
    Param prm;
    prm.where = where(n);
    auto name = attribute(n, "name");
    if (!name) {
      error(n, "'param' must have a name attribute", "R10.1");
      return;
    }
    if (!variableName(n, "param", *name, "R10.1")) return;
    if (p.findParam(*name)) {
      error(n, "param '" + *name + "' is declared twice in procedure '" + p.name + "'", "R10.1");
      return;
    }
    prm.name = *name;
    if (auto d = attribute(n, "default")) {
      if (d->find_first_of("{}") != std::string::npos)
        error(n, "default=\"" + *d + "\": a default is a literal value, not an expression", "R10.1");
      prm.defaultValue = Value::ofLiteral(*d);
    }
    scope_.emplace_back(prm.name, "param");
    p.params.push_back(std::move(prm));
  }

  static bool hasStep(const std::vector<Step>& steps) {
    for (const Step& s : steps)
      if (!std::holds_alternative<Let>(s.item)) return true;
    return false;
  }

  // The steps of a body, from child `first` on; lets are visible to the end of the body.
  std::vector<Step> body(const xmlNode* parent, const xmlNode* first, const char* parentName) {
    std::vector<Step> r;
    const size_t scopeSize = scope_.size();
    static const std::vector<std::string> allowed = {"call", "parallel", "let", "if", "else", "repeat"};
    for (const xmlNode* c = first; c; c = c->next) {
      if (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) {
        const char* text = reinterpret_cast<const char*>(c->content);
        if (text && !trim(text).empty()) {
          diags_.error(*file_, c->line > 0 ? int(c->line) : lineOf(parent), 0,
                       "unexpected text '" + inputExcerpt(trim(text), 40) + "' inside '" + parentName + "'", "D4.3");
        }
        continue;
      }
      if (c->type != XML_ELEMENT_NODE) continue;
      const std::string_view name = nodeName(c);
      if (name == "call") {
        r.push_back(Step{call(c, false)});
      } else if (name == "parallel") {
        r.push_back(Step{parallel(c)});
      } else if (name == "let") {
        if (auto l = let(c)) r.push_back(Step{std::move(*l)});
      } else if (name == "if") {
        r.push_back(Step{ifStep(c)});
      } else if (name == "else") {
        IfStep* last = r.empty() ? nullptr : std::get_if<IfStep>(&r.back().item);
        if (!last || last->hasElse || !previousElementIs(c, "if")) {
          error(c, "'else' must follow an 'if' directly (else if is an 'if' inside the 'else')", "R10.7");
          continue;
        }
        checkAttributes(c, {});
        last->hasElse = true;
        last->elseWhere = where(c);
        last->otherwise = body(c, c->children, "else");
        if (!hasStep(last->otherwise)) error(c, "'else' holds no call; it needs one or more", "D4.7");
      } else if (name == "repeat") {
        r.push_back(Step{repeatStep(c)});
      } else if (name == "param") {
        error(c, "'param' must come first in a procedure, before any call", "R10.1");
      } else {
        std::string message = "'" + std::string(name) + "' is not allowed in '" + parentName + "'";
        const std::string hint = didYouMean(name, allowed);
        message += hint.empty() ? "; its children are " + listNames(allowed) : hint;
        error(c, message, "D4.3");
        if (!hint.empty()) diags_.items.back().suggestion = nearestNames(name, allowed, 1).front();
      }
    }
    scope_.resize(scopeSize);
    return r;
  }

  static bool previousElementIs(const xmlNode* n, std::string_view name) {
    for (const xmlNode* p = n->prev; p; p = p->prev)
      if (p->type == XML_ELEMENT_NODE) return nodeName(p) == name;
    return false;
  }

  std::optional<Let> let(const xmlNode* n) {
    checkAttributes(n, {"name", "value"});
    noChildren(n);
    language2_ = true;
    auto name = attribute(n, "name");
    auto value = attribute(n, "value");
    if (!name || !value) {
      error(n, "'let' must have a name and a value attribute", "R10.6");
      return std::nullopt;
    }
    if (!variableName(n, "let", *name, "R10.6")) return std::nullopt;
    Let l;
    l.where = where(n);
    l.name = *name;
    l.value = valueTemplate(n, "value", *value);  // the value cannot read the name it binds
    if (!bind(n, l.name, "let", "R10.6")) return std::nullopt;
    return l;
  }

  IfStep ifStep(const xmlNode* n) {
    checkAttributes(n, {"test"});
    language2_ = true;
    IfStep s;
    s.where = where(n);
    if (auto test = attribute(n, "test"))
      s.test = valueTemplate(n, "test", *test);
    else
      error(n, "'if' must have a test attribute, e.g. test=\"{style = 'limp'}\"", "R10.7");
    s.then = body(n, n->children, "if");
    if (!hasStep(s.then)) error(n, "'if' holds no call; it needs one or more", "D4.7");
    return s;
  }

  RepeatStep repeatStep(const xmlNode* n) {
    checkAttributes(n, {"count", "var"});
    language2_ = true;
    RepeatStep s;
    s.where = where(n);
    if (auto count = attribute(n, "count")) {
      s.count = valueTemplate(n, "count", *count);
      if (!s.count.pieces.empty() && !s.count.pieces[0].expr && !parseCount(*count))
        error(n, "count=\"" + *count + "\" must be a whole number written with digits only (0, 3, +3)", "R10.8");
    } else {
      error(n, "'repeat' must have a count attribute", "R10.8");
    }
    const size_t scopeSize = scope_.size();
    if (auto var = attribute(n, "var"))
      if (variableName(n, "repeat var", *var, "R10.8") && bind(n, *var, "loop variable", "R10.6")) s.var = *var;
    s.body = body(n, n->children, "repeat");
    scope_.resize(scopeSize);
    if (!hasStep(s.body)) error(n, "'repeat' holds no call; it needs one or more", "D4.7");
    return s;
  }

  Call call(const xmlNode* n, bool isBranch) {
    Call c;
    c.where = where(n);
    if (isBranch)
      checkAttributes(n, {"name", "duration", "transition", "repeat", "weight", "joints"});
    else
      checkAttributes(n, {"name", "duration", "transition", "repeat", "weight"});
    std::string literal;
    auto text = [&](const char* attr) -> std::optional<std::string> {
      auto v = attribute(n, attr);
      if (!v) return v;
      if (auto t = templateOf(n, attr, *v, &literal)) {
        c.templates.push_back(std::move(*t));
        return std::nullopt;
      }
      return v->find_first_of("{}") == std::string::npos ? *v : literal;
    };
    if (auto name = attribute(n, "name"); name && !trim(*name).empty()) {
      if (auto t = templateOf(n, "name", *name, &literal))
        c.templates.push_back(std::move(*t));
      else
        c.name = std::string(trim(name->find_first_of("{}") == std::string::npos ? *name : literal));
      if (c.name.compare(0, 6, "super.") == 0) language2_ = true;
    } else {
      error(n, "'call' must have a name attribute (a clip or a procedure)", "R4.8");
    }
    if (!attribute(n, "duration")) {
      error(n, "'call' must have a duration attribute (in ticks)", "R4.8");
    } else if (auto d = text("duration")) {
      if (auto v = positive(n, "duration", *d)) c.duration = *v;
    }
    if (auto t = text("transition")) c.transition = nonNegative(n, "transition", *t);
    if (auto r = text("repeat")) {
      auto v = parseCount(*r);
      if (!v) {
        error(n, "repeat=\"" + *r + "\" must be a whole number written with digits only (3, +3)", "D4.8");
      } else if (*v < 1) {
        error(n, "repeat=\"" + *r + "\" must be >= 1", "D4.4");
      } else {
        c.repeat = *v;
      }
    }
    if (auto w = text("weight")) weightOf(n, *w, c);
    if (isBranch) {
      if (auto j = text("joints")) c.joints = jointList(n, *j);
    }
    // R10.2: args.
    for (const xmlNode* a = n->children; a; a = a->next) {
      if (a->type == XML_TEXT_NODE || a->type == XML_CDATA_SECTION_NODE) {
        const char* t = reinterpret_cast<const char*>(a->content);
        if (t && !trim(t).empty())
          diags_.error(*file_, a->line > 0 ? int(a->line) : lineOf(n), 0,
                       "unexpected text '" + inputExcerpt(trim(t), 40) + "' inside 'call'", "D4.3");
        continue;
      }
      if (a->type != XML_ELEMENT_NODE) continue;
      if (nodeName(a) != "arg") {
        std::string message = "'" + std::string(nodeName(a)) + "' is not allowed in 'call'";
        const std::string hint = didYouMean(nodeName(a), {"arg"});
        error(a, message + (hint.empty() ? "; its children are arg" : hint), "D4.3");
        continue;
      }
      checkAttributes(a, {"name", "value"});
      noChildren(a);
      language2_ = true;
      auto name = attribute(a, "name");
      auto value = attribute(a, "value");
      if (!name || !value) {
        error(a, "'arg' must have a name and a value attribute", "R10.2");
        continue;
      }
      bool twice = false;
      for (const Arg& other : c.args) twice = twice || other.name == *name;
      if (twice) {
        error(a, "arg '" + *name + "' is passed twice in this call", "R10.2");
        continue;
      }
      c.args.push_back(Arg{where(a), *name, valueTemplate(a, "value", *value)});
    }
    return c;
  }

  void weightOf(const xmlNode* n, const std::string& w, Call& c) {
    static const char* const functions[] = {"linear", "cosine", "circular", "cubic"};
    int f = -1;
    for (int i = 0; i < 4; ++i)
      if (trim(w) == functions[i]) f = i;
    if (f >= 0)
      c.weightFunction = int8_t(f);
    else if (parseDouble(w))
      c.weight = nonNegative(n, "weight", w);
    else
      error(n,
            "weight=\"" + w + "\" is neither a weight function (linear, cosine, circular, cubic) nor a number" +
                didYouMean(trim(w), {"linear", "cosine", "circular", "cubic"}),
            "R7.6");
  }

  ParallelStep parallel(const xmlNode* n) {
    ParallelStep p;
    p.where = where(n);
    checkAttributes(n, {"duration"});
    std::string literal;
    if (auto d = attribute(n, "duration")) {
      if (auto t = templateOf(n, "duration", *d, &literal))
        p.durationT = std::move(*t);
      else
        p.duration = positive(n, "duration", d->find_first_of("{}") == std::string::npos ? *d : literal);
    }
    forChildren(n, "parallel", {"sequence", "call"}, "R9", [&](const xmlNode* c, std::string_view name) {
      Sequence s;
      s.where = where(c);
      if (name == "call") {
        Call call1 = call(c, true);
        s.joints = std::move(call1.joints);
        s.weight = call1.weight;
        for (auto it = call1.templates.begin(); it != call1.templates.end();) {
          if (it->attribute == "joints") {
            s.templates.push_back(std::move(*it));
            it = call1.templates.erase(it);
          } else {
            ++it;
          }
        }
        s.steps.push_back(Step{std::move(call1)});
      } else {
        checkAttributes(c, {"joints", "weight", "duration"});
        auto text = [&](const char* attr) -> std::optional<std::string> {
          auto v = attribute(c, attr);
          if (!v) return v;
          if (auto t = templateOf(c, attr, *v, &literal)) {
            s.templates.push_back(std::move(*t));
            return std::nullopt;
          }
          return v->find_first_of("{}") == std::string::npos ? *v : literal;
        };
        if (auto j = text("joints")) s.joints = jointList(c, *j);
        // R10.4 lists the weight of a call, not of a sequence: a sequence's weight is a number.
        if (auto w = attribute(c, "weight")) s.weight = nonNegative(c, "weight", *w);
        if (auto d = text("duration")) s.duration = positive(c, "duration", *d);
        s.steps = body(c, c->children, "sequence");
        if (!hasStep(s.steps)) error(c, "'sequence' holds no call; it needs one or more", "D4.7");
      }
      p.branches.push_back(std::move(s));
    });
    if (p.branches.empty()) error(n, "'parallel' holds no branch; it needs one or more sequence or call", "D4.7");
    return p;
  }

  std::vector<std::string> jointList(const xmlNode* n, const std::string& text) {
    std::vector<std::string> r;
    std::string cur;
    for (char c : text + " ") {
      if (isXmlSpace(c)) {
        if (!cur.empty()) r.push_back(cur), cur.clear();
      } else {
        cur += c;
      }
    }
    if (r.empty()) error(n, "joints=\"\" names no joint; leave the attribute out to drive every joint", "R9");
    return r;
  }

  const XmlDocument& doc_;
  Diagnostics& diags_;
  std::shared_ptr<const std::string> file_;
  std::vector<size_t> lineStarts_;
  std::unordered_map<int, size_t> searchFrom_;
  std::unordered_map<const xmlNode*, int> columns_;
  bool language2_ = false;  ///< the procedure being read uses language 2
  /// Names visible where the parser is (R10.6): params, lets, loop variables, with their kind.
  std::vector<std::pair<std::string, const char*>> scope_;
};

}  // namespace

Module parseModule(const XmlDocument& doc, const std::string& dottedName, Diagnostics& diags) {
  return Parser(doc, diags).run(dottedName);
}

std::optional<Module> parseModuleFile(const std::string& path, const std::string& dottedName, Diagnostics& diags) {
  try {
    const XmlDocument doc = XmlDocument::parseFile(path);
    return parseModule(doc, dottedName, diags);
  } catch (const InputError& e) {
    diags.items.push_back(e.diagnostic);
    return std::nullopt;
  }
}

}  // namespace hanim::pha
