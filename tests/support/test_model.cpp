#include "tests/support/test_model.h"

#include "core/quaternion.h"

namespace hanim::test {

namespace {
constexpr float kDeg = 3.14159265358979f / 180.0f;
glm::quat rot(float x, float y, float z, float degrees) {
  return quatFromAxisAngle(glm::vec3(x, y, z), degrees * kDeg);
}
// products in double, rounded once: unit quaternions as the converters produce them
glm::quat operator*(const glm::quat& a, const glm::quat& b) {
  return glm::quat(glm::normalize(glm::dquat(a) * glm::dquat(b)));
}
Bone bone(const char* name, int parent, glm::vec3 pos, glm::quat r = glm::quat(1, 0, 0, 0),
          glm::vec3 s = glm::vec3(1)) {
  Bone b;
  b.name = name;
  b.parent = parent;
  b.bind.translation = pos;
  b.bind.rotation = r;
  b.bind.scale = s;
  return b;
}
Key key(float t, glm::vec3 p, glm::quat r, glm::vec3 s = glm::vec3(1)) {
  Key k;
  k.time = t;
  k.pose.translation = p;
  k.pose.rotation = r;
  k.pose.scale = s;
  return k;
}
}  // namespace

Skeleton testSkeleton() {
  Skeleton s;
  // ids: 0 root, 1 r_shoulder (parent vl5 = 2, listed after it), 2 vl5, 3 l_shoulder, 4 l_elbow, 5 l_radiocarpal
  s.bones.push_back(bone("humanoid_root", -1, {0.0f, 1.0f, 0.02f}, rot(0, 0, 1, 30)));
  s.bones.push_back(bone("r_shoulder", 2, {-0.2f, 0.4f, 0.0f}, rot(0, 1, 0, 15)));
  s.bones.push_back(bone("vl5", 0, {0.0f, 0.3f, 0.05f}, rot(1, 0, 0, 10)));
  s.bones.push_back(bone("l_shoulder", 2, {0.2f, 0.4f, 0.0f}, rot(0, -1, 0, 20) * rot(0, 0, 1, 90)));
  s.bones.push_back(bone("l_elbow", 3, {0.3f, 0.0f, 0.0f}));
  s.bones.push_back(bone("l_radiocarpal", 4, {0.25f, 0.0f, 0.01f}, rot(1, 0, 0, 45), glm::vec3(1.0f)));
  return s;
}

std::vector<Clip> testClips() {
  const Skeleton s = testSkeleton();
  std::vector<Clip> clips;
  Clip wave;
  wave.name = "wave";
  wave.length = 2.0f;
  {
    Track t;  // keys start after 0 and end before the length
    t.bone = "l_shoulder";
    const glm::quat b = s.bones[3].bind.rotation;
    t.keys = {key(0.5f, s.bones[3].bind.translation, b * rot(1, 0, 0, 40)),
              key(1.0f, s.bones[3].bind.translation, b * rot(0.3f, 1, 0, -70)),
              key(1.5f, s.bones[3].bind.translation, b * rot(0, 0, 1, 25))};
    wave.tracks.push_back(t);
  }
  {
    Track t;
    t.bone = "l_elbow";
    t.keys = {key(0.0f, s.bones[4].bind.translation, rot(0, 0, 1, 0)),
              key(2.0f, s.bones[4].bind.translation, rot(0, 0, 1, 120))};
    wave.tracks.push_back(t);
  }
  {
    Track t;  // the root translates (R3.7) and turns
    t.bone = "humanoid_root";
    const glm::vec3 p = s.bones[0].bind.translation;
    const glm::quat b = s.bones[0].bind.rotation;
    t.keys = {key(0.0f, p, b), key(0.8f, p + glm::vec3(0.1f, -0.05f, 0.3f), rot(0, 1, 0, 40) * b),
              key(2.0f, p + glm::vec3(0.2f, 0.0f, 0.6f), rot(0, 1, 0, 80) * b)};
    wave.tracks.push_back(t);
  }
  clips.push_back(wave);

  Clip spin;
  spin.name = "spin";
  spin.length = 1.0f;
  {
    Track t;  // 0 -> 170 -> 340 degrees: each step below 180, played the short way
    t.bone = "vl5";
    const glm::quat b = s.bones[2].bind.rotation;
    t.keys = {key(0.0f, s.bones[2].bind.translation, b), key(0.5f, s.bones[2].bind.translation, b * rot(0, 1, 0, 170)),
              key(1.0f, s.bones[2].bind.translation, b * rot(0, 1, 0, 340))};
    spin.tracks.push_back(t);
  }
  {
    Track t;
    t.bone = "r_shoulder";
    const glm::quat b = s.bones[1].bind.rotation;
    t.keys = {key(0.25f, s.bones[1].bind.translation, b * rot(1, 0, 0, -60)),
              key(0.75f, s.bones[1].bind.translation, b * rot(1, 0, 0, 30))};
    spin.tracks.push_back(t);
  }
  clips.push_back(spin);
  return clips;
}

Mesh testMesh() {
  const Skeleton s = testSkeleton();
  const std::vector<Transform> bind = s.bindModel();
  Mesh m;
  m.skeletonLink = "model.skeleton";
  SubMesh arm;
  arm.material = "test/skin";
  // a strip of quads along the left arm, from the shoulder to beyond the wrist
  const glm::vec3 a = bind[3].translation, w = bind[5].translation + (bind[5].translation - bind[4].translation) * 0.5f;
  const glm::vec3 side = glm::normalize(glm::cross(w - a, glm::vec3(0, 0, 1))) * 0.04f;
  const int rows = 7;
  for (int r = 0; r < rows; ++r) {
    const float f = float(r) / float(rows - 1);
    const glm::vec3 c = glm::mix(a, w, f);
    for (int k = 0; k < 2; ++k) {
      arm.geometry.positions.push_back(c + (k ? side : -side) + glm::vec3(0, 0, 0.03f * float(k)));
      arm.geometry.normals.push_back(glm::normalize(glm::vec3(0, k ? 0.2f : -0.2f, 1)));
    }
  }
  arm.geometry.uvs.resize(2);
  arm.geometry.colours.clear();
  for (size_t v = 0; v < arm.geometry.positions.size(); ++v) {
    arm.geometry.uvs[0].emplace_back(float(v % 2), float(v / 2) / float(rows - 1));
    arm.geometry.uvs[1].emplace_back(0.5f * float(v % 2), 0.25f);
    arm.geometry.colours.emplace_back(0.8f, 0.6f, 0.5f, 1.0f);
  }
  for (int r = 0; r + 1 < rows; ++r) {
    const uint32_t i = uint32_t(2 * r);
    arm.indices.insert(arm.indices.end(), {i, i + 1, i + 3, i, i + 3, i + 2});
  }
  for (uint32_t v = 0; v < arm.geometry.positions.size(); ++v) {
    const float f = float(v / 2) / float(rows - 1);
    if (v == 6) {
      // six influences: OGRE keeps the 4 strongest and renormalises
      const float ws[6] = {0.30f, 0.25f, 0.20f, 0.12f, 0.08f, 0.05f};
      const uint16_t bs[6] = {3, 4, 2, 5, 0, 1};
      for (int i = 0; i < 6; ++i) arm.assignments.push_back({v, bs[i], ws[i]});
    } else if (f < 0.5f) {
      arm.assignments.push_back({v, 3, 1.0f - f});
      arm.assignments.push_back({v, 4, f});
    } else {
      arm.assignments.push_back({v, 4, 1.5f - f});
      arm.assignments.push_back({v, 5, f - 0.5f});
    }
  }
  m.submeshes.push_back(arm);

  SubMesh body;  // a rigid triangle on the right shoulder
  body.material = "test/cloth";
  body.geometry.positions = {bind[1].translation + glm::vec3(0, 0, 0), bind[1].translation + glm::vec3(-0.2f, 0, 0),
                             bind[1].translation + glm::vec3(-0.1f, -0.3f, 0.05f)};
  body.geometry.normals = {glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1)};
  body.indices = {0, 2, 1};
  for (uint32_t v = 0; v < 3; ++v) body.assignments.push_back({v, 1, 1.0f});
  m.submeshes.push_back(body);
  return m;
}

}  // namespace hanim::test
