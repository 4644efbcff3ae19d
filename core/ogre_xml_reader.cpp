#include "core/ogre_xml.h"

#include "core/ogre_xml_keys.h"
#include "core/quaternion.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <unordered_map>

namespace hanim {

namespace {

struct Reader {
  const XmlDocument& doc;

  [[noreturn]] void fail(const xmlNode* n, const std::string& msg, const char* rule = "ogre.xml") const {
    throw InputError(doc.name(), lineOf(n), n ? doc.columnOf(n) : 0, msg, rule);
  }

  std::string str(const xmlNode* n, const char* name) const {
    auto v = attribute(n, name);
    if (!v) fail(n, std::string("<") + std::string(nodeName(n)) + "> has no '" + name + "' attribute");
    return *v;
  }

  float real(const xmlNode* n, const char* name) const {
    const std::string s = str(n, name);
    return parseReal(n, name, s);
  }

  float realOr(const xmlNode* n, const char* name, float fallback) const {
    auto v = attribute(n, name);
    return v ? parseReal(n, name, *v) : fallback;
  }

  double realD(const xmlNode* n, const char* name) const {
    const std::string s = str(n, name);
    parseReal(n, name, s);
    return std::strtod(s.c_str(), nullptr);
  }

  glm::dvec3 xyzD(const xmlNode* n) const { return {realD(n, "x"), realD(n, "y"), realD(n, "z")}; }

  glm::dvec3 scaleD(const xmlNode* n) const {
    if (attribute(n, "factor")) return glm::dvec3(realD(n, "factor"));
    const bool x = bool(attribute(n, "x")), y = bool(attribute(n, "y")), z = bool(attribute(n, "z"));
    if (!(x && y && z)) fail(n, "<scale> needs 'factor' or all of x, y and z (OGRE 1.12 reads a missing y or z as 0)");
    return xyzD(n);
  }

  float parseReal(const xmlNode* n, const char* name, const std::string& s) const {
    const char* b = s.c_str();
    char* e = nullptr;
    errno = 0;
    const double d = std::strtod(b, &e);
    while (e && (*e == ' ' || *e == '\t' || *e == '\n' || *e == '\r')) ++e;
    if (e == b || *e != '\0') fail(n, std::string("'") + name + "' is not a number: '" + s + "'");
    if (!std::isfinite(d) || std::fabs(d) > 3.4028234e38)
      fail(n, std::string("'") + name + "' is not a finite float: '" + s + "'");
    return float(d);
  }

  uint64_t integer(const xmlNode* n, const char* name) const {
    const std::string s = str(n, name);
    if (s.empty() || s.size() > 18 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      fail(n, std::string("'") + name + "' is not a non-negative integer: '" + s + "'");
    if (s.size() > 1 && s[0] == '0')
      fail(n, std::string("'") + name + "' has a leading zero ('" + s + "'); OGRE would read it as octal");
    return std::stoull(s);
  }

  bool boolean(const xmlNode* n, const char* name, bool fallback) const {
    auto v = attribute(n, name);
    if (!v) return fallback;
    if (*v == "true" || *v == "1") return true;
    if (*v == "false" || *v == "0") return false;
    fail(n, std::string("'") + name + "' must be true or false, not '" + *v + "'");
  }

  glm::vec3 xyz(const xmlNode* n) const { return {real(n, "x"), real(n, "y"), real(n, "z")}; }

  glm::vec3 scale(const xmlNode* n) const {
    if (attribute(n, "factor")) {
      const float f = real(n, "factor");
      return glm::vec3(f);
    }
    const bool x = bool(attribute(n, "x")), y = bool(attribute(n, "y")), z = bool(attribute(n, "z"));
    if (!(x && y && z)) fail(n, "<scale> needs 'factor' or all of x, y and z (OGRE 1.12 reads a missing y or z as 0)");
    return xyz(n);
  }

  /// The unit quaternion of an OGRE <rotation>/<rotate>, in double.
  glm::dquat rotation(const xmlNode* n) const {
    const double angle = realD(n, "angle");
    const xmlNode* axis = child(n, "axis");
    if (!axis) fail(n, std::string("<") + std::string(nodeName(n)) + "> has no <axis>");
    const glm::dvec3 a = xyzD(axis);
    if (glm::length(a) < 1e-12 && std::fabs(angle) >= 1e-12) fail(axis, "rotation axis is zero with a non-zero angle");
    return ogreRotation(angle, a);
  }

  std::vector<xmlNode*> children(const xmlNode* n, const char* name) const {
    std::vector<xmlNode*> r;
    for (xmlNode* c = n->children; c; c = c->next)
      if (c->type == XML_ELEMENT_NODE && xmlStrEqual(c->name, reinterpret_cast<const xmlChar*>(name))) r.push_back(c);
    return r;
  }
};

}  // namespace

SkeletonFile readSkeletonXml(const XmlDocument& doc) {
  Reader rd{doc};
  const xmlNode* root = doc.root();
  if (nodeName(root) != "skeleton")
    rd.fail(root, "not an OGRE skeleton: the root element is <" + std::string(nodeName(root)) + ">");
  SkeletonFile out;
  if (auto bm = attribute(root, "blendmode")) out.cumulative = *bm == "cumulative";
  const xmlNode* bonesEl = child(root, "bones");
  if (!bonesEl) rd.fail(root, "<skeleton> has no <bones>");
  const xmlNode* hier = child(root, "bonehierarchy");
  if (!hier)
    rd.fail(root, "<skeleton> has no <bonehierarchy>; OGRE 1.12 would silently drop every bone position and animation");
  const auto boneEls = rd.children(bonesEl, "bone");
  std::vector<const xmlNode*> byId(boneEls.size(), nullptr);
  Skeleton& sk = out.skeleton;
  sk.bones.resize(boneEls.size());
  std::unordered_map<std::string, int> index;
  for (const xmlNode* b : boneEls) {
    const uint64_t id = rd.integer(b, "id");
    if (id >= boneEls.size())
      rd.fail(b, "bone id " + std::to_string(id) + " leaves a gap: ids must be 0.." +
                     std::to_string(boneEls.size() - 1) + " (OGRE crashes on gaps)");
    if (byId[id])
      rd.fail(b, "bone id " + std::to_string(id) + " is used twice (first at line " + std::to_string(lineOf(byId[id])) +
                     ")");
    byId[id] = b;
    Bone& bone = sk.bones[id];
    bone.name = rd.str(b, "name");
    if (bone.name.empty()) rd.fail(b, "bone " + std::to_string(id) + " has an empty name");
    if (!index.emplace(bone.name, int(id)).second) rd.fail(b, "two bones are named '" + bone.name + "'");
    if (const xmlNode* p = child(b, "position")) bone.bind.translation = rd.xyz(p);
    if (const xmlNode* r = child(b, "rotation")) bone.bind.rotation = glm::quat(rd.rotation(r));
    if (const xmlNode* s = child(b, "scale")) bone.bind.scale = rd.scale(s);
  }
  for (const xmlNode* bp : rd.children(hier, "boneparent")) {
    const std::string c = rd.str(bp, "bone"), p = rd.str(bp, "parent");
    auto ci = index.find(c), pi = index.find(p);
    if (ci == index.end()) rd.fail(bp, "<boneparent> names a missing bone '" + c + "'");
    if (pi == index.end()) rd.fail(bp, "<boneparent> names a missing parent '" + p + "'");
    if (sk.bones[size_t(ci->second)].parent >= 0) rd.fail(bp, "bone '" + c + "' is given two parents");
    sk.bones[size_t(ci->second)].parent = pi->second;
  }
  if (std::string e = sk.validate(); !e.empty()) rd.fail(hier, "bad bone hierarchy: " + e);

  if (const xmlNode* anims = child(root, "animations")) {
    for (const xmlNode* a : rd.children(anims, "animation")) {
      Clip clip;
      clip.name = rd.str(a, "name");
      clip.length = rd.real(a, "length");
      if (!(clip.length > 0.0f))
        rd.fail(a, "animation '" + clip.name + "' has length " + formatFloat(clip.length) + " (must be > 0)");
      for (const Clip& other : out.clips)
        if (other.name == clip.name) rd.fail(a, "two animations are named '" + clip.name + "'");
      if (child(a, "baseinfo")) rd.fail(child(a, "baseinfo"), "<baseinfo> (additive base key frames) is not supported");
      std::map<int, const xmlNode*> seen;
      if (const xmlNode* tracks = child(a, "tracks")) {
        for (const xmlNode* t : rd.children(tracks, "track")) {
          Track tr;
          tr.bone = rd.str(t, "bone");
          auto bi = index.find(tr.bone);
          if (bi == index.end())
            rd.fail(t, "animation '" + clip.name + "' has a track for '" + tr.bone + "', which is not a bone");
          if (auto [it, fresh] = seen.emplace(bi->second, t); !fresh)
            rd.fail(t, "animation '" + clip.name + "' has two tracks for bone '" + tr.bone + "' (first at line " +
                           std::to_string(lineOf(it->second)) + "); OGRE cannot load that");
          const Bone& bone = sk.bones[size_t(bi->second)];
          const xmlNode* kfs = child(t, "keyframes");
          if (!kfs) continue;
          for (const xmlNode* k : rd.children(kfs, "keyframe")) {
            Key key;
            key.time = rd.real(k, "time");
            if (key.time < 0.0f) rd.fail(k, "negative key time");
            glm::dvec3 dt(0.0), ds(1.0);
            glm::dquat dr(1, 0, 0, 0);
            if (const xmlNode* e = child(k, "translate")) dt = rd.xyzD(e);
            if (const xmlNode* e = child(k, "rotate")) dr = rd.rotation(e);
            if (const xmlNode* e = child(k, "scale")) ds = rd.scaleD(e);
            // keys are deltas from the bind pose (ogre-xml.md §5.2): back to absolute local
            // poses, in double so that what the writer wrote comes back bit for bit
            key.pose = keyFromDelta(dt, dr, ds, bone.bind);
            tr.keys.push_back(key);
          }
          std::stable_sort(tr.keys.begin(), tr.keys.end(), [](const Key& x, const Key& y) { return x.time < y.time; });
          std::vector<glm::quat> q(tr.keys.size());
          for (size_t i = 0; i < q.size(); ++i) q[i] = tr.keys[i].pose.rotation;
          makeHemisphereContinuous(q);  // R7.8: continuity on load
          for (size_t i = 0; i < q.size(); ++i) tr.keys[i].pose.rotation = q[i];
          // Keys after the animation's length: OGRE never reaches them, but it does interpolate
          // towards the first of them up to `length`. Keep exactly that: one key at `length`
          // with the pose OGRE shows there (linear, as OGRE's default), the later keys dropped.
          // Found by the ogre_xml fuzzer (tests/fuzz-regressions/ogre_xml/): such a file was read
          // and then refused by the writer, and every user of Clip assumes keys in [0, length].
          if (!tr.keys.empty() && tr.keys.back().time > clip.length) {
            const Transform atEnd = sampleTrack(tr, clip.length);
            while (!tr.keys.empty() && tr.keys.back().time >= clip.length) tr.keys.pop_back();
            tr.keys.push_back(Key{clip.length, atEnd});
          }
          clip.tracks.push_back(std::move(tr));
        }
      }
      out.clips.push_back(std::move(clip));
    }
  }
  return out;
}

SkeletonFile readSkeletonXmlFile(const std::string& path) { return readSkeletonXml(XmlDocument::parseFile(path)); }

namespace {

Geometry readGeometry(const Reader& rd, const xmlNode* g) {
  Geometry geo;
  size_t setBase = 0;
  for (const xmlNode* vb : rd.children(g, "vertexbuffer")) {
    const bool pos = rd.boolean(vb, "positions", false), nrm = rd.boolean(vb, "normals", false);
    const bool col = rd.boolean(vb, "colours_diffuse", false);
    size_t sets = 0;
    if (attribute(vb, "texture_coords")) sets = rd.integer(vb, "texture_coords");
    if (sets > 8) rd.fail(vb, "more than 8 texture coordinate sets");
    for (size_t k = 0; k < sets; ++k) {
      const std::string key = "texture_coord_dimensions_" + std::to_string(k);
      auto d = attribute(vb, key.c_str());
      if (d && *d != "2" && *d != "float2")
        rd.fail(vb, "texture coordinates of dimension '" + *d + "' are not supported (only float2)");
    }
    const auto verts = rd.children(vb, "vertex");
    if (pos) geo.positions.reserve(verts.size());
    if (geo.uvs.size() < setBase + sets) geo.uvs.resize(setBase + sets);
    for (const xmlNode* v : verts) {
      if (pos) {
        const xmlNode* e = child(v, "position");
        if (!e) rd.fail(v, "vertex has no <position> although the buffer declares positions");
        geo.positions.push_back(rd.xyz(e));
      }
      if (nrm) {
        const xmlNode* e = child(v, "normal");
        if (!e) rd.fail(v, "vertex has no <normal> although the buffer declares normals");
        geo.normals.push_back(rd.xyz(e));
      }
      if (col) {
        const xmlNode* e = child(v, "colour_diffuse");
        if (!e) rd.fail(v, "vertex has no <colour_diffuse> although the buffer declares colours");
        const std::string s = rd.str(e, "value");
        float c[4] = {1, 1, 1, 1};
        int nread = std::sscanf(s.c_str(), "%f %f %f %f", &c[0], &c[1], &c[2], &c[3]);
        if (nread < 3) rd.fail(e, "colour '" + s + "' needs 3 or 4 numbers");
        geo.colours.emplace_back(c[0], c[1], c[2], c[3]);
      }
      size_t k = 0;
      for (const xmlNode* tc : rd.children(v, "texcoord")) {
        if (k >= sets) break;
        geo.uvs[setBase + k].emplace_back(rd.real(tc, "u"), rd.realOr(tc, "v", 0.0f));
        if (!attribute(tc, "v")) rd.fail(tc, "texcoord has no 'v'");
        ++k;
      }
      if (k < sets)
        rd.fail(v, "vertex has " + std::to_string(k) + " texcoords, the buffer declares " + std::to_string(sets));
    }
    setBase += sets;
  }
  const size_t n = geo.positions.size();
  if (!geo.normals.empty() && geo.normals.size() != n)
    rd.fail(g, "normals and positions are in buffers of different sizes");
  if (!geo.colours.empty() && geo.colours.size() != n)
    rd.fail(g, "colours and positions are in buffers of different sizes");
  for (const auto& uv : geo.uvs)
    if (uv.size() != n) rd.fail(g, "texture coordinates and positions are in buffers of different sizes");
  return geo;
}

std::vector<BoneAssignment> readAssignments(const Reader& rd, const xmlNode* ba, size_t vertexCount) {
  std::vector<BoneAssignment> r;
  if (!ba) return r;
  for (const xmlNode* a : rd.children(ba, "vertexboneassignment")) {
    BoneAssignment x;
    const uint64_t v = rd.integer(a, "vertexindex"), b = rd.integer(a, "boneindex");
    if (v >= vertexCount)
      rd.fail(a, "vertexindex " + std::to_string(v) + " out of range (" + std::to_string(vertexCount) + " vertices)");
    if (b > 65535) rd.fail(a, "boneindex " + std::to_string(b) + " out of range");
    if (!attribute(a, "weight"))
      rd.fail(a, "<vertexboneassignment> has no 'weight' (OGRE reads it as 0, which gives NaN positions)");
    x.vertex = uint32_t(v);
    x.bone = uint16_t(b);
    x.weight = rd.real(a, "weight");
    r.push_back(x);
  }
  return r;
}

}  // namespace

Mesh readMeshXml(const XmlDocument& doc) {
  Reader rd{doc};
  const xmlNode* root = doc.root();
  if (nodeName(root) != "mesh")
    rd.fail(root, "not an OGRE mesh: the root element is <" + std::string(nodeName(root)) + ">");
  Mesh m;
  if (const xmlNode* sg = child(root, "sharedgeometry")) m.shared = readGeometry(rd, sg);
  const xmlNode* subs = child(root, "submeshes");
  if (!subs) rd.fail(root, "<mesh> has no <submeshes>");
  for (const xmlNode* s : rd.children(subs, "submesh")) {
    SubMesh sm;
    sm.material = attribute(s, "material").value_or("");
    sm.useSharedVertices = rd.boolean(s, "usesharedvertices", false);
    const std::string op = attribute(s, "operationtype").value_or("triangle_list");
    if (op != "triangle_list") rd.fail(s, "operationtype '" + op + "' is not supported (only triangle_list)");
    if (!sm.useSharedVertices) {
      const xmlNode* g = child(s, "geometry");
      if (!g) rd.fail(s, "<submesh> without shared vertices has no <geometry>");
      sm.geometry = readGeometry(rd, g);
      sm.assignments = readAssignments(rd, child(s, "boneassignments"), sm.geometry.vertexCount());
    }
    const size_t nv = sm.useSharedVertices ? m.shared.vertexCount() : sm.geometry.vertexCount();
    if (const xmlNode* faces = child(s, "faces")) {
      for (const xmlNode* f : rd.children(faces, "face")) {
        for (const char* k : {"v1", "v2", "v3"}) {
          const uint64_t ix = rd.integer(f, k);
          if (ix >= nv)
            rd.fail(f,
                    std::string(k) + "=" + std::to_string(ix) + " out of range (" + std::to_string(nv) + " vertices)");
          sm.indices.push_back(uint32_t(ix));
        }
      }
    }
    m.submeshes.push_back(std::move(sm));
  }
  if (const xmlNode* sl = child(root, "skeletonlink")) m.skeletonLink = rd.str(sl, "name");
  m.sharedAssignments = readAssignments(rd, child(root, "boneassignments"), m.shared.vertexCount());
  return m;
}

Mesh readMeshXmlFile(const std::string& path) { return readMeshXml(XmlDocument::parseFile(path)); }

}  // namespace hanim
