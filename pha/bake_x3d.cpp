#include "pha/bake_x3d.h"

#include "core/hanim_tables.h"
#include "core/quaternion.h"
#include "core/transform.h"
#include "core/x3d_writer.h"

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

std::string bakeX3d(const Skeleton& s, const Clip& baked, const std::string& name) {
  const std::vector<Transform> bindModel = s.bindModel();
  X3dHumanoidScene scene;
  scene.name = xmlName(name);
  scene.title = scene.name + " performing " + (baked.name.empty() ? std::string("the program") : baked.name);
  scene.description = "pha bake: the program as one clip on the humanoid (pha-spec section 2)";
  scene.meta = {{"generator", "hanim pha bake"}};
  scene.positionDecimals = scene.rotationDecimals = scene.keyDecimals = 7;
  // joints parents first (the writer's order), index in the skeleton -> index in the scene
  std::vector<int> jointOf(s.bones.size(), -1);
  for (int b : s.order()) {
    const Bone& bone = s.bones[size_t(b)];
    X3dJoint j;
    j.name = xmlName(bone.name);
    j.parent = bone.parent >= 0 ? jointOf[size_t(bone.parent)] : -1;
    j.center = glm::dvec3(bindModel[size_t(b)].translation);
    if (const JointInfo* info = findJoint(bone.name)) {
      j.segment = info->segment;
      j.segmentShapes =
          "          <Shape><Appearance><Material diffuseColor='0.8 0.6 0.4'/></Appearance><Sphere "
          "radius='0.025'/></Shape>\n";
    }
    jointOf[size_t(b)] = int(scene.joints.size());
    scene.joints.push_back(std::move(j));
  }
  X3dClip clip;
  clip.name = xmlName(baked.name.empty() ? "clip" : baked.name);
  const double len = baked.length > 0.0f ? baked.length : 1.0;
  clip.cycleInterval = len;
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
    bool moves = false;
    glm::quat prev(1.0f, 0.0f, 0.0f, 0.0f);
    for (size_t k = 0; k < tr.keys.size(); ++k) {
      const X3dJointPose jp = x3dJointPose(pb, tr.keys[k].pose, bindModel[size_t(b)]);
      const glm::quat q = k ? onHemisphereOf(prev, jp.rotation) : jp.rotation;
      prev = q;
      t.rotations.push_back(glm::dquat(q));
      translations.push_back(glm::dvec3(jp.translation));
      moves |= glm::length(jp.translation) > 1e-7f;
    }
    if (moves) t.translations = std::move(translations);
    clip.tracks.push_back(std::move(t));
  }
  if (clip.fractions.size() < 2) clip.fractions = {0.0, 1.0};
  for (X3dTrack& t : clip.tracks)
    if (t.rotations.size() < clip.fractions.size()) t.rotations.assign(clip.fractions.size(), t.rotations.front());
  scene.clips.push_back(std::move(clip));
  return writeX3dHumanoid(scene);
}

}  // namespace hanim::pha
