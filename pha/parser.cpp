#include "pha/parser.h"

#include "pha/name_syntax.h"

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
    checkAttributes(root, {"tickLength"});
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
                       "unexpected text '" + std::string(trim(text).substr(0, 40)) + "' inside '" + parent + "'",
                       "D4.3");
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

  std::vector<std::string> joints(const xmlNode* n) {
    std::vector<std::string> r;
    auto text = attribute(n, "joints");
    if (!text) return r;
    std::string cur;
    for (char c : *text + " ") {
      if (isXmlSpace(c)) {
        if (!cur.empty()) r.push_back(cur), cur.clear();
      } else {
        cur += c;
      }
    }
    if (r.empty()) error(n, "joints=\"\" names no joint; leave the attribute out to drive every joint", "R9");
    return r;
  }

  std::optional<double> weight(const xmlNode* n) {
    auto text = attribute(n, "weight");
    return text ? nonNegative(n, "weight", *text) : std::nullopt;
  }

  Procedure procedure(const xmlNode* n) {
    Procedure p;
    p.where = where(n);
    checkAttributes(n, {"name"});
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
    p.steps = steps(n, "procedure");
    if (p.steps.empty()) error(n, "procedure '" + p.name + "' holds no call; a procedure has one or more", "D4.7");
    return p;
  }

  std::vector<Step> steps(const xmlNode* n, const char* parent) {
    std::vector<Step> r;
    forChildren(n, parent, {"call", "parallel"}, "D4.3", [&](const xmlNode* c, std::string_view name) {
      if (name == "call")
        r.push_back(Step{call(c, false)});
      else
        r.push_back(Step{parallel(c)});
    });
    return r;
  }

  Call call(const xmlNode* n, bool isBranch) {
    Call c;
    c.where = where(n);
    if (isBranch)
      checkAttributes(n, {"name", "duration", "transition", "repeat", "weight", "joints"});
    else
      checkAttributes(n, {"name", "duration", "transition", "repeat", "weight"});
    noChildren(n);
    if (auto name = attribute(n, "name"); name && !trim(*name).empty()) {
      c.name = std::string(trim(*name));
    } else {
      error(n, "'call' must have a name attribute (a clip or a procedure)", "R4.8");
    }
    if (auto d = attribute(n, "duration")) {
      if (auto v = positive(n, "duration", *d)) c.duration = *v;
    } else {
      error(n, "'call' must have a duration attribute (in ticks)", "R4.8");
    }
    if (auto t = attribute(n, "transition")) c.transition = nonNegative(n, "transition", *t);
    if (auto r = attribute(n, "repeat")) {
      auto v = parseCount(*r);
      if (!v) {
        error(n, "repeat=\"" + *r + "\" must be a whole number written with digits only (3, +3)", "D4.8");
      } else if (*v < 1) {
        error(n, "repeat=\"" + *r + "\" must be >= 1", "D4.4");
      } else {
        c.repeat = *v;
      }
    }
    if (auto w = attribute(n, "weight")) {
      static const char* const functions[] = {"linear", "cosine", "circular", "cubic"};
      int f = -1;
      for (int i = 0; i < 4; ++i)
        if (trim(*w) == functions[i]) f = i;
      if (f >= 0)
        c.weightFunction = int8_t(f);
      else if (parseDouble(*w))
        c.weight = nonNegative(n, "weight", *w);
      else
        error(n,
              "weight=\"" + *w + "\" is neither a weight function (linear, cosine, circular, cubic) nor a number" +
                  didYouMean(trim(*w), {"linear", "cosine", "circular", "cubic"}),
              "R7.6");
    }
    if (isBranch) c.joints = joints(n);
    return c;
  }

  ParallelStep parallel(const xmlNode* n) {
    ParallelStep p;
    p.where = where(n);
    checkAttributes(n, {"duration"});
    if (auto d = attribute(n, "duration")) p.duration = positive(n, "duration", *d);
    forChildren(n, "parallel", {"sequence", "call"}, "R9", [&](const xmlNode* c, std::string_view name) {
      Sequence s;
      s.where = where(c);
      if (name == "call") {
        Call call1 = call(c, true);
        s.joints = std::move(call1.joints);
        s.weight = call1.weight;
        s.steps.push_back(Step{std::move(call1)});
      } else {
        checkAttributes(c, {"joints", "weight"});
        s.joints = joints(c);
        s.weight = weight(c);
        s.steps = steps(c, "sequence");
        if (s.steps.empty()) error(c, "'sequence' holds no call; it needs one or more", "D4.7");
      }
      p.branches.push_back(std::move(s));
    });
    if (p.branches.empty()) error(n, "'parallel' holds no branch; it needs one or more sequence or call", "D4.7");
    return p;
  }

  const XmlDocument& doc_;
  Diagnostics& diags_;
  std::shared_ptr<const std::string> file_;
  std::vector<size_t> lineStarts_;
  std::unordered_map<int, size_t> searchFrom_;
  std::unordered_map<const xmlNode*, int> columns_;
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
