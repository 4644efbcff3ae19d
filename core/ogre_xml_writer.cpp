#include "core/ogre_xml.h"

#include "core/ogre_xml_keys.h"
#include "core/quaternion.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace hanim {

namespace {

/// What libxml2 writes first; every OGRE XML file of the suite starts with it.
constexpr const char* kXmlDeclaration = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

/// Appends XML text quickly (the converter's speed target is measured against libxml2).
class Out {
 public:
  std::string s;
  Out& operator<<(std::string_view v) {
    s.append(v.data(), v.size());
    return *this;
  }
  Out& f(float v) {
    char buf[32];
    s.append(buf, formatFloatTo(buf, v));
    return *this;
  }
  Out& d(double v) {
    char buf[32];
    s.append(buf, formatDoubleTo(buf, v));
    return *this;
  }
  Out& attrD(const char* name, double v) {
    s += ' ';
    s += name;
    s += "=\"";
    d(v);
    s += '"';
    return *this;
  }
  Out& xyzD(const glm::dvec3& v) { return attrD("x", v.x).attrD("y", v.y).attrD("z", v.z); }
  Out& u(uint64_t v) {
    s += std::to_string(v);
    return *this;
  }
  Out& attr(const char* name, float v) {
    s += ' ';
    s += name;
    s += "=\"";
    f(v);
    s += '"';
    return *this;
  }
  Out& attr(const char* name, std::string_view v) {
    s += ' ';
    s += name;
    s += "=\"";
    s += xmlEscape(v);
    s += '"';
    return *this;
  }
  Out& xyz(const glm::vec3& v) { return attr("x", v.x).attr("y", v.y).attr("z", v.z); }
};

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

// Rotations are computed in double and written in shortest round-trip form: the reader rebuilds
// the quaternion in double and rounds it to float, which gives back the model's float quaternion.
void writeRotation(Out& o, const char* element, const glm::dquat& q, const std::string& indent) {
  const AxisAngle aa = toAxisAngle(q);
  o << indent << "<" << element;
  o.attrD("angle", aa.angle) << ">\n" << indent << "  <axis";
  o.xyzD(aa.axis) << "/>\n" << indent << "</" << element << ">\n";
}

void checkTransform(const Transform& t, const std::string& what) {
  if (!finite(t.translation) || !finite(t.rotation) || !finite(t.scale))
    throw std::invalid_argument(what + " has a NaN or infinite value");
  if (glm::length(t.rotation) < 1e-6f) throw std::invalid_argument(what + " has a zero rotation quaternion");
}

/// One <track>: keys at 0 and at the clip length (OGRE holds the first key before it but wraps
/// back to the first key after the last one; pinning both ends makes OGRE play what core's sampler
/// plays), each key one line, written as a delta from the bind pose.
void writeTrack(Out& o, const Clip& c, const Track& t, const Bone& b, Diagnostics* report) {
  for (size_t k = 0; k < t.keys.size(); ++k) {
    const Key& key = t.keys[k];
    if (!std::isfinite(key.time) || key.time < 0.0f || key.time > c.length)
      throw std::invalid_argument("clip '" + c.name + "', bone '" + t.bone + "': key time " + std::to_string(key.time) +
                                  " outside [0, length]");
    if (k > 0 && key.time < t.keys[k - 1].time)
      throw std::invalid_argument("clip '" + c.name + "', bone '" + t.bone + "': key times are not sorted");
    checkTransform(key.pose, "clip '" + c.name + "', bone '" + t.bone + "'");
  }
  const bool pinStart = t.keys.front().time > 0.0f, pinEnd = t.keys.back().time < c.length;
  if (report && (pinStart || pinEnd))
    report->note("", 0, 0, "clip '" + c.name + "', bone '" + t.bone + "': hold keys added at 0 and/or the clip length",
                 "ogre.endkeys");
  auto line = [&](float time, const Transform& p) {
    const KeyDelta d = keyDelta(p, b.bind);
    o << "            <keyframe";
    o.attr("time", time) << "><translate";
    o.xyzD(d.translate) << "/><rotate";
    o.attrD("angle", d.rotate.angle) << "><axis";
    o.xyzD(d.rotate.axis) << "/></rotate><scale";
    o.xyzD(d.scale) << "/></keyframe>\n";
  };
  o << "        <track";
  o.attr("bone", t.bone) << ">\n          <keyframes>\n";
  if (pinStart) line(0.0f, t.keys.front().pose);
  for (const Key& key : t.keys) line(key.time, key.pose);
  if (pinEnd) line(c.length, t.keys.back().pose);
  o << "          </keyframes>\n        </track>\n";
}

}  // namespace

std::string writeSkeletonXml(const Skeleton& skeleton, const std::vector<Clip>& clips, Diagnostics* report,
                             bool cumulative) {
  if (std::string e = skeleton.validate(); !e.empty()) throw std::invalid_argument("skeleton: " + e);
  Out o;
  size_t estimate = 4096 + skeleton.bones.size() * 256;
  for (const Clip& c : clips)
    for (const Track& t : c.tracks) estimate += 96 + (t.keys.size() + 2) * 420;
  o.s.reserve(estimate);
  o << kXmlDeclaration << "<skeleton blendmode=\"" << (cumulative ? "cumulative" : "average") << "\">\n  <bones>\n";
  for (size_t i = 0; i < skeleton.bones.size(); ++i) {
    const Bone& b = skeleton.bones[i];
    checkTransform(b.bind, "bone '" + b.name + "'");
    o << "    <bone id=\"";
    o.u(i) << "\"";
    o.attr("name", b.name) << ">\n      <position";
    o.xyz(b.bind.translation) << "/>\n";
    writeRotation(o, "rotation", glm::dquat(b.bind.rotation), "      ");
    o << "      <scale";
    o.xyz(b.bind.scale) << "/>\n    </bone>\n";
  }
  o << "  </bones>\n";
  bool anyParent = false;
  for (const Bone& b : skeleton.bones) anyParent = anyParent || b.parent >= 0;
  if (!anyParent)
    o << "  <bonehierarchy/>\n";
  else {
    o << "  <bonehierarchy>\n";
    for (const Bone& b : skeleton.bones) {
      if (b.parent < 0) continue;
      o << "    <boneparent";
      o.attr("bone", b.name).attr("parent", skeleton.bones[size_t(b.parent)].name) << "/>\n";
    }
    o << "  </bonehierarchy>\n";
  }
  if (!clips.empty()) o << "  <animations>\n";
  std::set<std::string> clipNames;
  for (const Clip& c : clips) {
    if (!(c.length > 0.0f) || !std::isfinite(c.length))
      throw std::invalid_argument("clip '" + c.name + "' has length " + std::to_string(c.length) + " (must be > 0)");
    if (!clipNames.insert(c.name).second) throw std::invalid_argument("two clips are named '" + c.name + "'");
    o << "    <animation";
    o.attr("name", c.name).attr("length", c.length);
    std::set<int> seen;
    bool anyTrack = false;
    for (const Track& t : c.tracks) {
      const int bi = skeleton.find(t.bone);
      if (bi < 0)
        throw std::invalid_argument("clip '" + c.name + "' has a track for '" + t.bone +
                                    "', which is not a bone of the skeleton");
      if (!seen.insert(bi).second)
        throw std::invalid_argument("clip '" + c.name + "' has two tracks for bone '" + t.bone + "'");
      if (t.keys.empty()) continue;
      if (!anyTrack) o << ">\n      <tracks>\n";
      anyTrack = true;
      writeTrack(o, c, t, skeleton.bones[size_t(bi)], report);
    }
    if (anyTrack)
      o << "      </tracks>\n    </animation>\n";
    else
      o << ">\n      <tracks/>\n    </animation>\n";
  }
  if (!clips.empty()) o << "  </animations>\n";
  o << "</skeleton>\n";
  return std::move(o.s);
}

namespace {

void writeGeometry(Out& o, const Geometry& g, const char* element, const std::string& what, const std::string& in) {
  const size_t n = g.vertexCount();
  if (!g.normals.empty() && g.normals.size() != n)
    throw std::invalid_argument(what + ": normals do not match the vertex count");
  if (!g.colours.empty() && g.colours.size() != n)
    throw std::invalid_argument(what + ": colours do not match the vertex count");
  if (g.uvs.size() > 8) throw std::invalid_argument(what + ": more than 8 texture coordinate sets");
  for (const auto& uv : g.uvs)
    if (uv.size() != n) throw std::invalid_argument(what + ": texture coordinates do not match the vertex count");
  for (const glm::vec3& p : g.positions)
    if (!finite(p)) throw std::invalid_argument(what + ": a vertex position is NaN or infinite");
  o << in << "<" << element << " vertexcount=\"";
  o.u(n) << "\">\n"
         << in << "  <vertexbuffer positions=\"true\" normals=\"" << (g.normals.empty() ? "false" : "true")
         << "\" colours_diffuse=\"" << (g.colours.empty() ? "false" : "true") << "\" texture_coords=\"";
  o.u(g.uvs.size()) << "\"";
  for (size_t k = 0; k < g.uvs.size(); ++k) {
    o << " texture_coord_dimensions_";
    o.u(k) << "=\"float2\"";
  }
  o << ">\n";
  // One vertex per line: a third of the text nodes an indented layout gives a reader to allocate.
  const std::string v4 = in + "    ";
  for (size_t v = 0; v < n; ++v) {
    o << v4 << "<vertex><position";
    o.xyz(g.positions[v]) << "/>";
    if (!g.normals.empty()) {
      o << "<normal";
      o.xyz(g.normals[v]) << "/>";
    }
    if (!g.colours.empty()) {
      const glm::vec4& c = g.colours[v];
      o << "<colour_diffuse value=\"";
      o.f(c.r) << " ";
      o.f(c.g) << " ";
      o.f(c.b) << " ";
      o.f(c.a) << "\"/>";
    }
    for (const auto& uv : g.uvs) {
      o << "<texcoord";
      o.attr("u", uv[v].x).attr("v", uv[v].y) << "/>";
    }
    o << "</vertex>\n";
  }
  o << in << "  </vertexbuffer>\n" << in << "</" << element << ">\n";
}

void writeAssignments(Out& o, const std::vector<BoneAssignment>& given, size_t vertexCount, size_t boneCount,
                      const std::string& what, const char* indent, Diagnostics* report) {
  for (const BoneAssignment& x : given) {
    if (x.vertex >= vertexCount)
      throw std::invalid_argument(what + ": bone assignment for vertex " + std::to_string(x.vertex) + " out of range");
    if (boneCount && x.bone >= boneCount)
      throw std::invalid_argument(what + ": bone index " + std::to_string(x.bone) + " out of range");
    if (!std::isfinite(x.weight)) throw std::invalid_argument(what + ": a bone weight is NaN or infinite");
  }
  // Assignments limited already (the converter's) are written as they are, without a copy.
  std::vector<BoneAssignment> limited;
  if (!weightsLimited(given, 4)) {
    limited = given;
    const WeightReport r = limitWeights(limited, vertexCount, 4);
    if (report && r.verticesOverLimit)
      report->warning("", 0, 0,
                      what + ": " + std::to_string(r.verticesOverLimit) + " vertices had more than 4 bone weights; " +
                          std::to_string(r.influencesDropped) + " lowest dropped (largest " +
                          formatFloat(r.maxDroppedWeight) + ") and the rest renormalised",
                      "ogre.weights");
  }
  const std::vector<BoneAssignment>& a = limited.empty() ? given : limited;
  if (a.empty()) return;
  o << indent << "<boneassignments>\n";
  for (const BoneAssignment& x : a) {
    o << indent << "  <vertexboneassignment vertexindex=\"";
    o.u(x.vertex) << "\" boneindex=\"";
    o.u(x.bone) << "\"";
    o.attr("weight", x.weight) << "/>\n";
  }
  o << indent << "</boneassignments>\n";
}

}  // namespace

std::string writeMeshXml(const Mesh& mesh, size_t boneCount, Diagnostics* report) {
  Out o;
  // One allocation for the whole text (upper bounds per element with the longest numbers): growing
  // a string of megabytes copies it and touches fresh pages each time.
  const auto geometryBytes = [](const Geometry& g) {
    return g.vertexCount() *
           (70 + 60 + (g.normals.empty() ? 0 : 60) + (g.colours.empty() ? 0 : 80) + 50 * g.uvs.size());
  };
  size_t estimate = 4096 + geometryBytes(mesh.shared) + mesh.sharedAssignments.size() * 90;
  for (const SubMesh& s : mesh.submeshes)
    estimate += 512 + geometryBytes(s.geometry) + s.indices.size() / 3 * 60 + s.assignments.size() * 90;
  o.s.reserve(estimate);
  o << kXmlDeclaration << "<mesh>\n";
  if (mesh.shared.vertexCount() > 0) writeGeometry(o, mesh.shared, "sharedgeometry", "shared geometry", "  ");
  o << "  <submeshes>\n";
  std::set<std::string> materials;
  for (size_t si = 0; si < mesh.submeshes.size(); ++si) {
    const SubMesh& s = mesh.submeshes[si];
    const std::string what = "submesh " + std::to_string(si) + " ('" + s.material + "')";
    if (s.material.empty()) throw std::invalid_argument(what + ": empty material name");
    if (s.material == "BaseWhite" || s.material == "BaseWhiteNoLighting" || s.material == "DefaultSettings")
      throw std::invalid_argument(what + ": '" + s.material + "' is reserved by OGRE");
    if (!materials.insert(s.material).second)
      throw std::invalid_argument(what + ": material name used by two submeshes (OgreXMLConverter 1.12 rejects this)");
    const Geometry& g = mesh.geometryOf(s);
    if (s.indices.size() % 3) throw std::invalid_argument(what + ": index count is not a multiple of 3");
    for (uint32_t ix : s.indices)
      if (ix >= g.vertexCount())
        throw std::invalid_argument(what + ": vertex index " + std::to_string(ix) + " out of range");
    const bool big = g.vertexCount() > 65535;
    o << "    <submesh";
    o.attr("material", s.material) << " usesharedvertices=\"" << (s.useSharedVertices ? "true" : "false")
                                   << "\" use32bitindexes=\"" << (big ? "true" : "false")
                                   << "\" operationtype=\"triangle_list\">\n      <faces count=\"";
    o.u(s.indices.size() / 3) << "\">\n";
    for (size_t t = 0; t < s.indices.size(); t += 3) {
      o << "        <face v1=\"";
      o.u(s.indices[t]) << "\" v2=\"";
      o.u(s.indices[t + 1]) << "\" v3=\"";
      o.u(s.indices[t + 2]) << "\"/>\n";
    }
    o << "      </faces>\n";
    if (!s.useSharedVertices) {
      writeGeometry(o, s.geometry, "geometry", what, "      ");
      writeAssignments(o, s.assignments, s.geometry.vertexCount(), boneCount, what, "      ", report);
    }
    o << "    </submesh>\n";
  }
  o << "  </submeshes>\n";
  if (!mesh.skeletonLink.empty()) {
    o << "  <skeletonlink";
    o.attr("name", mesh.skeletonLink) << "/>\n";
  }
  if (mesh.shared.vertexCount() > 0)
    writeAssignments(o, mesh.sharedAssignments, mesh.shared.vertexCount(), boneCount, "shared geometry", "  ", report);
  o << "</mesh>\n";
  return std::move(o.s);
}

}  // namespace hanim
