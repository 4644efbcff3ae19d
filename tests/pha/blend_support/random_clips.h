// Random skeletons and clips for the property tests of the SoA player (header-only): the shapes
// the sampler must handle — tracks whose keys do not start at 0, steps (equal key times, also
// three at once), keys stored on the other hemisphere (-q), single-key tracks, bones without a
// track, tracks that translate or scale and tracks that only rotate, keys given out of order.
#pragma once

#include "core/clip.h"
#include "core/quaternion.h"
#include "core/skeleton.h"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace hanim::blendtest {

/// Bit-exact float comparison helper: the largest absolute component difference of two transforms.
inline float maxDifference(const Transform& a, const Transform& b) {
  float d = 0.0f;
  for (int i = 0; i < 3; ++i) {
    d = std::max(d, std::abs(a.translation[i] - b.translation[i]));
    d = std::max(d, std::abs(a.scale[i] - b.scale[i]));
  }
  for (int i = 0; i < 4; ++i) d = std::max(d, std::abs(a.rotation[i] - b.rotation[i]));
  return d;
}

inline glm::quat randomRotation(std::mt19937& rng) {
  std::normal_distribution<float> n(0.0f, 1.0f);
  glm::quat q(n(rng), n(rng), n(rng), n(rng));
  return glm::normalize(q);
}

/// A random tree of `bones` bones (parents listed before or after their children), with bind
/// translations, and rotations and scales that are not all identity.
inline Skeleton randomSkeleton(std::mt19937& rng, size_t bones) {
  Skeleton s;
  std::uniform_real_distribution<float> off(-0.3f, 0.3f);
  // a random parent for each bone in a shuffled order, so that parents may come after children
  std::vector<int> perm(bones);
  for (size_t i = 0; i < bones; ++i) perm[i] = int(i);
  std::shuffle(perm.begin(), perm.end(), rng);
  s.bones.resize(bones);
  for (size_t k = 0; k < bones; ++k) {
    Bone& b = s.bones[size_t(perm[k])];
    b.name = "b" + std::to_string(perm[k]);
    // a chain now and then (deep hierarchies), else any earlier bone in the permutation
    if (k == 0 || (k > 1 && rng() % 9 == 0))
      b.parent = k == 0 ? -1 : perm[rng() % k];
    else
      b.parent = rng() % 4 == 0 ? perm[rng() % k] : perm[k - 1];
    b.bind.translation = glm::vec3(off(rng), off(rng), off(rng));
    if (rng() % 3 == 0) b.bind.rotation = randomRotation(rng);
    if (rng() % 5 == 0) b.bind.scale = glm::vec3(1.0f + off(rng), 1.0f + off(rng), 1.0f + off(rng));
  }
  return s;
}

/// A random clip on `s`. Most bones get a track of 1-9 keys starting anywhere in [-0.4, 1.2]
/// seconds (length 1.5); about a third of the gaps between keys are zero (steps); keys come in
/// shuffled order and about a quarter are negated. A few tracks translate and scale.
/// `maxTurnDeg`: the largest turn between consecutive keys (below 180 for the quantisation bound).
inline Clip randomClip(std::mt19937& rng, const Skeleton& s, const std::string& name, double maxTurnDeg = 170.0) {
  Clip c;
  c.name = name;
  c.length = 1.5f;
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (size_t b = 0; b < s.bones.size(); ++b) {
    if (rng() % 6 == 0) continue;  // no track
    Track t;
    t.bone = s.bones[b].name;
    const int n = rng() % 5 == 0 ? 1 : 2 + int(rng() % 8);
    float time = -0.4f + 1.6f * unit(rng);
    glm::quat q = randomRotation(rng);
    const bool translates = rng() % 5 == 0, scales = rng() % 7 == 0;
    for (int k = 0; k < n; ++k) {
      Key key;
      key.time = time;
      if (rng() % 3 != 0) time += 0.02f + 0.3f * unit(rng);  // else: a step (the next key at the same time)
      // the next rotation: a random turn of up to maxTurnDeg about a random axis
      const glm::quat turn =
          quatFromAxisAngle(glm::normalize(glm::vec3(unit(rng) - 0.5f, unit(rng) - 0.5f, unit(rng) - 0.5f) + 1e-3f),
                            float(maxTurnDeg * 3.14159265358979 / 180.0) * unit(rng));
      key.pose.rotation = rng() % 4 == 0 ? -q : q;
      q = glm::normalize(turn * q);
      key.pose.translation = s.bones[b].bind.translation;
      if (translates) key.pose.translation += glm::vec3(unit(rng), unit(rng), unit(rng)) - 0.5f;
      if (scales) key.pose.scale = glm::vec3(0.5f + unit(rng), 0.5f + unit(rng), 0.5f + unit(rng));
      t.keys.push_back(key);
    }
    // out of order on input (the binder sorts stably: equal times keep their order)
    if (rng() % 3 == 0) std::reverse(t.keys.begin(), t.keys.end());
    std::stable_sort(t.keys.begin(), t.keys.end(),
                     [](const Key& x, const Key& y) { return x.time < y.time; });  // the step order stays
    if (rng() % 4 == 0) std::rotate(t.keys.begin(), t.keys.begin() + long(t.keys.size() / 2), t.keys.end());
    c.tracks.push_back(t);
  }
  return c;
}

/// Times that visit every kind of place: forwards in 60 Hz steps past both ends, every key time
/// of `c` exactly, backwards, a loop (end -> start), random jumps.
inline std::vector<float> probeTimes(std::mt19937& rng, const Clip& c) {
  std::vector<float> t;
  for (int i = -40; i <= 130; ++i) t.push_back(float(i) / 60.0f);
  for (const Track& tr : c.tracks)
    for (const Key& k : tr.keys) t.push_back(k.time);
  for (int i = 130; i >= -40; i -= 7) t.push_back(float(i) / 60.0f);
  for (int loop = 0; loop < 3; ++loop)
    for (int i = 0; i <= 90; i += 3) t.push_back(float(i) / 60.0f);
  std::uniform_real_distribution<float> any(-0.6f, 2.2f);
  for (int i = 0; i < 200; ++i) t.push_back(any(rng));
  return t;
}

}  // namespace hanim::blendtest
