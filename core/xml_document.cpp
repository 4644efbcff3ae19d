#include "core/xml_document.h"

#include <libxml/parser.h>
#include <libxml/xmlerror.h>

#include <sys/stat.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace hanim {

XmlDocument::XmlDocument(XmlDocument&& o) noexcept
    : doc_(o.doc_),
      name_(std::move(o.name_)),
      text_(std::move(o.text_)),
      lineStarts_(std::move(o.lineStarts_)),
      tagStarts_(std::move(o.tagStarts_)),
      marks_(std::move(o.marks_)) {
  o.doc_ = nullptr;
}

XmlDocument& XmlDocument::operator=(XmlDocument&& o) noexcept {
  if (this != &o) {
    if (doc_) xmlFreeDoc(doc_);
    doc_ = o.doc_;
    o.doc_ = nullptr;
    name_ = std::move(o.name_);
    text_ = std::move(o.text_);
    lineStarts_ = std::move(o.lineStarts_);
    tagStarts_ = std::move(o.tagStarts_);
    marks_ = std::move(o.marks_);
  }
  return *this;
}

XmlDocument::~XmlDocument() {
  // The large blocks allocated before the tree (the text, the marks) are freed first, while the tree
  // still holds the memory above them: freed after the tree, they would join the freed tree at the
  // top of the heap and glibc would give it all back to the kernel, so that the next document read
  // faults every page in again.
  std::string().swap(text_);
  std::vector<SourceMark>().swap(marks_);
  std::vector<std::pair<const xmlNode*, size_t>>().swap(tagStarts_);
  if (doc_) xmlFreeDoc(doc_);
}

xmlNode* XmlDocument::root() const { return doc_ ? xmlDocGetRootElement(doc_) : nullptr; }

namespace {

struct ErrorCapture {
  std::string message;
  int line = 0, column = 0;
};

void structuredError(void* ctx, xmlError* e) {
  auto* cap = static_cast<ErrorCapture*>(ctx);
  if (!e || e->level < XML_ERR_ERROR || !cap->message.empty()) return;
  cap->message = e->message ? e->message : "XML error";
  while (!cap->message.empty() && (cap->message.back() == '\n' || cap->message.back() == ' ')) cap->message.pop_back();
  cap->line = e->line;
  cap->column = e->int2;
}

/// Start tags as the parser meets them. libxml2 calls startElementNs once the start tag is read
/// and gives the new element the line where the tag *ends*; a start tag cannot contain a '<' (an
/// attribute value may not hold one: XML 1.0 WFC "No < in Attribute Values"), so the last '<'
/// before the parser's position is the tag's own. Its line replaces libxml2's; its offset is kept
/// for columnOf.
struct StartRecorder {
  startElementNsSAX2Func next = nullptr;
  const std::vector<size_t>* lineStarts = nullptr;  // of the source text (exact offsets only)
  std::vector<std::pair<const xmlNode*, size_t>> starts;
};
thread_local StartRecorder* tRecorder = nullptr;

void recordStart(void* ctx, const xmlChar* localname, const xmlChar* prefix, const xmlChar* uri, int nbNamespaces,
                 const xmlChar** namespaces, int nbAttributes, int nbDefaulted, const xmlChar** attributes) {
  StartRecorder* r = tRecorder;
  if (!r || !r->next) return;
  r->next(ctx, localname, prefix, uri, nbNamespaces, namespaces, nbAttributes, nbDefaulted, attributes);
  auto* ctxt = static_cast<xmlParserCtxtPtr>(ctx);
  xmlNode* node = ctxt->node;
  xmlParserInputPtr in = ctxt->input;
  if (!node || !in || !in->base || !in->cur || in->cur <= in->base) return;
  const xmlChar* lt = in->cur - 1;
  while (lt > in->base && *lt != '<') --lt;
  if (*lt != '<') return;
  const bool exact = !(in->buf && in->buf->encoder) && r->lineStarts;  // buffer bytes == source bytes
  long line = 0;
  if (exact) {
    const size_t offset = size_t(in->consumed) + size_t(lt - in->base);
    r->starts.emplace_back(node, offset);
    line = long(std::upper_bound(r->lineStarts->begin(), r->lineStarts->end(), offset) - r->lineStarts->begin());
  } else {
    line = in->line;
    for (const xmlChar* c = lt; c < in->cur; ++c) line -= *c == '\n';
  }
  if (line > 0 && line < 65535 && node->line != 65535) node->line = static_cast<unsigned short>(line);
}

void checkLimits(const xmlNode* root, const std::string& name, const XmlLimits& limits) {
  uint64_t elements = 0;
  const xmlNode* n = root;
  int depth = 1;
  for (;;) {
    if (n->type == XML_ELEMENT_NODE) {
      if (++elements > limits.maxElements)
        throw InputError(name, lineOf(n), 0, "more than " + std::to_string(limits.maxElements) + " elements", "limit");
      if (depth > limits.maxDepth)
        throw InputError(name, lineOf(n), 0, "elements nested deeper than " + std::to_string(limits.maxDepth), "limit");
    } else if (n->type == XML_ENTITY_REF_NODE) {
      throw InputError(name, lineOf(n->parent), 0,
                       "entity references are not accepted (only the predefined entities and character references)",
                       "xml.entity");
    }
    if (n->type == XML_ELEMENT_NODE && n->children) {
      n = n->children;
      ++depth;
      continue;
    }
    while (n != root && !n->next) {
      n = n->parent;
      --depth;
    }
    if (n == root) return;
    n = n->next;
  }
}

}  // namespace

XmlDocument XmlDocument::parseMemory(std::string_view text, const std::string& name, const XmlLimits& limits) {
  if (text.size() > limits.maxFileBytes)
    throw InputError(name, 0, 0, "file is larger than the limit of " + std::to_string(limits.maxFileBytes) + " bytes",
                     "limit");
  return parseText(std::string(text), name, limits);
}

XmlDocument XmlDocument::parseText(std::string text, const std::string& name, const XmlLimits& limits) {
  if (text.size() > limits.maxFileBytes)
    throw InputError(name, 0, 0, "file is larger than the limit of " + std::to_string(limits.maxFileBytes) + " bytes",
                     "limit");
  if (text.size() > size_t(INT32_MAX)) throw InputError(name, 0, 0, "file is too large for the XML parser", "limit");
  XmlDocument d;
  d.name_ = name;
  d.text_ = std::move(text);
  ErrorCapture cap;
  xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
  if (!ctxt) throw InputError(name, 0, 0, "out of memory creating the XML parser", "io");
  xmlSetStructuredErrorFunc(&cap, structuredError);
  // No NOENT (no entity substitution), no DTDLOAD/DTDATTR (nothing external), NONET, no HUGE
  // (libxml2's own size and depth limits stay on). BIG_LINES keeps line numbers past 65535.
  const int options =
      XML_PARSE_NONET | XML_PARSE_NOWARNING | XML_PARSE_NOERROR | XML_PARSE_BIG_LINES | XML_PARSE_NOCDATA;
  d.lineStarts_.push_back(0);
  for (const char* c = d.text_.data();
       (c = static_cast<const char*>(std::memchr(c, '\n', size_t(d.text_.data() + d.text_.size() - c)))); ++c)
    d.lineStarts_.push_back(size_t(c - d.text_.data()) + 1);
  StartRecorder recorder;
  recorder.next = ctxt->sax ? ctxt->sax->startElementNs : nullptr;
  recorder.lineStarts = &d.lineStarts_;
  if (recorder.next) ctxt->sax->startElementNs = recordStart;
  StartRecorder* outer = tRecorder;
  tRecorder = &recorder;
  d.doc_ = xmlCtxtReadMemory(ctxt, d.text_.data(), int(d.text_.size()), name.c_str(), nullptr, options);
  tRecorder = outer;
  const bool wellFormed = ctxt->wellFormed;
  xmlFreeParserCtxt(ctxt);
  xmlSetStructuredErrorFunc(nullptr, nullptr);
  if (!d.doc_ || !wellFormed) {
    if (d.doc_) {
      xmlFreeDoc(d.doc_);
      d.doc_ = nullptr;
    }
    if (cap.message.empty()) cap.message = "not well-formed XML";
    throw InputError(name, cap.line, cap.column, "XML: " + cap.message, "xml");
  }
  if (d.doc_->intSubset && d.doc_->intSubset->entities) {
    const size_t at = d.text_.find("<!DOCTYPE");
    const int line =
        at == std::string::npos ? 0 : 1 + int(std::count(d.text_.begin(), d.text_.begin() + long(at), '\n'));
    throw InputError(name, line, 0,
                     "the document declares entities in its DOCTYPE; entity declarations are refused (entity expansion "
                     "and external entities are unsafe)",
                     "xml.entity");
  }
  if (!d.root()) throw InputError(name, 0, 0, "XML document has no root element", "xml");
  d.tagStarts_ = std::move(recorder.starts);
  std::sort(d.tagStarts_.begin(), d.tagStarts_.end());
  checkLimits(d.root(), name, limits);
  return d;
}

std::string readInputFile(const std::string& path, uint64_t maxBytes) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    throw InputError(path, 0, 0, std::string("cannot read file: ") + std::strerror(errno), "io");
  if (!S_ISREG(st.st_mode)) throw InputError(path, 0, 0, "not a regular file", "io");
  const std::string tooLarge = "file is larger than the limit of " + std::to_string(maxBytes) + " bytes";
  if (uint64_t(st.st_size) > maxBytes) throw InputError(path, 0, 0, tooLarge, "limit");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, std::string("cannot read file: ") + std::strerror(errno), "io");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, 0, 0, "read error", "io");
  if (uint64_t(text.size()) > maxBytes) throw InputError(path, 0, 0, tooLarge, "limit");  // grew since stat
  return text;
}

XmlDocument XmlDocument::parseFile(const std::string& path, const XmlLimits& limits) {
  return parseText(readInputFile(path, limits.maxFileBytes), path, limits);
}

XmlDocument XmlDocument::adopt(xmlDoc* doc, const std::string& name, std::string text, std::vector<SourceMark> marks) {
  XmlDocument d;
  d.doc_ = doc;
  d.name_ = name;
  d.text_ = std::move(text);
  d.marks_ = std::move(marks);
  // Each marked element and attribute finds its mark through its _private field (libxml2's slot
  // for the application; both structures start with it): index + 1.
  for (size_t i = 0; i < d.marks_.size(); ++i)
    static_cast<xmlNode*>(const_cast<void*>(d.marks_[i].what))->_private = reinterpret_cast<void*>(i + 1);
  return d;
}

const SourceMark* XmlDocument::mark(const void* what) const {
  if (marks_.empty() || !what) return nullptr;
  const size_t i = reinterpret_cast<size_t>(static_cast<const xmlNode*>(what)->_private);
  return i >= 1 && i <= marks_.size() && marks_[i - 1].what == what ? &marks_[i - 1] : nullptr;
}

int XmlDocument::lineAt(const xmlNode* n) const {
  if (!marks_.empty())
    if (const SourceMark* m = mark(n)) return m->line;
  return lineOf(n);
}

int XmlDocument::columnOf(const xmlNode* n) const {
  if (!marks_.empty()) {
    const SourceMark* m = mark(n);
    return m ? m->column : 0;
  }
  const int line = lineOf(n);
  if (line <= 0 || !n->name) return 0;
  if (!tagStarts_.empty()) {
    auto it = std::lower_bound(tagStarts_.begin(), tagStarts_.end(), std::make_pair(n, size_t(0)));
    if (it != tagStarts_.end() && it->first == n) {
      const size_t offset = it->second;
      if (size_t(line) > lineStarts_.size()) return 0;
      const size_t start = lineStarts_[size_t(line) - 1];
      const size_t end = size_t(line) < lineStarts_.size() ? lineStarts_[size_t(line)] : text_.size();
      return offset >= start && offset < end ? int(offset - start) + 1 : 0;
    }
  }
  if (lineStarts_.empty()) {
    lineStarts_.push_back(0);
    for (size_t i = 0; i < text_.size(); ++i)
      if (text_[i] == '\n') lineStarts_.push_back(i + 1);
  }
  if (size_t(line) > lineStarts_.size()) return 0;
  const size_t start = lineStarts_[size_t(line) - 1];
  const size_t end = size_t(line) < lineStarts_.size() ? lineStarts_[size_t(line)] : text_.size();
  const std::string tag = "<" + std::string(reinterpret_cast<const char*>(n->name));
  // The element's start tag is on its line; for several same-named tags on one line, count
  // earlier siblings with the same line to pick the right one.
  int nth = 0;
  // Siblings come in document order, so their lines never decrease: stop at the first earlier
  // line (scanning every sibling made columnOf, called for each element, quadratic in long
  // sibling lists such as a Scene or a Group with thousands of children).
  for (const xmlNode* s = n->prev; s; s = s->prev) {
    if (s->type != XML_ELEMENT_NODE) continue;
    const int sl = lineOf(s);
    if (sl < line) break;
    if (sl == line && xmlStrEqual(s->name, n->name)) ++nth;
  }
  size_t pos = start;
  while (true) {
    pos = text_.find(tag, pos);
    if (pos == std::string::npos || pos >= end) {
      // libxml2 reports the line where the start tag ends; a multi-line tag starts earlier
      return 0;
    }
    const char after = pos + tag.size() < text_.size() ? text_[pos + tag.size()] : ' ';
    if (after == ' ' || after == '\t' || after == '\n' || after == '\r' || after == '>' || after == '/') {
      if (nth-- == 0) return int(pos - start) + 1;
    }
    pos += tag.size();
  }
}

std::optional<std::string> attribute(const xmlNode* n, const char* name) {
  for (const xmlAttr* a = n->properties; a; a = a->next) {
    if (a->ns == nullptr && xmlStrEqual(a->name, reinterpret_cast<const xmlChar*>(name))) {
      xmlChar* v = xmlNodeListGetString(n->doc, a->children, 1);
      std::string r = v ? reinterpret_cast<const char*>(v) : "";
      xmlFree(v);
      return r;
    }
  }
  return std::nullopt;
}

xmlNode* child(const xmlNode* n, const char* name) {
  for (xmlNode* c = n->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE && xmlStrEqual(c->name, reinterpret_cast<const xmlChar*>(name))) return c;
  return nullptr;
}

int lineOf(const xmlNode* n) { return n ? std::max(0, int(xmlGetLineNo(n))) : 0; }

std::string formatFloat(float v) {
  char buf[32];
  return std::string(buf, formatFloatTo(buf, v));
}

size_t formatFloatTo(char* buf, float v) {
  if (v == 0.0f) {  // also -0
    buf[0] = '0';
    return 1;
  }
  // same digits as printf("%.9g"), without the locale and much faster
  auto r = std::to_chars(buf, buf + 31, v, std::chars_format::general, 9);
  return size_t(r.ptr - buf);
}

std::string formatDouble(double v) {
  char buf[32];
  return std::string(buf, formatDoubleTo(buf, v));
}

size_t formatDoubleTo(char* buf, double v) {
  if (v == 0.0) {
    buf[0] = '0';
    return 1;
  }
  auto r = std::to_chars(buf, buf + 31, v);  // shortest round-trip form
  return size_t(r.ptr - buf);
}

std::string xmlEscape(std::string_view s) {
  std::string r;
  r.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        r += "&amp;";
        break;
      case '<':
        r += "&lt;";
        break;
      case '>':
        r += "&gt;";
        break;
      case '"':
        r += "&quot;";
        break;
      case '\'':
        r += "&apos;";
        break;
      default:
        r += c;
    }
  }
  return r;
}

}  // namespace hanim
