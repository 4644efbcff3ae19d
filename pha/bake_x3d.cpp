#include "pha/bake_x3d.h"

#include "core/hanim_tables.h"
#include "core/quaternion.h"
#include "core/transform.h"
#include "core/x3d_mannequin.h"
#include "core/x3d_writer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hanim::pha {

namespace {

std::string xmlName(const std::string& s) {
  std::string r;
  for (char c : s) r += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') ? c : '_';
  return r;
}

// Rigid inverse (the bind poses have unit scale; scale is ignored here, see the header).
Transform inverseRigid(const Transform& t) {
  Transform r;
  r.rotation = glm::conjugate(t.rotation);
  r.translation = -(r.rotation * t.translation);
  return r;
}

// ---- the skin: every submesh's vertices in one Coordinate, one part per submesh ----

/// An OGRE material as an X3D Material (the inverse of x3d2ogre's mapping, docs/x3d2ogre.md
/// "Materials": ambient = ambientIntensity * diffuse, shininess * 128, alpha = 1 - transparency).
X3dMaterial x3dMaterial(const Material& m, const std::string& def) {
  X3dMaterial x;
  x.def = def;
  x.diffuse = glm::clamp(glm::dvec3(m.diffuse), 0.0, 1.0);
  x.specular = glm::clamp(glm::dvec3(m.specular), 0.0, 1.0);
  x.shininess = std::clamp(double(m.shininess) / 128.0, 0.0, 1.0);
  const double diffuse = double(m.diffuse.r) + m.diffuse.g + m.diffuse.b;
  const double ambient = double(m.ambient.r) + m.ambient.g + m.ambient.b;
  x.ambientIntensity = diffuse > 0.0 ? std::clamp(ambient / diffuse, 0.0, 1.0) : 0.2;
  x.emissive = glm::clamp(glm::dvec3(m.emissive), 0.0, 1.0);
  x.transparency = std::clamp(1.0 - double(m.alpha), 0.0, 1.0);
  return x;
}

class SkinBuilder {
 public:
  SkinBuilder(const X3dBakeModel& model, const std::vector<int>& jointOf, X3dHumanoidScene& scene)
      : model_(model), jointOf_(jointOf), scene_(scene) {}

  void build() {
    const Mesh& mesh = *model_.mesh;
    X3dSkin skin;
    for (const SubMesh& sm : mesh.submeshes) {
      if (sm.indices.empty()) continue;
      const Geometry& g = mesh.geometryOf(sm);
      const uint32_t offset = add(g, sm.useSharedVertices ? mesh.sharedAssignments : sm.assignments, skin);
      X3dSkinPart part;
      for (uint32_t i : sm.indices) {
        if (i >= g.positions.size())
          throw std::invalid_argument("bake X3D: submesh '" + sm.material +
                                      "' has a triangle index outside its vertices");
        part.triangles.push_back(offset + i);
      }
      const Material* mat = findMaterial(sm.material);
      if (mat) {
        part.material = x3dMaterial(*mat, materialDef(sm.material));
        auto urls = model_.textureUrls.find(mat->texture);
        if (!mat->texture.empty() && urls != model_.textureUrls.end() && !g.uvs.empty() && !g.uvs[0].empty())
          part.textureUrls = urls->second;
      } else {  // X3D's default Material
        part.material.specular = glm::dvec3(0.0);
        part.material.shininess = 0.2;
      }
      textured_ |= !part.textureUrls.empty();
      skin.parts.push_back(std::move(part));
    }
    if (skin.parts.empty()) return;  // a mesh without triangles: a skeleton without skin
    if (!allNormals_) skin.normals.clear();
    if (textured_) skin.texCoords = std::move(texCoords_);
    scene_.skin = std::move(skin);
  }

 private:
  /// Appends a geometry's vertices once (shared geometry is reached by several submeshes) and its
  /// weights to the joints; returns the index of its first vertex in the skin.
  uint32_t add(const Geometry& g, const std::vector<BoneAssignment>& assignments, X3dSkin& skin) {
    for (const auto& [geometry, offset] : added_)
      if (geometry == &g) return offset;
    const uint32_t offset = uint32_t(skin.positions.size());
    added_.push_back({&g, offset});
    const size_t n = g.positions.size();
    for (size_t v = 0; v < n; ++v) {
      skin.positions.push_back(glm::dvec3(g.positions[v]));
      skin.normals.push_back(v < g.normals.size() ? glm::dvec3(g.normals[v]) : glm::dvec3(0.0, 1.0, 0.0));
      // OGRE's v points down, X3D's t up
      const glm::vec2 uv = !g.uvs.empty() && v < g.uvs[0].size() ? g.uvs[0][v] : glm::vec2(0.0f);
      texCoords_.push_back(glm::dvec2(uv.x, 1.0 - double(uv.y)));
    }
    allNormals_ &= g.normals.size() == n;
    std::vector<BoneAssignment> a = assignments;
    const size_t bones = model_.skeleton->bones.size();
    uint16_t lowest = a.empty() ? 0 : a.front().bone;
    for (const BoneAssignment& x : a) {
      if (x.bone >= bones || x.vertex >= n)
        throw std::invalid_argument("bake X3D: a bone assignment (vertex " + std::to_string(x.vertex) + ", bone " +
                                    std::to_string(x.bone) + ") outside the mesh or the skeleton");
      lowest = std::min(lowest, x.bone);
    }
    limitWeights(a, n, 4);
    std::vector<std::vector<X3dInfluence>> influences(n);
    for (const BoneAssignment& x : a) influences[x.vertex].push_back({jointOf_[x.bone], double(x.weight)});
    for (size_t v = 0; v < n; ++v) {
      if (influences[v].empty()) influences[v].push_back({jointOf_[lowest], 1.0});  // as OGRE: the lowest bone used
      for (const X3dInfluence& i : quantiseSkinWeights(influences[v])) {
        X3dJoint& j = scene_.joints[size_t(i.joint)];
        j.skinIndex.push_back(offset + uint32_t(v));
        j.skinWeight.push_back(i.weight);
      }
    }
    return offset;
  }

  const Material* findMaterial(const std::string& name) const {
    if (!model_.materials) return nullptr;
    for (const Material& m : *model_.materials)
      if (m.name == name) return &m;
    return nullptr;
  }

  /// The Material's DEF: the OGRE name after its last '/', XML-safe and unique in the scene (x3d2ogre
  /// names a material BASE/DEF, so converting the bake back gives the same names).
  std::string materialDef(const std::string& name) {
    if (auto known = defs_.find(name); known != defs_.end()) return known->second;
    std::string base = xmlName(name.substr(name.find_last_of('/') + 1));
    if (base.empty() || std::isdigit(static_cast<unsigned char>(base[0])) || base[0] == '-') base = "M_" + base;
    std::string def = base;
    for (int k = 2; taken(def); ++k) def = base + "_" + std::to_string(k);
    return defs_[name] = def;
  }

  bool taken(const std::string& def) const {
    if (def.rfind("hanim_", 0) == 0 || def == "SkinCoord" || def == "SkinNormal" || def == "SkinTexCoord" ||
        def == "FollowView")
      return true;
    for (const X3dClip& c : scene_.clips)
      if (def == c.name || def.rfind(c.name + "_", 0) == 0) return true;
    for (const auto& [name, d] : defs_)
      if (d == def) return true;
    return false;
  }

  const X3dBakeModel& model_;
  const std::vector<int>& jointOf_;
  X3dHumanoidScene& scene_;
  std::vector<std::pair<const Geometry*, uint32_t>> added_;
  std::vector<glm::dvec2> texCoords_;
  bool allNormals_ = true, textured_ = false;
  std::map<std::string, std::string> defs_;  // OGRE material name -> DEF
};

// ---- the clip ----

/// The tracks as X3D joint fields; a translation only on a root, the others checked against the
/// tolerance.
X3dClip x3dClip(const Skeleton& s, const std::vector<Transform>& bindModel, const std::vector<int>& jointOf,
                const Clip& baked, const X3dBakeModel& model, Diagnostics* report) {
  X3dClip clip;
  clip.name = xmlName(baked.name.empty() ? "clip" : baked.name);
  const double len = baked.length > 0.0f ? baked.length : 1.0;
  clip.cycleInterval = std::round(len * 1e4) / 1e4;  // a float's seconds: 4 decimals, not its binary noise
  clip.loop = true;
  const Track* first = nullptr;
  for (const Track& tr : baked.tracks) {
    const int b = s.find(tr.bone);
    if (b < 0 || tr.keys.empty()) continue;
    if (!first) {
      first = &tr;
      for (const Key& k : tr.keys) clip.fractions.push_back(k.time / len);
    } else if (tr.keys.size() != first->keys.size()) {
      throw std::invalid_argument("bake X3D: the baked tracks do not share their key times");
    }
    const int p = s.bones[size_t(b)].parent;
    const Transform pb = p >= 0 ? bindModel[size_t(p)] : Transform{};
    X3dTrack t;
    t.joint = jointOf[size_t(b)];
    std::vector<glm::dvec3> translations;
    double most = 0.0, mostAt = 0.0;
    glm::quat prev(1.0f, 0.0f, 0.0f, 0.0f);
    for (size_t k = 0; k < tr.keys.size(); ++k) {
      const X3dJointPose jp = x3dJointPose(pb, tr.keys[k].pose, bindModel[size_t(b)]);
      const glm::quat q = k ? onHemisphereOf(prev, jp.rotation) : jp.rotation;
      prev = q;
      t.rotations.push_back(glm::dquat(q));
      translations.push_back(glm::dvec3(jp.translation));
      if (glm::length(jp.translation) > most) {
        most = glm::length(jp.translation);
        mostAt = tr.keys[k].time;
      }
    }
    if (p < 0) {
      if (most > 1e-6) t.translations = std::move(translations);
    } else if (most > kX3dJointTranslationTolerance && report) {
      report
          ->warning(model.diagnosticsFile, 0, 0,
                    "the program translates joint '" + tr.bone + "' by up to " + formatDecimal(most, 4) + " m (at " +
                        formatDecimal(mostAt, 3) +
                        " s); the X3D humanoid rotates it only: clips should only rotate joints and translate "
                        "humanoid_root (R3.7)",
                    "anim.translation")
          .node = tr.bone;
    }
    clip.tracks.push_back(std::move(t));
  }
  if (clip.fractions.size() < 2) clip.fractions = {0.0, 1.0};
  for (X3dTrack& t : clip.tracks)
    if (t.rotations.size() < clip.fractions.size()) t.rotations.assign(clip.fractions.size(), t.rotations.front());
  return clip;
}

// ---- the viewpoint ----

/// A camera in front of the figure, a little to its left and above, that keeps the offset from the
/// root's horizontal path (so it neither bobs with the steps nor swings round when the figure
/// turns), far enough for the figure's larger extent (with room for its movement) to fill at most
/// 2/3 of a 45 degree view.
X3dFollowViewpoint followViewpoint(const X3dHumanoidScene& scene, const X3dClip& clip, const Skeleton& s,
                                   const std::vector<Transform>& bindModel, const Clip& baked) {
  glm::dvec3 lo(1e30), hi(-1e30);
  auto extend = [&](const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  if (scene.skin)
    for (const glm::dvec3& p : scene.skin->positions) extend(p);
  for (const X3dJoint& j : scene.joints) extend(j.center);
  const double extent = std::max({hi.y - std::min(lo.y, 0.0), hi.x - lo.x, 0.5});
  const glm::dvec3 middle = (lo + hi) * 0.5;
  int root = -1;
  for (size_t b = 0; b < s.bones.size() && root < 0; ++b)
    if (s.bones[b].parent < 0) root = int(b);
  const Track* track = root >= 0 ? baked.track(s.bones[size_t(root)].name) : nullptr;
  const glm::dvec3 rootBind = root >= 0 ? glm::dvec3(bindModel[size_t(root)].translation) : glm::dvec3(0.0);
  const glm::dvec3 dir = glm::normalize(glm::dvec3(0.35, 0.25, 1.0));
  const double distance = 0.75 * extent / std::tan(M_PI / 8.0);
  X3dFollowViewpoint v;
  for (size_t k = 0; k < clip.fractions.size(); ++k) {
    glm::dvec3 target = middle;
    if (track && k < track->keys.size()) {
      const glm::dvec3 r = glm::dvec3(track->keys[k].pose.translation) - rootBind;
      target += glm::dvec3(r.x, 0.0, r.z);
    }
    v.positions.push_back(target + distance * dir);
  }
  // look along -dir: yaw about Y after pitch about X, no roll
  const glm::dvec3 look = -dir;
  v.orientation = quatFromAxisAngle(glm::dvec3(0.0, 1.0, 0.0), std::atan2(-look.x, -look.z)) *
                  quatFromAxisAngle(glm::dvec3(1.0, 0.0, 0.0), std::asin(look.y));
  v.centerOfRotation = v.positions.front() - distance * dir;
  return v;
}

}  // namespace

X3dJointPose x3dJointPose(const Transform& parentBind, const Transform& local, const Transform& bind) {
  Transform pb = parentBind, l = local, b = bind;
  pb.scale = l.scale = b.scale = glm::vec3(1.0f);
  const Transform d = compose(compose(pb, l), inverseRigid(b));
  X3dJointPose r;
  r.rotation = glm::normalize(d.rotation);
  const glm::vec3 c = bind.translation;
  r.translation = d.translation - c + r.rotation * c;
  return r;
}

std::string bakeX3d(const X3dBakeModel& model, const Clip& baked, Diagnostics* report) {
  if (!model.skeleton) throw std::invalid_argument("bake X3D: no skeleton");
  const Skeleton& s = *model.skeleton;
  const std::vector<Transform> bindModel = s.bindModel();
  X3dHumanoidScene scene;
  scene.name = xmlName(model.name.empty() ? "humanoid" : model.name);
  const std::string clip = baked.name.empty() ? std::string("the program") : baked.name;
  scene.title = scene.name + " performing " + (model.program.empty() ? clip : model.program + " (" + clip + ")");
  scene.description =
      std::string("pha bake: the program as one clip on the model's own humanoid (pha-spec section 2)") +
      (model.mesh ? "" : ", drawn as a mannequin (the model has no mesh)");
  scene.meta = {{"generator", "hanim pha bake"}};
  scene.positionDecimals = 6;
  scene.rotationDecimals = scene.keyDecimals = 7;
  std::vector<std::string> names;
  for (const Bone& b : s.bones) names.push_back(b.name);
  scene.loa = claimedLoa(names);
  // joints parents first (the writer's order), index in the skeleton -> index in the scene
  std::vector<int> jointOf(s.bones.size(), -1);
  double top = 0.0;  // the highest joint centre
  for (int b : s.order()) {
    const Bone& bone = s.bones[size_t(b)];
    X3dJoint j;
    j.name = xmlName(bone.name);
    j.parent = bone.parent >= 0 ? jointOf[size_t(bone.parent)] : -1;
    j.center = glm::dvec3(bindModel[size_t(b)].translation);
    if (const JointInfo* info = findJoint(bone.name)) j.segment = info->segment;
    top = std::max(top, j.center.y);
    jointOf[size_t(b)] = int(scene.joints.size());
    scene.joints.push_back(std::move(j));
  }
  scene.clips.push_back(x3dClip(s, bindModel, jointOf, baked, model, report));
  if (model.mesh) SkinBuilder(model, jointOf, scene).build();
  if (!scene.skin) addMannequinShapes(scene, std::clamp(top / 1.6, 0.2, 5.0));
  scene.followViewpoint = followViewpoint(scene, scene.clips[0], s, bindModel, baked);
  return writeX3dHumanoid(scene);
}

std::string bakeX3d(const Skeleton& skeleton, const Clip& baked, const std::string& humanoidName) {
  X3dBakeModel model;
  model.name = humanoidName;
  model.skeleton = &skeleton;
  return bakeX3d(model, baked);
}

}  // namespace hanim::pha
