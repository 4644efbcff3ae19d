#include "viewer/mannequin.h"

#include "core/quaternion.h"

#include <cmath>
#include <cstdio>

namespace hanim::viewer {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kDeg = kPi / 180.0f;

struct JointDef {
  const char* name;
  const char* parent;
  glm::vec3 centre;  // model space, default pose
};

// Joint centres of a 1.75 m figure (metres).
const JointDef kJoints[] = {
    {"humanoid_root", nullptr, {0.0f, 0.95f, 0.0f}},    {"sacroiliac", "humanoid_root", {0.0f, 0.95f, 0.0f}},
    {"l_hip", "sacroiliac", {0.1f, 0.9f, 0.0f}},        {"l_knee", "l_hip", {0.1f, 0.5f, 0.0f}},
    {"l_talocrural", "l_knee", {0.1f, 0.09f, 0.0f}},    {"r_hip", "sacroiliac", {-0.1f, 0.9f, 0.0f}},
    {"r_knee", "r_hip", {-0.1f, 0.5f, 0.0f}},           {"r_talocrural", "r_knee", {-0.1f, 0.09f, 0.0f}},
    {"vl5", "humanoid_root", {0.0f, 1.05f, 0.0f}},      {"skullbase", "vl5", {0.0f, 1.55f, 0.0f}},
    {"l_shoulder", "vl5", {0.21f, 1.42f, 0.0f}},        {"l_elbow", "l_shoulder", {0.23f, 1.13f, 0.0f}},
    {"l_radiocarpal", "l_elbow", {0.24f, 0.88f, 0.0f}}, {"r_shoulder", "vl5", {-0.21f, 1.42f, 0.0f}},
    {"r_elbow", "r_shoulder", {-0.23f, 1.13f, 0.0f}},   {"r_radiocarpal", "r_elbow", {-0.24f, 0.88f, 0.0f}},
};

struct CapsuleDef {
  const char* bone;
  glm::vec3 a, b;  // axis end points (cap centres)
  float radius;
  bool skin;    // skin material (else suit)
  float blend;  // metres from `a` over which the parent bone's weight fades 0.5 -> 0
};

const CapsuleDef kCapsules[] = {
    {"sacroiliac", {-0.11f, 0.93f, 0.0f}, {0.11f, 0.93f, 0.0f}, 0.1f, false, 0.0f},
    {"vl5", {0.0f, 1.02f, 0.0f}, {0.0f, 1.36f, 0.0f}, 0.14f, false, 0.08f},
    {"vl5", {-0.17f, 1.42f, 0.0f}, {0.17f, 1.42f, 0.0f}, 0.065f, false, 0.0f},
    {"skullbase", {0.0f, 1.5f, 0.0f}, {0.0f, 1.53f, 0.0f}, 0.04f, true, 0.0f},
    {"skullbase", {0.0f, 1.62f, 0.02f}, {0.0f, 1.66f, 0.02f}, 0.1f, true, 0.0f},
    {"l_shoulder", {0.21f, 1.42f, 0.0f}, {0.23f, 1.15f, 0.0f}, 0.048f, false, 0.06f},
    {"l_elbow", {0.23f, 1.13f, 0.0f}, {0.24f, 0.9f, 0.0f}, 0.04f, false, 0.05f},
    {"l_radiocarpal", {0.24f, 0.86f, 0.0f}, {0.245f, 0.76f, 0.01f}, 0.035f, true, 0.03f},
    {"r_shoulder", {-0.21f, 1.42f, 0.0f}, {-0.23f, 1.15f, 0.0f}, 0.048f, false, 0.06f},
    {"r_elbow", {-0.23f, 1.13f, 0.0f}, {-0.24f, 0.9f, 0.0f}, 0.04f, false, 0.05f},
    {"r_radiocarpal", {-0.24f, 0.86f, 0.0f}, {-0.245f, 0.76f, 0.01f}, 0.035f, true, 0.03f},
    {"l_hip", {0.1f, 0.9f, 0.0f}, {0.1f, 0.52f, 0.0f}, 0.075f, false, 0.08f},
    {"l_knee", {0.1f, 0.5f, 0.0f}, {0.1f, 0.12f, 0.0f}, 0.055f, false, 0.06f},
    {"l_talocrural", {0.1f, 0.045f, -0.03f}, {0.1f, 0.045f, 0.15f}, 0.045f, false, 0.0f},
    {"r_hip", {-0.1f, 0.9f, 0.0f}, {-0.1f, 0.52f, 0.0f}, 0.075f, false, 0.08f},
    {"r_knee", {-0.1f, 0.5f, 0.0f}, {-0.1f, 0.12f, 0.0f}, 0.055f, false, 0.06f},
    {"r_talocrural", {-0.1f, 0.045f, -0.03f}, {-0.1f, 0.045f, 0.15f}, 0.045f, false, 0.0f},
    {"l_knee", {0.1f, 0.5f, 0.0f}, {0.1f, 0.5f, 0.0f}, 0.06f, false, 0.0f},    // knee cap
    {"r_knee", {-0.1f, 0.5f, 0.0f}, {-0.1f, 0.5f, 0.0f}, 0.06f, false, 0.0f},  // knee cap
};

void addCapsule(const CapsuleDef& c, const MannequinDetail& d, uint16_t bone, int parentBone, SubMesh& sm) {
  Geometry& g = sm.geometry;
  const uint32_t base = uint32_t(g.positions.size());
  glm::vec3 axis = c.b - c.a;
  const float len = glm::length(axis);
  const glm::vec3 dir = len > 1e-6f ? axis / len : glm::vec3(0, 1, 0);
  // a right-handed frame (e1, e2, dir)
  const glm::vec3 helper = std::fabs(dir.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  const glm::vec3 e1 = glm::normalize(glm::cross(helper, dir));
  const glm::vec3 e2 = glm::cross(dir, e1);
  struct Ring {
    float along, radius, nAxial, nRadial;
  };
  std::vector<Ring> rings;
  // rings strictly between the south pole and the equator, the cylinder (both equators included),
  // then strictly between the equator and the north pole: 2 * capRings + bodyRings in all
  const float step = (kPi / 2) / float(d.capRings + 1);
  for (int i = 1; i <= d.capRings; ++i) {
    const float t = -kPi / 2 + float(i) * step;
    rings.push_back({c.radius * std::sin(t), c.radius * std::cos(t), std::sin(t), std::cos(t)});
  }
  for (int i = 0; i < d.bodyRings; ++i)
    rings.push_back({len * float(i) / float(d.bodyRings - 1), c.radius, 0.0f, 1.0f});
  for (int i = 1; i <= d.capRings; ++i) {
    const float t = float(i) * step;
    rings.push_back({len + c.radius * std::sin(t), c.radius * std::cos(t), std::sin(t), std::cos(t)});
  }
  auto weightOf = [&](float along, uint32_t v) {
    if (parentBone >= 0 && c.blend > 0.0f && along < c.blend) {
      const float s = std::max(along, 0.0f) / c.blend;
      const float wp = 0.5f * (1.0f - s * s * (3.0f - 2.0f * s));
      if (wp > 0.0f) {
        sm.assignments.push_back({v, uint16_t(parentBone), wp});
        sm.assignments.push_back({v, bone, 1.0f - wp});
        return;
      }
    }
    sm.assignments.push_back({v, bone, 1.0f});
  };
  // south pole, rings, north pole
  g.positions.push_back(c.a - dir * c.radius);
  g.normals.push_back(-dir);
  weightOf(-c.radius, base);
  for (const Ring& r : rings)
    for (int s = 0; s < d.sides; ++s) {
      const float al = 2.0f * kPi * float(s) / float(d.sides);
      const glm::vec3 radial = std::cos(al) * e1 + std::sin(al) * e2;
      const uint32_t v = uint32_t(g.positions.size());
      g.positions.push_back(c.a + dir * r.along + radial * r.radius);
      g.normals.push_back(glm::normalize(radial * r.nRadial + dir * r.nAxial));
      weightOf(r.along, v);
    }
  const uint32_t north = uint32_t(g.positions.size());
  g.positions.push_back(c.b + dir * c.radius);
  g.normals.push_back(dir);
  weightOf(len + c.radius, north);
  // triangles, counter-clockwise seen from outside (viewers.md §1: VTK's two-sided lighting)
  const uint32_t S = uint32_t(d.sides);
  auto at = [&](size_t ring, uint32_t s) { return base + 1 + uint32_t(ring) * S + (s % S); };
  for (uint32_t s = 0; s < S; ++s) sm.indices.insert(sm.indices.end(), {base, at(0, s + 1), at(0, s)});
  for (size_t r = 0; r + 1 < rings.size(); ++r)
    for (uint32_t s = 0; s < S; ++s)
      sm.indices.insert(sm.indices.end(),
                        {at(r, s), at(r, s + 1), at(r + 1, s + 1), at(r, s), at(r + 1, s + 1), at(r + 1, s)});
  const size_t last = rings.size() - 1;
  for (uint32_t s = 0; s < S; ++s) sm.indices.insert(sm.indices.end(), {north, at(last, s), at(last, s + 1)});
}

Key key(float t, const glm::vec3& p, const glm::quat& r) {
  Key k;
  k.time = t;
  k.pose.translation = p;
  k.pose.rotation = r;
  return k;
}

std::string colourLine(const char* what, glm::vec3 c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "      %s %.3f %.3f %.3f 1\n", what, c.x, c.y, c.z);
  return buf;
}

}  // namespace

Mannequin makeMannequin(const MannequinDetail& detailIn, glm::vec3 suit, glm::vec3 skin) {
  MannequinDetail d = detailIn;
  d.sides = std::max(d.sides, 3);
  d.capRings = std::max(d.capRings, 1);
  d.bodyRings = std::max(d.bodyRings, 2);
  Mannequin m;
  for (const JointDef& j : kJoints) {
    Bone b;
    b.name = j.name;
    b.parent = j.parent ? m.skeleton.find(j.parent) : -1;
    const glm::vec3 pc = j.parent ? kJoints[size_t(b.parent)].centre : glm::vec3(0.0f);
    b.bind.translation = j.centre - pc;  // R3.3: only the centre carries a value
    m.skeleton.bones.push_back(b);
  }
  SubMesh suitMesh, skinMesh;
  suitMesh.material = "mannequin/suit";
  skinMesh.material = "mannequin/skin";
  for (const CapsuleDef& c : kCapsules) {
    const int bone = m.skeleton.find(c.bone);
    addCapsule(c, d, uint16_t(bone), m.skeleton.bones[size_t(bone)].parent, c.skin ? skinMesh : suitMesh);
  }
  m.mesh.submeshes = {suitMesh, skinMesh};
  m.mesh.skeletonLink = "mannequin.skeleton";

  // The walk: one gait cycle in 1 s, left leg forward first. Rotations about +X (the figure's
  // left): a negative angle swings a hanging limb forward (+Z), a positive one backward.
  Clip walk;
  walk.name = "walk";
  walk.length = 1.0f;
  const int keys = 21;
  auto track = [&](const char* bone, auto angleDegAt) {
    Track t;
    t.bone = bone;
    const glm::vec3 p = m.skeleton.bones[size_t(m.skeleton.find(bone))].bind.translation;
    for (int k = 0; k < keys; ++k) {
      const float time = float(k) / float(keys - 1);
      t.keys.push_back(key(time, p, quatFromAxisAngle(glm::vec3(1, 0, 0), angleDegAt(time) * kDeg)));
    }
    walk.tracks.push_back(t);
  };
  const float w = 2.0f * kPi;
  // hip flexion 25 deg forward to 10 deg back; knee flexes up to ~60 deg in swing; arms +-20 deg
  track("l_hip", [&](float t) { return -(7.5f + 17.5f * std::sin(w * t)); });
  track("r_hip", [&](float t) { return -(7.5f - 17.5f * std::sin(w * t)); });
  // the knee flexes most early in the swing (just before the hip's forward peak at t = 0.25)
  auto knee = [](float x) {
    const float p = std::max(0.0f, std::sin(x + 1.2f));
    return 5.0f + 55.0f * p * p;
  };
  track("l_knee", [&](float t) { return knee(w * t); });
  track("r_knee", [&](float t) { return knee(w * t + kPi); });
  track("l_talocrural", [&](float t) { return 10.0f * std::sin(w * t + 1.0f); });
  track("r_talocrural", [&](float t) { return -10.0f * std::sin(w * t + 1.0f); });
  track("l_shoulder", [&](float t) { return 20.0f * std::sin(w * t); });
  track("r_shoulder", [&](float t) { return -20.0f * std::sin(w * t); });
  track("l_elbow", [&](float t) { return -(15.0f + 10.0f * std::sin(w * t)); });
  track("r_elbow", [&](float t) { return -(15.0f - 10.0f * std::sin(w * t)); });
  {
    Track t;  // the root bobs twice per cycle (R3.7: only the root translates)
    t.bone = "humanoid_root";
    const glm::vec3 p = m.skeleton.bones[0].bind.translation;
    for (int k = 0; k < keys; ++k) {
      const float time = float(k) / float(keys - 1);
      t.keys.push_back(
          key(time, p + glm::vec3(0.0f, 0.015f * std::cos(2.0f * w * time) - 0.015f, 0.0f), glm::quat(1, 0, 0, 0)));
    }
    walk.tracks.push_back(t);
  }
  m.clips.push_back(walk);

  m.materialScript =
      "// the viewer's built-in mannequin\nmaterial mannequin/suit\n{\n  technique\n  {\n    pass\n    {\n" +
      colourLine("ambient", suit * 0.5f) + colourLine("diffuse", suit) +
      "      specular 0.2 0.2 0.2 1 20\n    }\n  }\n}\n\nmaterial mannequin/skin\n{\n  technique\n  {\n    pass\n    "
      "{\n" +
      colourLine("ambient", skin * 0.5f) + colourLine("diffuse", skin) +
      "      specular 0.1 0.1 0.1 1 10\n    }\n  }\n}\n";
  return m;
}

}  // namespace hanim::viewer
