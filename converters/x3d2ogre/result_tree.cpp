#include "converters/x3d2ogre/result_tree.h"

#include "core/rules.h"
#include "core/xml_document.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace hanim::x3d {

namespace {

bool named(const xmlNode* n, const char* name) {
  return n->type == XML_ELEMENT_NODE && std::strcmp(reinterpret_cast<const char*>(n->name), name) == 0;
}

bool inList(const char* name, std::initializer_list<const char*> list) {
  return std::any_of(list.begin(), list.end(), [&](const char* x) { return std::strcmp(x, name) == 0; });
}

/// The message text of an element (its text descendants), white space trimmed.
std::string textOf(const xmlNode* n) {
  xmlChar* c = xmlNodeGetContent(n);
  std::string s = c ? reinterpret_cast<const char*>(c) : "";
  xmlFree(c);
  const size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

ResultTree::ResultTree(xmlDoc* result, std::string stylesheet) : result_(result), stylesheet_(std::move(stylesheet)) {}

xmlNode* ResultTree::root() const {
  xmlNode* r = result_ ? xmlDocGetRootElement(result_) : nullptr;
  if (!r) throw InputError(stylesheet_, 0, 0, "the stylesheet produced no element", "xslt");
  return r;
}

bool ResultTree::isHanim(const xmlNode* n) {
  return n && n->type == XML_ELEMENT_NODE && n->ns && n->ns->href &&
         std::strcmp(reinterpret_cast<const char*>(n->ns->href), kHanimNamespace) == 0;
}

std::string ResultTree::tag(const xmlNode* n) {
  return std::string("<") + (isHanim(n) ? "h:" : "") + reinterpret_cast<const char*>(n->name) + ">";
}

int ResultTree::lineOf(const xmlNode* n) const {
  for (; n && n->type != XML_DOCUMENT_NODE; n = n->parent)
    if (n->type == XML_ELEMENT_NODE) {
      const long line = xmlGetLineNo(n);
      if (line > 0) return int(line);
    }
  return 0;
}

void ResultTree::fail(const xmlNode* n, const std::string& why) const {
  throw InputError(stylesheet_, lineOf(n), 0, why, "xslt");
}

std::vector<xmlNode*> ResultTree::children(const xmlNode* n, bool hanim) const {
  std::vector<xmlNode*> out;
  for (xmlNode* c = n->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE && isHanim(c) == hanim) out.push_back(c);
  return out;
}

std::vector<xmlNode*> ResultTree::all(const xmlNode* n, const char* name) const {
  std::vector<xmlNode*> out;
  for (xmlNode* c = n->children; c; c = c->next)
    if (named(c, name) && !isHanim(c)) out.push_back(c);
  return out;
}

xmlNode* ResultTree::one(const xmlNode* n, const char* name) const {
  const std::vector<xmlNode*> v = all(n, name);
  if (v.size() != 1) fail(n, tag(n) + " needs exactly one <" + name + "> (it has " + std::to_string(v.size()) + ")");
  return v.front();
}

void ResultTree::allowOnly(const xmlNode* n, std::initializer_list<const char*> plain,
                           std::initializer_list<const char*> hanim, std::initializer_list<const char*> elements,
                           std::initializer_list<const char*> hanimElements) const {
  for (const xmlAttr* a = n->properties; a; a = a->next) {
    const char* name = reinterpret_cast<const char*>(a->name);
    const bool h =
        a->ns && a->ns->href && std::strcmp(reinterpret_cast<const char*>(a->ns->href), kHanimNamespace) == 0;
    if (a->ns && !h)
      fail(n, tag(n) + " has the attribute " + name + " of another namespace, which the OGRE writer does not write");
    if (!inList(name, h ? hanim : plain))
      fail(n, tag(n) + " has the attribute " + (h ? "h:" : "") + name + ", which the OGRE writer does not write");
  }
  for (const xmlNode* c = n->children; c; c = c->next) {
    if (c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) {
      for (const xmlChar* t = c->content; t && *t; ++t)
        if (!std::strchr(" \t\r\n", *t)) fail(n, tag(n) + " holds text, which the OGRE writer does not write");
    } else if (c->type == XML_ELEMENT_NODE) {
      const char* name = reinterpret_cast<const char*>(c->name);
      if (!inList(name, isHanim(c) ? hanimElements : elements))
        fail(c, tag(c) + " inside " + tag(n) + " is not part of what the OGRE writer writes");
    }
    // comments and processing instructions are left out of the files
  }
}

std::string ResultTree::attr(const xmlNode* n, const char* name, bool hanim) const {
  xmlChar* v =
      hanim ? xmlGetNsProp(n, reinterpret_cast<const xmlChar*>(name), reinterpret_cast<const xmlChar*>(kHanimNamespace))
            : xmlGetNoNsProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) fail(n, tag(n) + " needs the attribute " + (hanim ? "h:" : "") + name);
  std::string s = reinterpret_cast<const char*>(v);
  xmlFree(v);
  return s;
}

std::string ResultTree::attrOr(const xmlNode* n, const char* name, const std::string& fallback, bool hanim) const {
  xmlChar* v =
      hanim ? xmlGetNsProp(n, reinterpret_cast<const xmlChar*>(name), reinterpret_cast<const xmlChar*>(kHanimNamespace))
            : xmlGetNoNsProp(n, reinterpret_cast<const xmlChar*>(name));
  if (!v) return fallback;
  std::string s = reinterpret_cast<const char*>(v);
  xmlFree(v);
  return s;
}

double ResultTree::number(const xmlNode* n, const char* name) const {
  const std::string s = attr(n, name);
  const char* b = s.c_str();
  char* e = nullptr;
  errno = 0;
  const double d = std::strtod(b, &e);
  while (e && *e && std::strchr(" \t\r\n", *e)) ++e;
  if (e == b || *e != '\0' || !std::isfinite(d)) fail(n, tag(n) + " " + name + "='" + s + "' is not a finite number");
  return d;
}

size_t ResultTree::index(const xmlNode* n, const char* name, size_t limit, const char* what, bool hanim) const {
  const std::string s = attr(n, name, hanim);
  size_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
    fail(n, tag(n) + " " + (hanim ? "h:" : "") + name + "='" + s + "' is not a 0-based index");
  if (v >= limit) fail(n, tag(n) + " " + (hanim ? "h:" : "") + name + "=" + s + ": there is no such " + what);
  return v;
}

bool ResultTree::boolean(const xmlNode* n, const char* name, bool fallback) const {
  const std::string s = attrOr(n, name, "");
  if (s.empty()) return fallback;
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  fail(n, tag(n) + " " + name + "='" + s + "' is not true or false");
}

Diagnostics ResultTree::takeDiagnostics(const NormalizedView& view) {
  std::vector<xmlNode*> found;
  xmlNode* top = root();
  for (xmlNode* n = top; n;) {
    if (isHanim(n) && named(n, "diagnostic")) {
      found.push_back(n);
    } else if (n->type == XML_ELEMENT_NODE && n->children) {
      n = n->children;
      continue;
    }
    while (n && n != top && !n->next) n = n->parent;
    if (!n || n == top) break;
    n = n->next;
  }
  if (!found.empty() && found.front() == top) fail(top, "the result is only an <h:diagnostic>");
  Diagnostics out;
  for (xmlNode* n : found) {
    const std::string sev = attr(n, "severity");
    if (sev != "note" && sev != "warning" && sev != "error")
      fail(n, "<h:diagnostic severity='" + sev + "'>: the severity is note, warning or error");
    const Severity severity = sev == "note" ? Severity::Note : sev == "warning" ? Severity::Warning : Severity::Error;
    const std::string rule = attr(n, "rule");
    if (!findRule(rule)) fail(n, "<h:diagnostic rule='" + rule + "'>: not a rule id of the catalogue (docs/rules.md)");
    std::string file = view.sourceFile();
    int line = 0, column = 0;
    const std::string ref = attrOr(n, "ref", "0");
    size_t r = 0;
    if (std::from_chars(ref.data(), ref.data() + ref.size(), r).ptr != ref.data() + ref.size())
      fail(n, "<h:diagnostic ref='" + ref + "'>: not an h:ref of the normalised document");
    if (r != 0) {
      const Node* node = view.nodeOfRef(r);
      if (!node) fail(n, "<h:diagnostic ref='" + ref + "'>: not an h:ref of the normalised document");
      file = node->place.file;
      line = node->place.line;
      column = node->place.column;
    }
    Diagnostic& d = out.add(severity, file, line, column, textOf(n), rule);
    d.node = attrOr(n, "node", "");
    d.suggestion = attrOr(n, "suggestion", "");
  }
  for (xmlNode* n : found) {
    xmlUnlinkNode(n);
    xmlFreeNode(n);
  }
  return out;
}

}  // namespace hanim::x3d
