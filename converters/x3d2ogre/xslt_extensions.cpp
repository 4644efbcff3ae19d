#include "converters/x3d2ogre/xslt_extensions.h"

#include "converters/x3d/normalized_view.h"
#include "core/quaternion.h"
#include "core/xml_document.h"

#include <libxml/xpathInternals.h>
#include <libxslt/extensions.h>
#include <libxslt/transform.h>
#include <libxslt/variables.h>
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

void fnBindPose(xmlXPathParserContextPtr ctxt, int nargs) {
  const Transform* t = popJoint(ctxt, nargs, "bind-pose");
  if (!t) return;
  xsltTransformContextPtr tc = xsltXPathGetTransformContext(ctxt);
  xmlDocPtr container = xsltCreateRVT(tc);
  if (!container) {
    xmlXPathSetError(ctxt, XPATH_MEMORY_ERROR);
    return;
  }
  xsltRegisterLocalRVT(tc, container);
  xmlNodePtr e = xmlNewDocNode(container, nullptr, reinterpret_cast<const xmlChar*>("bind-pose"), nullptr);
  xmlAddChild(reinterpret_cast<xmlNodePtr>(container), e);
  const auto set = [&](const char* name, const std::string& value) {
    xmlSetProp(e, reinterpret_cast<const xmlChar*>(name), reinterpret_cast<const xmlChar*>(value.c_str()));
  };
  set("x", formatFloat(t->translation.x));
  set("y", formatFloat(t->translation.y));
  set("z", formatFloat(t->translation.z));
  const AxisAngle aa = toAxisAngle(glm::dquat(t->rotation));
  set("angle", formatDouble(aa.angle));
  set("ax", formatDouble(aa.axis.x));
  set("ay", formatDouble(aa.axis.y));
  set("az", formatDouble(aa.axis.z));
  set("sx", formatFloat(t->scale.x));
  set("sy", formatFloat(t->scale.y));
  set("sz", formatFloat(t->scale.z));
  valuePush(ctxt, xmlXPathNewNodeSet(e));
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
    xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("bind-pose"), ns, fnBindPose);
  });
}

}  // namespace hanim::x3d
