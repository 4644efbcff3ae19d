#include "converters/x3d2ogre/stylesheet.h"

#include "converters/x3d2ogre/xslt_extensions.h"
#include "core/xml_document.h"

#include <libexslt/exslt.h>
#include <libxml/parser.h>
#include <libxml/xmlerror.h>
#include <libxslt/documents.h>
#include <libxslt/security.h>
#include <libxslt/transform.h>
#include <libxslt/variables.h>
#include <libxslt/xsltInternals.h>
#include <libxslt/xsltutils.h>

#include <climits>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>

#include <sys/stat.h>

namespace hanim::x3d {

namespace {

// Messages of the current thread's compilation/transformation, and the folder it may read from.
thread_local std::string tMessages;
thread_local std::string tAllowedDir;

void collectError(void*, const char* fmt, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  if (tMessages.size() < 4096) tMessages += buf;
}

std::string realDir(const std::string& path) {
  char buf[PATH_MAX];
  if (!realpath(path.c_str(), buf)) return {};
  return buf;
}

/// Reading is allowed only below the stylesheet's folder (its imports and includes).
int checkRead(xsltSecurityPrefsPtr, xsltTransformContextPtr, const char* value) {
  if (!value || tAllowedDir.empty()) return 0;
  std::string v = value;
  if (v.rfind("file://", 0) == 0) v = v.substr(7);
  if (v.find("://") != std::string::npos) return 0;
  const std::string r = realDir(v);
  if (r.empty()) return 0;
  return r.compare(0, tAllowedDir.size() + 1, tAllowedDir + "/") == 0 ? 1 : 0;
}

/// Loads stylesheets and document() targets without DTDs, entity substitution or network (libxslt's
/// default loader parses with XML_PARSE_NOENT | XML_PARSE_DTDLOAD).
xmlDocPtr safeLoader(const xmlChar* uri, xmlDictPtr dict, int, void*, xsltLoadType) {
  if (!uri || !checkRead(nullptr, nullptr, reinterpret_cast<const char*>(uri))) {
    collectError(nullptr, "reading '%s' is not allowed (only files in the stylesheet folder)\n",
                 uri ? reinterpret_cast<const char*>(uri) : "");
    return nullptr;
  }
  xmlParserCtxtPtr p = xmlNewParserCtxt();
  if (!p) return nullptr;
  if (dict) {
    if (p->dict) xmlDictFree(p->dict);
    p->dict = dict;
    xmlDictReference(dict);
  }
  xmlDocPtr doc = xmlCtxtReadFile(p, reinterpret_cast<const char*>(uri), nullptr, XML_PARSE_NONET | XML_PARSE_NOCDATA);
  const bool ok = p->wellFormed;
  xmlFreeParserCtxt(p);
  if (doc && (!ok || (doc->intSubset && doc->intSubset->entities))) {
    collectError(nullptr, "'%s' is not well-formed or declares entities\n", reinterpret_cast<const char*>(uri));
    xmlFreeDoc(doc);
    return nullptr;
  }
  return doc;
}

xsltSecurityPrefsPtr lockedPrefs() {
  static xsltSecurityPrefsPtr prefs = [] {
    xsltSecurityPrefsPtr p = xsltNewSecurityPrefs();
    xsltSetSecurityPrefs(p, XSLT_SECPREF_WRITE_FILE, xsltSecurityForbid);
    xsltSetSecurityPrefs(p, XSLT_SECPREF_CREATE_DIRECTORY, xsltSecurityForbid);
    xsltSetSecurityPrefs(p, XSLT_SECPREF_READ_NETWORK, xsltSecurityForbid);
    xsltSetSecurityPrefs(p, XSLT_SECPREF_WRITE_NETWORK, xsltSecurityForbid);
    xsltSetSecurityPrefs(p, XSLT_SECPREF_READ_FILE, checkRead);
    return p;
  }();
  return prefs;
}

void initOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    xmlInitParser();
    exsltRegisterAll();
    registerXsltExtensions();
    xsltSetDefaultSecurityPrefs(lockedPrefs());
    xsltSetLoaderFunc(safeLoader);
    xsltSetGenericErrorFunc(nullptr, collectError);
  });
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s;
}

}  // namespace

struct Stylesheet::Impl {
  xsltStylesheetPtr style = nullptr;
  std::string dir;
  ~Impl() {
    if (style) xsltFreeStylesheet(style);
  }
};

Stylesheet::Stylesheet(Stylesheet&&) noexcept = default;
Stylesheet& Stylesheet::operator=(Stylesheet&&) noexcept = default;
Stylesheet::~Stylesheet() = default;

Stylesheet Stylesheet::load(const std::string& path) {
  initOnce();
  Stylesheet s;
  s.path_ = path;
  s.impl_ = std::make_unique<Impl>();
  const size_t slash = path.find_last_of('/');
  s.impl_->dir = realDir(slash == std::string::npos ? "." : path.substr(0, slash));
  if (s.impl_->dir.empty()) throw InputError(path, 0, 0, "stylesheet folder does not exist", "xslt");
  tMessages.clear();
  tAllowedDir = s.impl_->dir;
  // Parsed with core's safe reader, which puts each element at the line of its '<' even when its
  // start tag runs over several lines: the result tree's elements carry those lines
  // (result_tree.h), and diagnostics about them point at the start of the instruction.
  xmlDoc* doc = nullptr;
  try {
    doc = XmlDocument::parseFile(path).release();
  } catch (const InputError& e) {
    tAllowedDir.clear();
    throw InputError(path, e.diagnostic.line, e.diagnostic.column, "cannot read stylesheet: " + e.diagnostic.message,
                     "xslt");
  }
  s.impl_->style = xsltParseStylesheetDoc(doc);
  if (!s.impl_->style) xmlFreeDoc(doc);
  tAllowedDir.clear();
  if (!s.impl_->style)
    throw InputError(path, 0, 0,
                     "cannot compile stylesheet: " + trimmed(tMessages.empty() ? "unreadable or not XSLT" : tMessages),
                     "xslt");
  return s;
}

std::shared_ptr<const Stylesheet> Stylesheet::cached(const std::string& path) {
  struct Entry {
    off_t size = -1;
    time_t mtime = 0;
    long mtimeNs = 0;
    std::shared_ptr<const Stylesheet> style;
  };
  static std::mutex mutex;
  static std::map<std::string, Entry> cache;
  struct stat st {};
  const bool known = stat(path.c_str(), &st) == 0;
  std::lock_guard<std::mutex> lock(mutex);
  Entry& e = cache[path];
  if (!e.style || !known || e.size != st.st_size || e.mtime != st.st_mtim.tv_sec || e.mtimeNs != st.st_mtim.tv_nsec) {
    e.style = std::make_shared<const Stylesheet>(load(path));
    e.size = known ? st.st_size : -1;
    e.mtime = known ? st.st_mtim.tv_sec : 0;
    e.mtimeNs = known ? st.st_mtim.tv_nsec : 0;
  }
  return e.style;
}

void Stylesheet::DocFree::operator()(xmlDoc* d) const {
  if (d) xmlFreeDoc(d);
}

Stylesheet::Result Stylesheet::transform(const xmlDoc* input,
                                         const std::vector<std::pair<std::string, std::string>>& params) const {
  tMessages.clear();
  tAllowedDir = impl_->dir;
  xmlDocPtr in = const_cast<xmlDocPtr>(input);
  xsltTransformContextPtr ctxt = xsltNewTransformContext(impl_->style, in);
  if (!ctxt) throw InputError(path_, 0, 0, "cannot create the transformation context", "xslt");
  xsltSetCtxtSecurityPrefs(lockedPrefs(), ctxt);
  xsltSetTransformErrorFunc(ctxt, nullptr, collectError);
  std::vector<const char*> p;
  for (const auto& [k, v] : params) {
    p.push_back(k.c_str());
    p.push_back(v.c_str());
  }
  p.push_back(nullptr);
  xsltQuoteUserParams(ctxt, p.data());
  xmlDocPtr out = xsltApplyStylesheetUser(impl_->style, in, nullptr, nullptr, nullptr, ctxt);
  const bool failed = !out || ctxt->state == XSLT_STATE_ERROR || ctxt->state == XSLT_STATE_STOPPED;
  xsltFreeTransformContext(ctxt);
  tAllowedDir.clear();
  if (failed) {
    if (out) xmlFreeDoc(out);
    throw InputError(path_, 0, 0, "stylesheet failed: " + trimmed(tMessages.empty() ? "unknown error" : tMessages),
                     "xslt");
  }
  return Result(out);
}

}  // namespace hanim::x3d
