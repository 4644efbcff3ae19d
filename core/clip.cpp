#include "core/clip.h"

#include "core/quaternion.h"
#include "core/skeleton.h"

#include <algorithm>
#include <stdexcept>

namespace hanim {

const Track* Clip::track(std::string_view bone) const {
  for (const Track& t : tracks)
    if (t.bone == bone) return &t;
  return nullptr;
}

Transform sampleTrack(const Track& track, float t, bool useSlerp) {
  const auto& k = track.keys;
  if (k.empty()) throw std::invalid_argument("track '" + track.bone + "' has no keys");
  if (t <= k.front().time) return k.front().pose;
  if (t >= k.back().time) return k.back().pose;
  // first key with time > t; the key before it has time <= t
  auto it = std::upper_bound(k.begin(), k.end(), t, [](float v, const Key& key) { return v < key.time; });
  const Key& b = *it;
  const Key& a = *(it - 1);
  const float span = b.time - a.time;
  const float u = span > 0.0f ? (t - a.time) / span : 0.0f;
  Transform r;
  r.translation = glm::mix(a.pose.translation, b.pose.translation, u);
  r.scale = glm::mix(a.pose.scale, b.pose.scale, u);
  r.rotation = useSlerp ? slerp(a.pose.rotation, b.pose.rotation, u) : nlerp(a.pose.rotation, b.pose.rotation, u);
  return r;
}

std::vector<Transform> samplePose(const Clip& clip, const Skeleton& skeleton, float t, bool useSlerp) {
  std::vector<Transform> pose = skeleton.bindLocal();
  for (const Track& tr : clip.tracks) {
    const int b = skeleton.find(tr.bone);
    if (b >= 0 && !tr.keys.empty()) pose[size_t(b)] = sampleTrack(tr, t, useSlerp);
  }
  return pose;
}

}  // namespace hanim
