// Humanoid mesh building: walks segment/site/skin shapes, triangulates them with the geometry
// functions (x3d_geometry.h), places the vertices in model space (bind pose) and weights them.
#include "converters/x3d2ogre/humanoid_mesh.h"

#include "converters/x3d/skin_check.h"
#include "converters/x3d2ogre/geometry.h"

#include <glm/gtc/matrix_transform.hpp>

#include <sys/stat.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace hanim::x3d {

namespace {

struct ShapeRef {
  const Node* shape;
  glm::dmat4 frame;   ///< shape coordinates -> model space (bind pose)
  int bone;           ///< rigid bone, or -1 for skin shapes (weighted per vertex)
  const Node* owner;  ///< the Segment, Site or Joint it lies below, or the humanoid (skin)
};

/// The `children` of a node, including those an expanded ProtoBody node receives through
/// IS/connect (`<connect nodeField='children' protoField='children'/>`).
std::vector<const Node*> childrenOf(const Node* n) {
  std::vector<const Node*> out = n->childrenIn("children");
  for (const IsConnect& c : n->connects)
    if (c.nodeField == "children" && c.instance)
      for (const Node* k : c.instance->childrenIn(c.protoField)) out.push_back(k);
  return out;
}

/// Collects Shapes below `n` with the accumulated transform; grouping nodes are entered, H-Anim
/// joints are not (they are their own bones), Switch follows whichChoice, LOD its first level.
void collectShapes(const Node* n, const glm::dmat4& m, int bone, const Node* owner, std::vector<ShapeRef>& out,
                   std::set<const Node*>& stack, Diagnostics& d) {
  n = n->resolved();
  if (!stack.insert(n).second) return;  // a USE cycle
  if (n->type == "Shape") {
    out.push_back({n, m, bone, owner});
  } else if (isJointNode(*n) || isHumanoidNode(*n)) {
    // not geometry of this part
  } else if (n->type == "Transform" || isSiteNode(*n)) {
    const glm::dmat4 local = transformMatrix(readTransformFields(*n), n->place);
    for (const Node* c : childrenOf(n)) collectShapes(c, m * local, bone, owner, out, stack, d);
  } else if (n->type == "Switch") {
    int which = -1;
    if (const Field* f = n->field("whichChoice")) which = parseSFInt32(*f);
    auto kids = childrenOf(n);
    if (which >= 0 && size_t(which) < kids.size()) collectShapes(kids[size_t(which)], m, bone, owner, out, stack, d);
  } else if (n->type == "LOD") {
    auto kids = n->childrenIn("children");
    if (kids.empty()) kids = n->childrenIn("level");
    if (!kids.empty()) collectShapes(kids.front(), m, bone, owner, out, stack, d);
  } else if (n->fromProto && !n->protoName.empty() && n->type == n->protoName) {
    // An expanded ProtoInstance renders as the first node of its body.
    auto body = n->childrenIn(kProtoBodyField);
    if (!body.empty()) collectShapes(body.front(), m, bone, owner, out, stack, d);
  } else {
    // Group, StaticGroup, Collision, Billboard (taken unrotated), Anchor, Inline, Segment...
    for (const Node* c : childrenOf(n)) collectShapes(c, m, bone, owner, out, stack, d);
  }
  stack.erase(n);
}

const Node* firstChild(const Node* n, const char* cf) {
  auto v = n->childrenIn(cf);
  return v.empty() ? nullptr : v.front();
}

bool fieldBool(const Node& n, const char* name, bool dflt) {
  const Field* f = n.field(name);
  return f ? parseSFBool(*f) : dflt;
}
double fieldFloat(const Node& n, const char* name, double dflt) {
  const Field* f = n.field(name);
  return f ? parseSFFloat(*f) : dflt;
}
glm::dvec3 fieldVec3(const Node& n, const char* name, glm::dvec3 dflt) {
  const Field* f = n.field(name);
  return f ? parseSFVec3f(*f) : dflt;
}
std::vector<int32_t> fieldInts(const Node& n, const char* name) {
  const Field* f = n.field(name);
  return f ? parseMFInt32(*f) : std::vector<int32_t>{};
}

std::vector<glm::dvec3> coordPoints(const Node* c) {
  if (!c) return {};
  const Field* f = c->field("point");
  return f ? parseMFVec3f(*f) : std::vector<glm::dvec3>{};
}

bool fileExists(const std::string& p) {
  struct stat st {};
  return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::string baseNameOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// Material properties of a Shape's Appearance (X3D defaults; no Material = unlit white).
/// `textureFile` receives the image file's path when the texture is usable (for the glTF output).
Material materialOf(const Node* shape, const std::string& confineTo, Diagnostics& d, bool& textured,
                    std::set<const Node*>& warnedTextures, std::string& textureFile) {
  Material m;
  textured = false;
  const Node* app = firstChild(shape, "appearance");
  const Node* mat = app ? firstChild(app, "material") : nullptr;
  if (!mat) {
    // X3D: no Material means unlit; emulate with a full emissive white.
    m.diffuse = glm::vec3(0.0f);
    m.ambient = glm::vec3(0.0f);
    m.emissive = glm::vec3(1.0f);
    m.shininess = 0.0f;
  } else {
    const glm::dvec3 diffuse = fieldVec3(*mat, "diffuseColor", {0.8, 0.8, 0.8});
    const double ambientIntensity = fieldFloat(*mat, "ambientIntensity", 0.2);
    m.diffuse = glm::clamp(glm::vec3(diffuse), 0.0f, 1.0f);
    m.ambient = glm::clamp(glm::vec3(diffuse * ambientIntensity), 0.0f, 1.0f);
    m.specular = glm::clamp(glm::vec3(fieldVec3(*mat, "specularColor", {0, 0, 0})), 0.0f, 1.0f);
    m.emissive = glm::clamp(glm::vec3(fieldVec3(*mat, "emissiveColor", {0, 0, 0})), 0.0f, 1.0f);
    m.shininess = float(std::clamp(fieldFloat(*mat, "shininess", 0.2), 0.0, 1.0) * 128.0);
    m.alpha = float(1.0 - std::clamp(fieldFloat(*mat, "transparency", 0.0), 0.0, 1.0));
  }
  if (const Node* tex = app ? firstChild(app, "texture") : nullptr) {
    textured = true;
    if (tex->type == "ImageTexture") {
      std::vector<std::string> urls;
      if (const Field* f = tex->field("url")) urls = parseMFString(*f);
      std::string found;
      for (const std::string& u : urls) {
        if (u.find("://") != std::string::npos) continue;
        const std::string p = u[0] == '/' ? u : dirOf(tex->place.file) + "/" + u;
        if (fileExists(p)) {
          // nothing outside the input's folder is read, symlinks included
          const std::string root = confineTo.empty() ? dirOf(tex->place.file) : confineTo;
          if (!insideFolder(p, root)) {
            if (warnedTextures.insert(tex).second)
              d.warning(tex->place.file, tex->place.line, tex->place.column,
                        "ImageTexture '" + u + "' lies outside the input's folder '" + root + "'; no texture unit",
                        "x3d.path")
                  .node = tex->def;
            continue;
          }
          found = p;
          break;
        }
      }
      const std::string bn = baseNameOf(found);
      const bool usable = !found.empty() && bn.find_first_of(" \t\"'{}") == std::string::npos;
      if (usable) {
        m.texture = bn;
        textureFile = found;
      } else if (warnedTextures.insert(tex).second)
        d.warning(tex->place.file, tex->place.line, tex->place.column,
                  urls.empty()
                      ? "ImageTexture without url; no texture unit"
                      : "ImageTexture '" + urls.front() + "' " +
                            (found.empty() ? "not found locally" : "has a file name OGRE scripts cannot hold") +
                            "; no texture unit",
                  "mesh.texture")
            .node = tex->def;
    } else if (warnedTextures.insert(tex).second) {
      d.note(tex->place.file, tex->place.line, tex->place.column, tex->type + " is not converted; no texture unit",
             "mesh.texture");
    }
  }
  return m;
}

std::string materialKey(const Material& m) {
  char buf[512];
  snprintf(buf, sizeof buf, "%a %a %a|%a %a %a|%a %a %a|%a|%a %a %a|%a|", m.diffuse.r, m.diffuse.g, m.diffuse.b,
           m.ambient.r, m.ambient.g, m.ambient.b, m.specular.r, m.specular.g, m.specular.b, m.shininess, m.emissive.r,
           m.emissive.g, m.emissive.b, m.alpha);
  return buf + m.texture;
}

/// The skin's binding-pose arrays (skinBindingCoords/Normals) that replace skinCoord's points and
/// skinNormal's vectors in the skin shapes that use those nodes; null members replace nothing.
struct BindingMesh {
  const Node* coord = nullptr;
  const std::vector<glm::dvec3>* points = nullptr;
  const Node* normal = nullptr;
  const std::vector<glm::dvec3>* normals = nullptr;
};

/// Triangulates one geometry node; returns false (with a note) for node types that are not surfaces.
bool triangulate(const Node& g, bool textured, const MeshOptions& opt, const BindingMesh& binding, TriangleMesh& out,
                 Diagnostics& d) {
  const GeometryPlace where{g.place.file, g.place.line, g.place.column};
  const std::string& t = g.type;
  if (t == "Box") {
    out = box(fieldVec3(g, "size", {2, 2, 2}));
    return true;
  }
  if (t == "Sphere") {
    out = sphere(fieldFloat(g, "radius", 1.0), opt.primitiveSegments);
    return true;
  }
  if (t == "Cylinder") {
    out = cylinder(fieldFloat(g, "radius", 1.0), fieldFloat(g, "height", 2.0), fieldBool(g, "top", true),
                   fieldBool(g, "bottom", true), fieldBool(g, "side", true), opt.primitiveSegments);
    return true;
  }
  if (t == "Cone") {
    out = cone(fieldFloat(g, "bottomRadius", 1.0), fieldFloat(g, "height", 2.0), fieldBool(g, "bottom", true),
               fieldBool(g, "side", true), opt.primitiveSegments);
    return true;
  }
  const bool known = t == "IndexedFaceSet" || t == "IndexedTriangleSet" || t == "TriangleSet" ||
                     t == "IndexedTriangleStripSet" || t == "IndexedTriangleFanSet" || t == "TriangleStripSet" ||
                     t == "TriangleFanSet";
  if (!known) return false;
  PolygonInput in;
  const Node* coord = firstChild(&g, "coord");
  in.coords = binding.points && coord == binding.coord ? *binding.points : coordPoints(coord);
  if (const Node* n = firstChild(&g, "normal")) {
    if (binding.normals && n == binding.normal)
      in.normals = *binding.normals;
    else if (const Field* f = n->field("vector"))
      in.normals = parseMFVec3f(*f);
  }
  if (const Node* tc = firstChild(&g, "texCoord"))
    if (const Field* f = tc->field("point")) in.texCoords = parseMFVec2f(*f);
  if (const Node* c = firstChild(&g, "color"))
    if (const Field* f = c->field("color")) in.colors = parseMFColor(*f, c->type == "ColorRGBA" ? 4 : 3);
  in.normalPerVertex = fieldBool(g, "normalPerVertex", true);
  in.colorPerVertex = fieldBool(g, "colorPerVertex", true);
  in.ccw = fieldBool(g, "ccw", true);
  in.convex = fieldBool(g, "convex", true);
  in.generateTexCoords = textured;
  if (t == "IndexedFaceSet") {
    in.coordIndex = fieldInts(g, "coordIndex");
    in.normalIndex = fieldInts(g, "normalIndex");
    in.texCoordIndex = fieldInts(g, "texCoordIndex");
    in.colorIndex = fieldInts(g, "colorIndex");
    in.creaseAngle = fieldFloat(g, "creaseAngle", 0.0);
    out = indexedFaceSet(in, where, d);
  } else if (t == "TriangleSet") {
    out = triangleSet(in, where, d);
  } else if (t == "TriangleStripSet" || t == "TriangleFanSet") {
    in.vertexCount = fieldInts(g, t == "TriangleStripSet" ? "stripCount" : "fanCount");
    out = t == "TriangleStripSet" ? triangleStripSet(in, where, d) : triangleFanSet(in, where, d);
  } else {
    in.coordIndex = fieldInts(g, "index");
    out = t == "IndexedTriangleSet"        ? indexedTriangleSet(in, where, d)
          : t == "IndexedTriangleStripSet" ? indexedTriangleStripSet(in, where, d)
                                           : indexedTriangleFanSet(in, where, d);
  }
  return true;
}

/// skinBindingCoords/Normals (hanim.md §4.4) as X_ITE uses them: the rest mesh of the skin, in the
/// binding pose, indexed like skinCoord/skinNormal; without skinBindingNormals the skin's normals
/// stay skinNormal's. Arrays whose size differs from the node they replace are ignored (warning).
BindingMesh bindingMesh(const Humanoid& h, size_t skinPoints, Diagnostics& d) {
  BindingMesh b;
  const auto usable = [&](const Humanoid::BindingArray& a, const char* field, const Node* replaced,
                          const char* replacedField, size_t count) {
    if (!a.present) return false;
    std::string why;
    if (!replaced)
      why = std::string("the humanoid has no ") + replacedField;
    else if (a.values.size() != count)
      why = std::to_string(a.values.size()) + " values for the " + std::to_string(count) + " of " + replacedField;
    if (why.empty()) return true;
    d.warning(a.place.file, a.place.line, a.place.column,
              std::string(field) + ": " + why + "; ignored, the skin is taken from " + replacedField, "hanim.binding");
    return false;
  };
  if (usable(h.skinBindingCoords, "skinBindingCoords", h.skinCoord, "skinCoord", skinPoints)) {
    b.coord = h.skinCoord;
    b.points = &h.skinBindingCoords.values;
  }
  // skinNormal is parsed here only to count it, and only when there are binding normals to check
  const Field* nv = h.skinBindingNormals.present && h.skinNormal ? h.skinNormal->field("vector") : nullptr;
  const size_t normalCount = nv ? parseMFVec3f(*nv).size() : 0;
  if (usable(h.skinBindingNormals, "skinBindingNormals", h.skinNormal, "skinNormal", normalCount)) {
    b.normal = h.skinNormal;
    b.normals = &h.skinBindingNormals.values;
  }
  return b;
}

struct Part {
  Material material;
  Geometry geometry;
  std::vector<uint32_t> indices;
  std::vector<BoneAssignment> assignments;
};

/// Pass 1: every Shape of the humanoid with its model-space frame and the bone that moves it.
/// Rigid parts: segments, non-H-Anim joint children, sites under joints; skin shapes last.
std::vector<ShapeRef> collectHumanoidShapes(const Humanoid& h, const BindFrames& frames, Diagnostics& d) {
  std::vector<ShapeRef> shapes;
  std::set<const Node*> stack;
  for (size_t j = 0; j < h.joints.size(); ++j) {
    for (const Node* s : h.joints[j].segments) collectShapes(s, frames.jointChildFrame[j], int(j), s, shapes, stack, d);
    for (const Node* s : h.joints[j].otherChildren)
      collectShapes(s, frames.jointChildFrame[j], int(j), h.joints[j].node, shapes, stack, d);
  }
  for (const HumanoidSite& s : h.sites)
    if (s.joint >= 0) collectShapes(s.node, frames.jointChildFrame[size_t(s.joint)], s.joint, s.node, shapes, stack, d);
  // shapes whose coord is the humanoid's skinCoord are weighted per vertex; others are rigid
  for (const Node* s : h.skin) collectShapes(s, frames.humanoid, -1, h.node, shapes, stack, d);
  return shapes;
}

/// Pass 2: per skinCoord vertex the (joint, weight) pairs (hanim.md §5), checked as the validator
/// checks them (converters/x3d/skin_check.h).
SkinWeights skinWeightsOf(const Humanoid& h, const BindFrames& frames, size_t skinPoints, Diagnostics& d) {
  SkinInput skin;
  skin.hasCoord = h.skinCoord != nullptr;
  skin.coordCount = skinPoints;
  if (h.skinCoord) skin.coordPlace = h.skinCoord->place, skin.coordNode = h.skinCoord->def;
  skin.humanoidPlace = h.node->place;
  skin.rootJoint = h.joints.empty() ? std::string() : h.joints[size_t(frames.rootBone)].name;
  std::vector<uint16_t> jointOf;  // SkinInput::joints index -> joint
  for (size_t j = 0; j < h.joints.size(); ++j) {
    const HumanoidJoint& jt = h.joints[j];
    if (jt.skinCoordIndex.empty() && jt.skinCoordWeight.empty()) continue;
    skin.joints.push_back({jt.name, jt.node->def, jt.node->place, jt.skinCoordIndex, jt.skinCoordWeight});
    jointOf.push_back(uint16_t(j));
  }
  SkinWeights weights = checkSkin(skin, SkinUse::Convert, d);
  for (auto& w : weights)
    for (auto& x : w) x.first = jointOf[x.first];
  return weights;
}

/// Pass 3, per shape: its triangles appended to `part` in model space (mirroring frames keep the
/// winding front-facing), uvs with v flipped, each vertex weighted rigidly to the shape's bone or,
/// for skin shapes, by its skinCoord vertex's weights (unweighted vertices follow the root bone).
void appendShape(const ShapeRef& s, const TriangleMesh& tm, bool skinned, const SkinWeights& skinWeights, int rootBone,
                 Part& part) {
  const uint32_t base = uint32_t(part.geometry.positions.size());
  const glm::dmat3 nm = glm::transpose(glm::inverse(glm::dmat3(s.frame)));
  const bool flip = glm::determinant(glm::dmat3(s.frame)) < 0;
  const bool hasUv = !tm.uvs.empty();
  if (!part.geometry.positions.empty() && part.geometry.uvs.empty() != !hasUv) {
    // Mixed: give the part uvs everywhere (zeros where a shape has none).
    if (part.geometry.uvs.empty())
      part.geometry.uvs.assign(1, std::vector<glm::vec2>(part.geometry.positions.size(), glm::vec2(0.0f)));
  } else if (part.geometry.positions.empty() && hasUv) {
    part.geometry.uvs.assign(1, {});
  }
  for (size_t v = 0; v < tm.positions.size(); ++v) {
    part.geometry.positions.push_back(glm::vec3(s.frame * glm::dvec4(tm.positions[v], 1.0)));
    const glm::dvec3 n = nm * tm.normals[v];
    const double len = glm::length(n);
    part.geometry.normals.push_back(len > 0 ? glm::vec3(n / len) : glm::vec3(0, 1, 0));
    if (!part.geometry.uvs.empty())
      part.geometry.uvs[0].push_back(hasUv ? glm::vec2(float(tm.uvs[v].x), float(1.0 - tm.uvs[v].y)) : glm::vec2(0.0f));
    const uint32_t vi = base + uint32_t(v);
    if (!skinned) {
      part.assignments.push_back({vi, uint16_t(s.bone < 0 ? rootBone : s.bone), 1.0f});
    } else {
      const int32_t src = v < tm.sourceCoord.size() ? tm.sourceCoord[v] : -1;
      if (src >= 0 && size_t(src) < skinWeights.size() && !skinWeights[size_t(src)].empty()) {
        for (auto& [bone, w] : skinWeights[size_t(src)]) part.assignments.push_back({vi, bone, w});
      } else {
        part.assignments.push_back({vi, uint16_t(rootBone), 1.0f});
      }
    }
  }
  for (size_t k = 0; k + 2 < tm.indices.size(); k += 3) {
    part.indices.push_back(base + tm.indices[k]);
    part.indices.push_back(base + (flip ? tm.indices[k + 2] : tm.indices[k + 1]));
    part.indices.push_back(base + (flip ? tm.indices[k + 1] : tm.indices[k + 2]));
  }
}

}  // namespace

MeshBuild buildHumanoidMesh(const Humanoid& h, const BindFrames& frames, const MeshOptions& opt, Diagnostics& d) {
  MeshBuild out;
  const std::vector<ShapeRef> shapes = collectHumanoidShapes(h, frames, d);
  const std::vector<glm::dvec3> skinPoints = coordPoints(h.skinCoord);
  const BindingMesh binding = bindingMesh(h, skinPoints.size(), d);
  const SkinWeights skinWeights = skinWeightsOf(h, frames, skinPoints.size(), d);

  // Pass 3: triangulate each shape into the part of its material.
  std::map<std::string, size_t> partOf;  // material key -> part
  std::vector<Part> parts;
  std::set<std::pair<const Node*, std::string>> ignoredTypes;  // (owner, geometry type) noted
  std::set<const Node*> warnedTextures;  // one warning per texture node, however often it is USE'd
  for (const ShapeRef& s : shapes) {
    const Node* geom = firstChild(s.shape, "geometry");
    if (!geom) {
      out.skipped.push_back({s.owner, s.shape, ""});
      continue;
    }
    bool textured = false;
    std::string textureFile;
    const Material mat = materialOf(s.shape, opt.confineTo, d, textured, warnedTextures, textureFile);
    if (!textureFile.empty()) out.textureFiles.emplace(mat.texture, textureFile);
    TriangleMesh tm;
    if (!triangulate(*geom, textured, opt, binding, tm, d)) {
      if (ignoredTypes.insert({s.owner, geom->type}).second) {
        const std::string ownerName = nodeLabel(*s.owner);
        d.note(geom->place.file, geom->place.line, geom->place.column,
               geom->type + " is not a surface; not converted (noted once per type in " + s.owner->type +
                   (ownerName.empty() ? "" : " '" + ownerName + "'") + ")",
               "mesh.ignored")
            .node = s.owner->def;
      }
      out.skipped.push_back({s.owner, s.shape, "mesh.ignored"});
      continue;
    }
    if (tm.indices.empty()) {
      out.skipped.push_back({s.owner, s.shape, ""});
      continue;
    }
    const bool skinned = s.bone < 0 && h.skinCoord && firstChild(geom, "coord") == h.skinCoord;
    if (s.bone < 0 && !skinned)
      d.warning(s.shape->place.file, s.shape->place.line, s.shape->place.column,
                "skin Shape that does not use the humanoid's skinCoord; it is attached rigidly to the root bone",
                "skin.rigid");
    auto it = partOf.find(materialKey(mat));
    if (it == partOf.end()) {
      it = partOf.emplace(materialKey(mat), parts.size()).first;
      parts.push_back({});
      parts.back().material = mat;
    }
    out.shapes.push_back({s.owner, s.shape, it->second});
    appendShape(s, tm, skinned, skinWeights, frames.rootBone, parts[it->second]);
    out.triangles += tm.indices.size() / 3;
  }

  // Pass 4: one submesh per part, at most 4 weights per vertex.
  for (Part& p : parts) {
    SubMesh sm;
    sm.geometry = std::move(p.geometry);
    sm.indices = std::move(p.indices);
    sm.assignments = std::move(p.assignments);
    out.weightLimits.push_back(limitWeights(sm.assignments, sm.geometry.vertexCount(), 4));
    out.mesh.submeshes.push_back(std::move(sm));
    out.materials.push_back(p.material);
  }
  return out;
}

}  // namespace hanim::x3d
