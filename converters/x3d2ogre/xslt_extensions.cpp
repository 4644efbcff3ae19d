#include "converters/x3d2ogre/xslt_extensions.h"

#include "converters/x3d/normalized_view.h"
#include "core/quaternion.h"
#include "core/xml_document.h"

#include <libxml/xpathInternals.h>
#include <libxslt/extensions.h>
#include <libxslt/xsltutils.h>

#include <cmath>
#include <mutex>
#include <string>

namespace hanim::x3d {

namespace {

thread_local const std::vector<std::vector<Transform>>* tBindPoses = nullptr;

/// The bind transform the two index arguments name, or nullptr after raising an XPath error.
const Transform* popJoint(xmlXPathParserContextPtr ctxt, int nargs, const char* fn) {
  xsltTransformContextPtr tc = xsltXPathGetTransformContext(ctxt);
  if (nargs != 2) {
    xsltTransformError(tc, nullptr, nullptr, "h:%s takes 2 arguments (humanoid, joint)\n", fn);
    xmlXPathSetArityError(ctxt);
    return nullptr;
  }
  const double joint = xmlXPathPopNumber(ctxt), humanoid = xmlXPathPopNumber(ctxt);
  const auto whole = [](double v, size_t limit) { return v >= 0 && v < double(limit) && v == std::floor(v); };
  if (!tBindPoses) {
    xsltTransformError(tc, nullptr, nullptr, "h:%s is only available while x3d2ogre converts\n", fn);
  } else if (!whole(humanoid, tBindPoses->size())) {
    xsltTransformError(tc, nullptr, nullptr, "h:%s: %g is not the h:index of a humanoid\n", fn, humanoid);
  } else if (!whole(joint, (*tBindPoses)[size_t(humanoid)].size())) {
    xsltTransformError(tc, nullptr, nullptr, "h:%s: %g is not the h:index of a joint of humanoid %g\n", fn, joint,
                       humanoid);
  } else {
    return &(*tBindPoses)[size_t(humanoid)][size_t(joint)];
  }
  xmlXPathSetTypeError(ctxt);
  return nullptr;
}

void push(xmlXPathParserContextPtr ctxt, const std::string& s) {
  valuePush(ctxt, xmlXPathNewString(reinterpret_cast<const xmlChar*>(s.c_str())));
}

std::string floats(const glm::vec3& v) { return formatFloat(v.x) + " " + formatFloat(v.y) + " " + formatFloat(v.z); }

void fnBindPosition(xmlXPathParserContextPtr ctxt, int nargs) {
  if (const Transform* t = popJoint(ctxt, nargs, "bind-position")) push(ctxt, floats(t->translation));
}

void fnBindRotation(xmlXPathParserContextPtr ctxt, int nargs) {
  if (const Transform* t = popJoint(ctxt, nargs, "bind-rotation")) {
    const AxisAngle aa = toAxisAngle(glm::dquat(t->rotation));
    push(ctxt, formatDouble(aa.angle) + " " + formatDouble(aa.axis.x) + " " + formatDouble(aa.axis.y) + " " +
                   formatDouble(aa.axis.z));
  }
}

void fnBindScale(xmlXPathParserContextPtr ctxt, int nargs) {
  if (const Transform* t = popJoint(ctxt, nargs, "bind-scale")) push(ctxt, floats(t->scale));
}

}  // namespace

BindPoseScope::BindPoseScope(const std::vector<std::vector<Transform>>& bindPoses) : previous_(tBindPoses) {
  tBindPoses = &bindPoses;
}
BindPoseScope::~BindPoseScope() { tBindPoses = previous_; }

void registerXsltExtensions() {
  static std::once_flag once;
  std::call_once(once, [] {
    const auto* ns = reinterpret_cast<const xmlChar*>(kHanimNamespace);
    xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("bind-position"), ns, fnBindPosition);
    xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("bind-rotation"), ns, fnBindRotation);
    xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("bind-scale"), ns, fnBindScale);
  });
}

}  // namespace hanim::x3d
