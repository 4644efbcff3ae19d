#include "converters/xslt_bulk.h"

#include "converters/xslt_extensions.h"
#include "core/quaternion.h"
#include "core/xml_document.h"

#include <libxml/xpathInternals.h>
#include <libxslt/extensions.h>
#include <libxslt/xsltutils.h>

#include <charconv>
#include <cmath>
#include <cstring>

namespace hanim::x3d {

namespace {

thread_local BulkData tBulk;
thread_local BulkProduced* tProduced = nullptr;

/// Records a produced list for the caller's placement check, then returns it to libxslt.
void record(std::vector<std::string>& slot, size_t index, const std::string& text) {
  if (slot.size() <= index) slot.resize(index + 1);
  slot[index] = text;
}

/// Appends numbers without temporaries (these lists are megabytes long).
struct Out {
  std::string s;
  char buf[32];
  void add(const char* text) { s += text; }
  void f(float v) { s.append(buf, formatFloatTo(buf, v)); }
  void d(double v) { s.append(buf, formatDoubleTo(buf, v)); }
  void u(uint64_t v) {
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    s.append(buf, size_t(r.ptr - buf));
  }
};

/// The double a float reads back as from its %.9g text: the intermediate document used to carry
/// bind and key poses as text, and keyframe deltas are computed from those values, so that the
/// numbers written are the same as when the stylesheet passed the texts to h:delta-*.
double viaText(float v) {
  char buf[32];
  const size_t n = formatFloatTo(buf, v);
  double d = 0;
  std::from_chars(buf, buf + n, d);
  return d;
}

glm::dquat quatViaText(const glm::quat& q) {
  return glm::dquat(viaText(q.w), viaText(q.x), viaText(q.y), viaText(q.z));
}

void addAxisAngle(Out& o, const char* open, const glm::dquat& q, const char* indent) {
  const AxisAngle aa = toAxisAngle(q);
  o.add(open);
  o.d(aa.angle);
  o.add("\">\n");
  o.add(indent);
  o.add("<axis x=\"");
  o.d(aa.axis.x);
  o.add("\" y=\"");
  o.d(aa.axis.y);
  o.add("\" z=\"");
  o.d(aa.axis.z);
  o.add("\"/>\n");
}

// ---- the XPath functions ------------------------------------------------------------------------

void fail(xmlXPathParserContextPtr ctxt, const char* fn, const char* why) {
  xsltTransformError(xsltXPathGetTransformContext(ctxt), nullptr, nullptr, "h:%s: %s\n", fn, why);
  xmlXPathSetTypeError(ctxt);
}

/// Pops `n` non-negative integer arguments (in call order into `out`).
bool popIndices(xmlXPathParserContextPtr ctxt, int nargs, int n, size_t* out, const char* fn) {
  if (nargs != n) {
    xsltTransformError(xsltXPathGetTransformContext(ctxt), nullptr, nullptr, "h:%s takes %d argument(s)\n", fn, n);
    xmlXPathSetArityError(ctxt);
    return false;
  }
  for (int i = n - 1; i >= 0; --i) {
    const double v = xmlXPathPopNumber(ctxt);
    if (ctxt->error || !std::isfinite(v) || v < 0 || v != std::floor(v) || v > 1e15) {
      fail(ctxt, fn, "arguments must be non-negative integers (0-based indices)");
      return false;
    }
    out[i] = size_t(v);
  }
  return true;
}

void pushText(xmlXPathParserContextPtr ctxt, std::string&& s) {
  // xmlXPathWrapString takes ownership of a malloc'ed copy; one copy of the (long) text.
  xmlChar* c = xmlStrndup(reinterpret_cast<const xmlChar*>(s.data()), int(s.size()));
  valuePush(ctxt, xmlXPathWrapString(c));
}

const SubMesh* submeshArg(xmlXPathParserContextPtr ctxt, int nargs, const char* fn) {
  size_t i = 0;
  if (!popIndices(ctxt, nargs, 1, &i, fn)) return nullptr;
  if (!tBulk.mesh) {
    fail(ctxt, fn, "no mesh is being converted (only mesh.xsl can call it)");
    return nullptr;
  }
  if (i >= tBulk.mesh->submeshes.size()) {
    fail(ctxt, fn, "no such submesh index");
    return nullptr;
  }
  return &tBulk.mesh->submeshes[i];
}

void fnKeyframes(xmlXPathParserContextPtr ctxt, int nargs) {
  size_t idx[2] = {0, 0};
  if (!popIndices(ctxt, nargs, 2, idx, "keyframes")) return;
  if (!tBulk.clips || !tBulk.skeleton) return fail(ctxt, "keyframes", "no skeleton is being converted");
  if (idx[0] >= tBulk.clips->size()) return fail(ctxt, "keyframes", "no such clip index");
  const Clip& c = (*tBulk.clips)[idx[0]];
  if (idx[1] >= c.tracks.size()) return fail(ctxt, "keyframes", "no such track index");
  const Track& t = c.tracks[idx[1]];
  const int bone = tBulk.skeleton->find(t.bone);
  if (bone < 0) return fail(ctxt, "keyframes", "the track's bone is not in the skeleton");
  const glm::vec3 bs = tBulk.skeleton->bones[size_t(bone)].bind.scale;
  if (bs.x == 0.0f || bs.y == 0.0f || bs.z == 0.0f) return fail(ctxt, "keyframes", "zero bind scale");
  pushText(ctxt, keyframesXml(t, tBulk.skeleton->bones[size_t(bone)].bind));
}

void fnVertices(xmlXPathParserContextPtr ctxt, int nargs) {
  if (const SubMesh* sm = submeshArg(ctxt, nargs, "vertices")) {
    std::string s = verticesXml(sm->geometry);
    if (tProduced) record(tProduced->vertices, size_t(sm - tBulk.mesh->submeshes.data()), s);
    pushText(ctxt, std::move(s));
  }
}
void fnFaces(xmlXPathParserContextPtr ctxt, int nargs) {
  if (const SubMesh* sm = submeshArg(ctxt, nargs, "faces")) {
    std::string s = facesXml(*sm);
    if (tProduced) record(tProduced->faces, size_t(sm - tBulk.mesh->submeshes.data()), s);
    pushText(ctxt, std::move(s));
  }
}
void fnBoneAssignments(xmlXPathParserContextPtr ctxt, int nargs) {
  if (const SubMesh* sm = submeshArg(ctxt, nargs, "bone-assignments")) {
    std::string s = boneAssignmentsXml(*sm);
    if (tProduced) record(tProduced->boneAssignments, size_t(sm - tBulk.mesh->submeshes.data()), s);
    pushText(ctxt, std::move(s));
  }
}

}  // namespace

BulkDataScope::BulkDataScope(const BulkData& data) : previous_(tBulk), previousProduced_(tProduced) {
  tBulk = data;
  tProduced = &produced_;
}
BulkDataScope::~BulkDataScope() {
  tBulk = previous_;
  tProduced = previousProduced_;
}
BulkProduced BulkDataScope::takeProduced() { return std::move(produced_); }

std::string keyframesXml(const Track& track, const Transform& bind) {
  Out o;
  o.s.reserve(64 + track.keys.size() * 330);
  o.add("\n");
  const glm::dquat bindR = quatViaText(bind.rotation);
  const bool bindOk = glm::length(bindR) >= 1e-12;
  const glm::dquat bindInv = bindOk ? glm::inverse(glm::normalize(bindR)) : glm::dquat(1, 0, 0, 0);
  const glm::dvec3 bindS(viaText(bind.scale.x), viaText(bind.scale.y), viaText(bind.scale.z));
  for (const Key& k : track.keys) {
    const Transform& p = k.pose;
    o.add("            <keyframe time=\"");
    o.f(k.time);
    o.add("\">\n              <translate x=\"");
    o.d(double(p.translation.x) - double(bind.translation.x));
    o.add("\" y=\"");
    o.d(double(p.translation.y) - double(bind.translation.y));
    o.add("\" z=\"");
    o.d(double(p.translation.z) - double(bind.translation.z));
    o.add("\"/>\n");
    // The model's quaternions are unit (normalised floats), never zero.
    addAxisAngle(o, "              <rotate angle=\"", glm::normalize(bindInv * glm::normalize(quatViaText(p.rotation))),
                 "                ");
    o.add("              </rotate>\n              <scale x=\"");
    o.d(viaText(p.scale.x) / bindS.x);
    o.add("\" y=\"");
    o.d(viaText(p.scale.y) / bindS.y);
    o.add("\" z=\"");
    o.d(viaText(p.scale.z) / bindS.z);
    o.add("\"/>\n            </keyframe>\n");
  }
  o.add("          ");
  return std::move(o.s);
}

std::string verticesXml(const Geometry& g) {
  Out o;
  o.s.reserve(64 + g.vertexCount() * 220);
  o.add("\n");
  const bool normals = !g.normals.empty(), uvs = !g.uvs.empty(), colours = !g.colours.empty();
  for (size_t v = 0; v < g.vertexCount(); ++v) {
    o.add("          <vertex>\n            <position x=\"");
    o.f(g.positions[v].x), o.add("\" y=\""), o.f(g.positions[v].y), o.add("\" z=\""), o.f(g.positions[v].z);
    o.add("\"/>\n");
    if (normals) {
      o.add("            <normal x=\"");
      o.f(g.normals[v].x), o.add("\" y=\""), o.f(g.normals[v].y), o.add("\" z=\""), o.f(g.normals[v].z);
      o.add("\"/>\n");
    }
    if (colours) {
      o.add("            <colour_diffuse value=\"");
      o.f(g.colours[v].r), o.add(" "), o.f(g.colours[v].g), o.add(" "), o.f(g.colours[v].b), o.add(" ");
      o.f(g.colours[v].a);
      o.add("\"/>\n");
    }
    if (uvs) {
      o.add("            <texcoord u=\"");
      o.f(g.uvs[0][v].x), o.add("\" v=\""), o.f(g.uvs[0][v].y);
      o.add("\"/>\n");
    }
    o.add("          </vertex>\n");
  }
  o.add("        ");
  return std::move(o.s);
}

std::string facesXml(const SubMesh& sm) {
  Out o;
  o.s.reserve(64 + sm.indices.size() * 16);
  o.add("\n");
  for (size_t t = 0; t + 2 < sm.indices.size(); t += 3) {
    o.add("        <face v1=\"");
    o.u(sm.indices[t]), o.add("\" v2=\""), o.u(sm.indices[t + 1]), o.add("\" v3=\""), o.u(sm.indices[t + 2]);
    o.add("\"/>\n");
  }
  o.add("      ");
  return std::move(o.s);
}

std::string boneAssignmentsXml(const SubMesh& sm) {
  Out o;
  o.s.reserve(64 + sm.assignments.size() * 80);
  o.add("\n");
  for (const BoneAssignment& a : sm.assignments) {
    o.add("        <vertexboneassignment vertexindex=\"");
    o.u(a.vertex), o.add("\" boneindex=\""), o.u(a.bone), o.add("\" weight=\""), o.f(a.weight);
    o.add("\"/>\n");
  }
  o.add("      ");
  return std::move(o.s);
}

void registerXsltBulkFunctions() {
  const auto* ns = reinterpret_cast<const xmlChar*>(kExtensionNamespace);
  xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("keyframes"), ns, fnKeyframes);
  xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("vertices"), ns, fnVertices);
  xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("faces"), ns, fnFaces);
  xsltRegisterExtModuleFunction(reinterpret_cast<const xmlChar*>("bone-assignments"), ns, fnBoneAssignments);
}

}  // namespace hanim::x3d
