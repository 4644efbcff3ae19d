#include "pha/transition.h"

#include "core/quaternion.h"

#include <algorithm>

namespace hanim::pha {

std::vector<int> pairedBones(const BoundClip& first, const BoundClip& second, bool pairOnly) {
  std::vector<int> bones;
  const size_t n = std::max(first.boneCount(), second.boneCount());
  for (size_t b = 0; b < n; ++b) {
    const bool inA = first.trackOf(int(b)) >= 0, inB = second.trackOf(int(b)) >= 0;
    if (pairOnly ? (inA && inB) : (inA || inB)) bones.push_back(int(b));
  }
  return bones;
}

TransitionSegment TransitionSegment::between(const Pose& a, const Pose& b, std::vector<int> bones) {
  TransitionSegment s;
  s.bones = std::move(bones);
  s.from.reserve(s.bones.size());
  s.to.reserve(s.bones.size());
  for (int bone : s.bones) {
    Transform f = a[size_t(bone)], t = b[size_t(bone)];
    t.rotation = onHemisphereOf(f.rotation, t.rotation);  // R7.2: the turn between the keys is < 180 deg
    s.from.push_back(f);
    s.to.push_back(t);
  }
  return s;
}

void TransitionSegment::sample(float u, RotationInterpolation r, Transform* pose) const {
  for (size_t i = 0; i < bones.size(); ++i) {
    Transform v = from[i];
    blendInto(v, to[i], u, r);
    pose[bones[i]] = v;
  }
}

double trackSpeed(const BoundClip& clip, int bone, double rate, bool atEnd) {
  const int tr = clip.trackOf(bone);
  if (tr < 0 || !(rate > 0.0)) return 0.0;
  const size_t n = clip.keyCount(size_t(tr));
  if (n < 2) return 0.0;
  const size_t intervals = std::min<size_t>(3, n - 1);
  const size_t k0 = atEnd ? n - 1 - intervals : 0;
  double angle = 0.0, clipTime = 0.0;
  for (size_t k = k0; k < k0 + intervals; ++k) {
    angle +=
        angleBetween(glm::dquat(clip.key(size_t(tr), k).rotation), glm::dquat(clip.key(size_t(tr), k + 1).rotation));
    clipTime += double(clip.keyTime(size_t(tr), k + 1)) - double(clip.keyTime(size_t(tr), k));
  }
  const double playback = clipTime / rate;  // R6.3: clip time runs `rate` times faster
  return playback > 0.0 ? angle / playback : 0.0;
}

AutoLength automaticLength(const TransitionSegment& s, const BoundClip& first, double rateFirst,
                           const BoundClip& second, double rateSecond, const TransitionSettings& settings) {
  AutoLength r;
  if (s.bones.empty()) {
    r.belowMinGap = true;
    return r;
  }
  double gap = 0.0, vA = 0.0, vB = 0.0;
  for (size_t i = 0; i < s.bones.size(); ++i) {
    const double a = angleBetween(glm::dquat(s.from[i].rotation), glm::dquat(s.to[i].rotation));
    gap += a;
    r.maxGap = std::max(r.maxGap, a);
    vA += trackSpeed(first, s.bones[i], rateFirst, true);
    vB += trackSpeed(second, s.bones[i], rateSecond, false);
  }
  const double n = double(s.bones.size());
  r.meanGap = gap / n;
  r.speedFirst = vA / n;
  r.speedSecond = vB / n;
  if (r.meanGap < settings.minGap) {
    r.belowMinGap = true;
    return r;
  }
  double speed = 0.5 * (r.speedFirst + r.speedSecond);
  if (speed < settings.speedFloor) {
    speed = settings.speedFloor;
    r.floorUsed = true;
  }
  r.seconds = r.meanGap / speed;
  return r;
}

}  // namespace hanim::pha
