// Skeletons and clips for the blending benchmarks (header-only): H-Anim skeletons from
// core/hanim_tables.h with the default joint centres as bind offsets, and clips that animate every
// joint.
#pragma once

#include "core/clip.h"
#include "core/hanim_tables.h"
#include "core/quaternion.h"
#include "core/skeleton.h"

#include <cmath>
#include <string>

namespace hanim::bench {

/// The joints of H-Anim level of articulation `loa` (LOA 2: 71, LOA 4: 146).
inline Skeleton loaSkeleton(int loa) {
  Skeleton s;
  const auto joints = jointsAtLoa(loa);
  for (const JointInfo* j : joints) {
    Bone b;
    b.name = j->name;
    s.bones.push_back(b);
  }
  for (size_t i = 0; i < joints.size(); ++i) {
    const std::string parent = expectedParent(joints[i]->name, loa).value_or("");
    s.bones[i].parent = parent.empty() ? -1 : s.find(parent);
    const int p = s.bones[i].parent;
    glm::dvec3 off(0.0, 0.05, 0.0);
    if (p >= 0 && joints[i]->defaultCenter.present && joints[size_t(p)]->defaultCenter.present)
      off = joints[i]->defaultCenter.value - joints[size_t(p)]->defaultCenter.value;
    s.bones[i].bind.translation = glm::vec3(off);
  }
  return s;
}

/// Every bone turns about its own axis with a phase; the root also translates. `keys` + 1 keys
/// over `seconds` (default 31 keys over 1 s).
inline Clip animatedClip(const Skeleton& s, const std::string& name, double phase, float seconds = 1.0f,
                         int keys = 30) {
  Clip c;
  c.name = name;
  c.length = seconds;
  for (size_t b = 0; b < s.bones.size(); ++b) {
    Track t;
    t.bone = s.bones[b].name;
    const glm::vec3 axis = glm::normalize(glm::vec3(std::sin(b * 1.3 + phase), std::cos(b * 0.7), 0.5f));
    for (int k = 0; k <= keys; ++k) {
      Key key;
      key.time = seconds * float(k) / float(keys);
      key.pose.translation = s.bones[b].bind.translation;
      if (b == 0) key.pose.translation.z += 0.6f * float(k) / float(keys);
      key.pose.rotation = quatFromAxisAngle(axis, float(0.6 * std::sin(phase + k * 0.2 + b)));
      t.keys.push_back(key);
    }
    c.tracks.push_back(t);
  }
  return c;
}

}  // namespace hanim::bench
