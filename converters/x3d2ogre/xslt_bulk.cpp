#include "converters/x3d2ogre/xslt_bulk.h"

#include "converters/x3d2ogre/xslt_extensions.h"
#include "core/diagnostics.h"
#include "core/quaternion.h"
#include "core/xml_document.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace hanim::x3d {

namespace {

constexpr const char* kMark = "hanim-bulk";

/// Appends numbers without temporaries (these lists are megabytes long). Each list element is one
/// line (a keyframe or a vertex with its children): readable, and a third of the text nodes a
/// reader of the skeleton output would otherwise allocate for indentation.
struct Out {
  std::string& s;
  char buf[32];
  void add(const char* text) { s += text; }
  void f(float v) { s.append(buf, formatFloatTo(buf, v)); }
  void d(double v) { s.append(buf, formatDoubleTo(buf, v)); }
  void u(uint64_t v) {
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    s.append(buf, size_t(r.ptr - buf));
  }
};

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

void appendKeyframes(std::string& s, const Track& track, const Transform& bind, const std::vector<KeyDelta>* deltas) {
  Out o{s, {}};
  s.reserve(s.size() + track.keys.size() * 330);
  const DeltaBase base(bind);
  if (deltas && deltas->size() != track.keys.size()) deltas = nullptr;
  for (size_t i = 0; i < track.keys.size(); ++i) {
    const Key& k = track.keys[i];
    const KeyDelta kd = deltas ? (*deltas)[i] : keyDelta(k, base);
    o.add("            <keyframe time=\"");
    o.f(k.time);
    o.add("\"><translate x=\"");
    o.d(kd.translate.x);
    o.add("\" y=\"");
    o.d(kd.translate.y);
    o.add("\" z=\"");
    o.d(kd.translate.z);
    o.add("\"/><rotate angle=\"");
    o.d(kd.rotate.angle);
    o.add("\"><axis x=\"");
    o.d(kd.rotate.axis.x);
    o.add("\" y=\"");
    o.d(kd.rotate.axis.y);
    o.add("\" z=\"");
    o.d(kd.rotate.axis.z);
    o.add("\"/></rotate><scale x=\"");
    o.d(kd.scale.x);
    o.add("\" y=\"");
    o.d(kd.scale.y);
    o.add("\" z=\"");
    o.d(kd.scale.z);
    o.add("\"/></keyframe>\n");
  }
}

void appendVertices(std::string& s, const Geometry& g) {
  Out o{s, {}};
  s.reserve(s.size() + g.vertexCount() * 220);
  const bool normals = !g.normals.empty(), uvs = !g.uvs.empty(), colours = !g.colours.empty();
  for (size_t v = 0; v < g.vertexCount(); ++v) {
    o.add("          <vertex><position x=\"");
    o.f(g.positions[v].x), o.add("\" y=\""), o.f(g.positions[v].y), o.add("\" z=\""), o.f(g.positions[v].z);
    o.add("\"/>");
    if (normals) {
      o.add("<normal x=\"");
      o.f(g.normals[v].x), o.add("\" y=\""), o.f(g.normals[v].y), o.add("\" z=\""), o.f(g.normals[v].z);
      o.add("\"/>");
    }
    if (colours) {
      o.add("<colour_diffuse value=\"");
      o.f(g.colours[v].r), o.add(" "), o.f(g.colours[v].g), o.add(" "), o.f(g.colours[v].b), o.add(" ");
      o.f(g.colours[v].a);
      o.add("\"/>");
    }
    if (uvs) {
      o.add("<texcoord u=\"");
      o.f(g.uvs[0][v].x), o.add("\" v=\""), o.f(g.uvs[0][v].y);
      o.add("\"/>");
    }
    o.add("</vertex>\n");
  }
}

void appendFaces(std::string& s, const SubMesh& sm) {
  Out o{s, {}};
  s.reserve(s.size() + sm.indices.size() * 16);
  for (size_t t = 0; t + 2 < sm.indices.size(); t += 3) {
    o.add("        <face v1=\"");
    o.u(sm.indices[t]), o.add("\" v2=\""), o.u(sm.indices[t + 1]), o.add("\" v3=\""), o.u(sm.indices[t + 2]);
    o.add("\"/>\n");
  }
}

void appendBoneAssignments(std::string& s, const SubMesh& sm) {
  Out o{s, {}};
  s.reserve(s.size() + sm.assignments.size() * 80);
  for (const BoneAssignment& a : sm.assignments) {
    o.add("        <vertexboneassignment vertexindex=\"");
    o.u(a.vertex), o.add("\" boneindex=\""), o.u(a.bone), o.add("\" weight=\""), o.f(a.weight);
    o.add("\"/>\n");
  }
}

[[noreturn]] void fail(const std::string& name, const std::string& why) { throw InputError(name, 0, 0, why, "xslt"); }

size_t index(const xmlNode* n, const char* attr, size_t limit, const char* what, const std::string& name) {
  const std::string el = "<h:" + std::string(nodeName(n)) + ">";
  const auto v = attribute(n, attr);
  if (!v) fail(name, el + " needs the attribute " + attr);
  size_t x = 0;
  auto r = std::from_chars(v->data(), v->data() + v->size(), x);
  if (r.ec != std::errc() || r.ptr != v->data() + v->size())
    fail(name, el + " " + attr + "='" + *v + "' is not a 0-based index");
  if (x >= limit) fail(name, el + " " + attr + "=" + *v + ": there is no such " + what);
  return x;
}

void appendList(std::string& s, const BulkPlaceholder& p, const BulkData& d) {
  switch (p.kind) {
    case BulkPlaceholder::Keyframes: {
      const Track& t = (*d.clips)[p.a].tracks[p.b];
      appendKeyframes(s, t, d.skeleton->bones[size_t(d.skeleton->find(t.bone))].bind,
                      d.keyDeltas ? &(*d.keyDeltas)[p.a][p.b] : nullptr);
      break;
    }
    case BulkPlaceholder::Vertices:
      appendVertices(s, d.mesh->submeshes[p.a].geometry);
      break;
    case BulkPlaceholder::Faces:
      appendFaces(s, d.mesh->submeshes[p.a]);
      break;
    case BulkPlaceholder::BoneAssignments:
      appendBoneAssignments(s, d.mesh->submeshes[p.a]);
      break;
  }
}

/// An upper estimate of a list's length in bytes (the per-element sizes with the longest numbers).
size_t estimatedSize(const BulkPlaceholder& p, const BulkData& d) {
  switch (p.kind) {
    case BulkPlaceholder::Keyframes:
      return (*d.clips)[p.a].tracks[p.b].keys.size() * 420;
    case BulkPlaceholder::Vertices: {
      const Geometry& g = d.mesh->submeshes[p.a].geometry;
      return g.vertexCount() *
             (80 + 60 + (g.normals.empty() ? 0 : 70) + (g.colours.empty() ? 0 : 90) + (g.uvs.empty() ? 0 : 50));
    }
    case BulkPlaceholder::Faces:
      return d.mesh->submeshes[p.a].indices.size() / 3 * 60;
    case BulkPlaceholder::BoneAssignments:
      return d.mesh->submeshes[p.a].assignments.size() * 90;
  }
  return 0;
}

}  // namespace

DeltaBase::DeltaBase(const Transform& bind)
    : translation(bind.translation),
      inverseRotation(glm::inverse(glm::normalize(quatViaText(bind.rotation)))),
      scale(viaText(bind.scale.x), viaText(bind.scale.y), viaText(bind.scale.z)) {}

KeyDelta keyDelta(const Key& k, const DeltaBase& b) {
  const Transform& p = k.pose;
  KeyDelta d;
  d.translate = glm::dvec3(p.translation) - glm::dvec3(b.translation);
  // The model's quaternions are unit (normalised floats), never zero.
  d.rotate = toAxisAngle(glm::normalize(b.inverseRotation * glm::normalize(quatViaText(p.rotation))));
  d.scale = glm::dvec3(viaText(p.scale.x), viaText(p.scale.y), viaText(p.scale.z)) / b.scale;
  return d;
}

KeyDeltas computeKeyDeltas(const Skeleton& skeleton, const std::vector<Clip>& clips) {
  KeyDeltas out(clips.size());
  for (size_t c = 0; c < clips.size(); ++c) {
    out[c].resize(clips[c].tracks.size());
    for (size_t t = 0; t < clips[c].tracks.size(); ++t) {
      const Track& tr = clips[c].tracks[t];
      const int bone = skeleton.find(tr.bone);
      if (bone < 0) continue;
      const DeltaBase base(skeleton.bones[size_t(bone)].bind);
      out[c][t].reserve(tr.keys.size());
      for (const Key& k : tr.keys) out[c][t].push_back(keyDelta(k, base));
    }
  }
  return out;
}

bool isPlaceholder(const xmlNode* n) {
  return n && n->type == XML_ELEMENT_NODE && n->ns && n->ns->href &&
         std::strcmp(reinterpret_cast<const char*>(n->ns->href), kExtensionNamespace) == 0;
}

BulkPlaceholder readPlaceholder(const xmlNode* n, const BulkData& d, const std::string& name) {
  const std::string_view el = nodeName(n);
  BulkPlaceholder p{BulkPlaceholder::Vertices, 0, 0};
  if (el == "keyframes") {
    p.kind = BulkPlaceholder::Keyframes;
    if (!d.clips || !d.skeleton) fail(name, "<h:keyframes> outside the skeleton stylesheet");
    p.a = index(n, "clip", d.clips->size(), "clip", name);
    p.b = index(n, "track", (*d.clips)[p.a].tracks.size(), "track in that clip", name);
    const Track& t = (*d.clips)[p.a].tracks[p.b];
    const int bone = d.skeleton->find(t.bone);
    if (bone < 0) fail(name, "<h:keyframes>: the track's bone '" + t.bone + "' is not in the skeleton");
    const glm::vec3 bs = d.skeleton->bones[size_t(bone)].bind.scale;
    if (bs.x == 0.0f || bs.y == 0.0f || bs.z == 0.0f) fail(name, "<h:keyframes>: zero bind scale of '" + t.bone + "'");
    return p;
  }
  if (el == "vertices")
    p.kind = BulkPlaceholder::Vertices;
  else if (el == "faces")
    p.kind = BulkPlaceholder::Faces;
  else if (el == "bone-assignments")
    p.kind = BulkPlaceholder::BoneAssignments;
  else
    fail(name, "unknown placeholder <h:" + std::string(el) + "> (known: keyframes, vertices, faces, bone-assignments)");
  if (!d.mesh) fail(name, "<h:" + std::string(el) + "> outside the mesh stylesheet");
  p.a = index(n, "submesh", d.mesh->submeshes.size(), "submesh", name);
  return p;
}

std::vector<BulkPlaceholder> markPlaceholders(xmlDoc* result, const BulkData& d, const std::string& name) {
  std::vector<xmlNode*> found;
  xmlNode* root = xmlDocGetRootElement(result);
  for (xmlNode* n = root; n;) {
    if (n->type == XML_PI_NODE && n->name && std::strcmp(reinterpret_cast<const char*>(n->name), kMark) == 0)
      fail(name, "the output has a processing instruction 'hanim-bulk' (reserved for the converter)");
    if (isPlaceholder(n)) {
      found.push_back(n);
    } else if (n->type == XML_ELEMENT_NODE && n->children) {
      n = n->children;
      continue;
    }
    while (n && n != root && !n->next) n = n->parent;
    if (!n || n == root) break;
    n = n->next;
  }
  std::vector<BulkPlaceholder> marks;
  for (xmlNode* n : found) {
    marks.push_back(readPlaceholder(n, d, name));
    const std::string number = std::to_string(marks.size() - 1);
    xmlNode* pi =
        xmlNewDocPI(result, reinterpret_cast<const xmlChar*>(kMark), reinterpret_cast<const xmlChar*>(number.c_str()));
    xmlReplaceNode(n, pi);
    xmlFreeNode(n);
  }
  return marks;
}

std::string spliceBulk(const std::string& serialised, const std::vector<BulkPlaceholder>& marks, const BulkData& d,
                       const std::string& name) {
  const std::string open = std::string("<?") + kMark + " ";
  // One allocation for the whole output: growing a string of megabytes copies it and touches
  // fresh pages each time.
  size_t estimate = serialised.size() + 64;
  for (const BulkPlaceholder& p : marks) estimate += estimatedSize(p, d);
  std::string s;
  s.reserve(estimate);
  size_t at = 0, count = 0;
  while (true) {
    const size_t m = serialised.find(open, at);
    if (m == std::string::npos) break;
    const size_t close = serialised.find("?>", m);
    size_t k = 0;
    auto r = std::from_chars(serialised.data() + m + open.size(), serialised.data() + close, k);
    if (close == std::string::npos || r.ptr != serialised.data() + close || k >= marks.size())
      fail(name, "a placeholder mark was altered while serialising");
    s.append(serialised, at, m - at);
    // The serialiser indented the mark; the list's own first indentation and last newline go.
    const size_t start = s.size();
    appendList(s, marks[k], d);
    size_t b = start;
    while (b < s.size() && s[b] == ' ') ++b;
    s.erase(start, b - start);
    if (s.size() > start && s.back() == '\n') s.pop_back();
    at = close + 2;
    ++count;
  }
  if (count != marks.size()) fail(name, "placeholder marks were lost while serialising");
  s.append(serialised, at, std::string::npos);
  return s;
}

std::string keyframesXml(const Track& track, const Transform& bind) {
  std::string s;
  appendKeyframes(s, track, bind, nullptr);
  return s;
}
std::string verticesXml(const Geometry& g) {
  std::string s;
  appendVertices(s, g);
  return s;
}
std::string facesXml(const SubMesh& sm) {
  std::string s;
  appendFaces(s, sm);
  return s;
}
std::string boneAssignmentsXml(const SubMesh& sm) {
  std::string s;
  appendBoneAssignments(s, sm);
  return s;
}

}  // namespace hanim::x3d
