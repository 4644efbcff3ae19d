#include "converters/x3d2ogre/xslt_extensions.h"


#include "core/quaternion.h"
#include "core/xml_document.h"

#include <libxml/xpathInternals.h>
#include <libxslt/extensions.h>
#include <libxslt/xsltutils.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

namespace hanim::x3d {

namespace {

bool parseNumbers(const xmlChar* s, std::vector<double>& out, size_t n) {
  out.clear();
  const char* p = reinterpret_cast<const char*>(s);
  const char* end = p + std::strlen(p);
  while (p < end) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\n')) ++p;
    if (p >= end) break;
    double v = 0;
    auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc() || !std::isfinite(v)) return false;
    out.push_back(v);
    p = r.ptr;
  }
  return out.size() == n;
}

/// Pops `count` string arguments of `sizes` numbers each; raises an XPath error on mismatch.
bool popArgs(xmlXPathParserContextPtr ctxt, int nargs, std::vector<std::vector<double>>& args,
             const std::vector<size_t>& sizes, const char* fn) {
  if (nargs != int(sizes.size())) {
    xsltTransformError(xsltXPathGetTransformContext(ctxt), nullptr, nullptr, "h:%s takes %d arguments\n", fn,
                       int(sizes.size()));
    xmlXPathSetArityError(ctxt);
    return false;
  }
  args.assign(sizes.size(), {});
  for (int i = nargs - 1; i >= 0; --i) {
    xmlChar* s = xmlXPathPopString(ctxt);
    const bool ok = s && parseNumbers(s, args[size_t(i)], sizes[size_t(i)]);
    if (!ok) {
      xsltTransformError(xsltXPathGetTransformContext(ctxt), nullptr, nullptr,
                         "h:%s: argument %d '%s' is not %d finite numbers\n", fn, i + 1,
                         s ? reinterpret_cast<const char*>(s) : "", int(sizes[size_t(i)]));
      xmlFree(s);
      xmlXPathSetTypeError(ctxt);
      return false;
    }
    xmlFree(s);
  }
  return true;
}

void pushNumbers(xmlXPathParserContextPtr ctxt, const std::vector<double>& v) {
  std::string s;
  char buf[32];
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) s += ' ';
    s.append(buf, formatDoubleTo(buf, v[i]));
  }
  valuePush(ctxt, xmlXPathNewString(reinterpret_cast<const xmlChar*>(s.c_str())));
}

std::vector<double> axisAngle(const glm::dquat& q) {
  const AxisAngle aa = toAxisAngle(q);
  return {aa.angle, aa.axis.x, aa.axis.y, aa.axis.z};
}

glm::dquat quat(const std::vector<double>& v) { return glm::dquat(v[0], v[1], v[2], v[3]); }

void fnAxisAngle(xmlXPathParserContextPtr ctxt, int nargs) {
  std::vector<std::vector<double>> a;
  if (!popArgs(ctxt, nargs, a, {4}, "axis-angle")) return;
  pushNumbers(ctxt, axisAngle(quat(a[0])));
}

void fnDeltaTranslate(xmlXPathParserContextPtr ctxt, int nargs) {
  std::vector<std::vector<double>> a;
  if (!popArgs(ctxt, nargs, a, {3, 3}, "delta-translate")) return;
  // Through float, as the model holds floats: the delta of the float values, computed in double.
  pushNumbers(ctxt, {double(float(a[0][0])) - double(float(a[1][0])), double(float(a[0][1])) - double(float(a[1][1])),
                     double(float(a[0][2])) - double(float(a[1][2]))});
}

void fnDeltaRotate(xmlXPathParserContextPtr ctxt, int nargs) {
  std::vector<std::vector<double>> a;
  if (!popArgs(ctxt, nargs, a, {4, 4}, "delta-rotate")) return;
  glm::dquat key = quat(a[0]), bind = quat(a[1]);
  if (glm::length(key) < 1e-12 || glm::length(bind) < 1e-12) {
    xsltTransformError(xsltXPathGetTransformContext(ctxt), nullptr, nullptr, "h:delta-rotate: zero quaternion\n");
    xmlXPathSetTypeError(ctxt);
    return;
  }
  pushNumbers(ctxt, axisAngle(glm::normalize(glm::inverse(glm::normalize(bind)) * glm::normalize(key))));
}

void fnDeltaScale(xmlXPathParserContextPtr ctxt, int nargs) {
  std::vector<std::vector<double>> a;
  if (!popArgs(ctxt, nargs, a, {3, 3}, "delta-scale")) return;
  for (double b : a[1])
    if (b == 0.0) {
      xsltTransformError(xsltXPathGetTransformContext(ctxt), nullptr, nullptr, "h:delta-scale: zero bind scale\n");
      xmlXPathSetTypeError(ctxt);
      return;
    }
  pushNumbers(ctxt, {a[0][0] / a[1][0], a[0][1] / a[1][1], a[0][2] / a[1][2]});
}

void fnFloat(xmlXPathParserContextPtr ctxt, int nargs) {
  std::vector<std::vector<double>> a;
  if (!popArgs(ctxt, nargs, a, {1}, "float")) return;
  const std::string s = formatFloat(float(a[0][0]));
  valuePush(ctxt, xmlXPathNewString(reinterpret_cast<const xmlChar*>(s.c_str())));
}

}  // namespace

void registerXsltExtensions() {
  static std::once_flag once;
  std::call_once(once, [] {
    const auto* ns = reinterpret_cast<const xmlChar*>(kExtensionNamespace);
    xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("axis-angle"), ns, fnAxisAngle);
    xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("delta-translate"), ns, fnDeltaTranslate);
    xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("delta-rotate"), ns, fnDeltaRotate);
    xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("delta-scale"), ns, fnDeltaScale);
    xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("float"), ns, fnFloat);
  });
}

}  // namespace hanim::x3d
