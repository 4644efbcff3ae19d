// The keys of an X3D clip (clip_keys.h).
#include "converters/x3d2ogre/clip_keys.h"

#include "core/quaternion.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace hanim::x3d {

namespace {

/// Value of a channel at time t; `occurrence` picks among keys sharing exactly that time (steps).
template <class T, class Lerp>
T sampleAt(const std::vector<double>& times, const std::vector<T>& values, double t, size_t occurrence, Lerp lerp) {
  auto lo = std::lower_bound(times.begin(), times.end(), t);
  auto hi = std::upper_bound(times.begin(), times.end(), t);
  if (lo != hi) return values[size_t(lo - times.begin()) + std::min(occurrence, size_t(hi - lo) - 1)];
  if (hi == times.begin()) return values.front();
  if (hi == times.end()) return values.back();
  const size_t i = size_t(hi - times.begin());
  return lerp(values[i - 1], values[i], (t - times[i - 1]) / (times[i] - times[i - 1]));
}

glm::dquat rotAt(const std::vector<double>& ts, const std::vector<glm::dquat>& vs, double t, size_t occ) {
  return sampleAt(ts, vs, t, occ, [](const glm::dquat& a, const glm::dquat& b, double u) { return slerp(a, b, u); });
}
glm::dvec3 vecAt(const std::vector<double>& ts, const std::vector<glm::dvec3>& vs, double t, size_t occ) {
  return sampleAt(ts, vs, t, occ, [](const glm::dvec3& a, const glm::dvec3& b, double u) { return a + (b - a) * u; });
}

/// Merged key times: every time of every channel; a time appears as often as the channel that
/// repeats it most (a step), so steps survive the merge.
std::vector<double> mergeTimes(const std::vector<const std::vector<double>*>& channels) {
  std::map<double, size_t> count;
  for (const auto* c : channels) {
    std::map<double, size_t> mine;
    for (double t : *c) ++mine[t];
    for (auto& [t, n] : mine) count[t] = std::max(count[t], n);
  }
  std::vector<double> out;
  for (auto& [t, n] : count) out.insert(out.end(), n, t);
  return out;
}

}  // namespace

JointClip buildClipKeys(const X3dClip& xc, const Humanoid& h, const BindPose& b, double maxRotationStep) {
  JointClip clip;
  clip.length = float(xc.length);
  const FieldTrack* humanoidTrack = nullptr;
  std::map<int, const FieldTrack*> byJoint;
  for (const FieldTrack& t : xc.tracks) {
    if (t.joint < 0)
      humanoidTrack = &t;
    else
      byJoint[t.joint] = &t;
  }
  for (size_t i = 0; i < h.joints.size(); ++i) {
    const HumanoidJoint& j = h.joints[i];
    const FieldTrack* ft = byJoint.count(int(i)) ? byJoint[int(i)] : nullptr;
    const bool root = j.parent < 0;
    const FieldTrack* ht = root ? humanoidTrack : nullptr;
    // Joints without animation get a track only when their default pose differs from the bind pose
    // (skinned humanoids), so that every clip plays the file's pose.
    if (!ft && !ht) {
      if (!differs(b.restLocal[i], b.bindLocal[i])) continue;
      JointTrack t;
      t.joint = int(i);
      t.keys = {Key{0.0f, toFloat(b.restLocal[i])}, Key{clip.length, toFloat(b.restLocal[i])}};
      clip.tracks.push_back(std::move(t));
      continue;
    }
    std::vector<const std::vector<double>*> channels;
    for (const FieldTrack* x : {ft, ht})
      if (x) {
        if (!x->rotationTimes.empty()) channels.push_back(&x->rotationTimes);
        if (!x->translationTimes.empty()) channels.push_back(&x->translationTimes);
        if (!x->scaleTimes.empty()) channels.push_back(&x->scaleTimes);
      }
    std::vector<double> times = mergeTimes(channels);
    if (times.empty()) continue;
    auto poseAt = [&](double t, size_t occ) {
      glm::dvec3 tr = j.pose.translation, sc = j.pose.scale;
      glm::dquat ro = b.restRotation[i];
      if (ft && !ft->rotationTimes.empty()) ro = rotAt(ft->rotationTimes, ft->rotations, t, occ);
      if (ft && !ft->translationTimes.empty()) tr = vecAt(ft->translationTimes, ft->translations, t, occ);
      if (ft && !ft->scaleTimes.empty()) sc = vecAt(ft->scaleTimes, ft->scales, t, occ);
      Trs local = boneLocal(b, i, tr, ro, sc, j.pose.center);
      if (root) {
        TransformFields hf = h.transform;
        if (ht && !ht->translationTimes.empty()) hf.translation = vecAt(ht->translationTimes, ht->translations, t, occ);
        if (ht && !ht->scaleTimes.empty()) hf.scale = vecAt(ht->scaleTimes, ht->scales, t, occ);
        Trs H = humanoidTrs(hf, h.node->place);
        if (ht && !ht->rotationTimes.empty()) {
          H.r = rotAt(ht->rotationTimes, ht->rotations, t, occ);
          H.t = hf.translation + hf.center - H.r * (hf.scale * hf.center);
        }
        H.s /= b.unitScale;  // baked into the translations (BindPose::unitScale)
        local = compose(H, local);
      }
      return local;
    };
    // Occurrence index per time (for steps), then densify long rotation steps.
    std::vector<std::pair<double, size_t>> keys;
    for (size_t k = 0; k < times.size(); ++k)
      keys.push_back({times[k], k > 0 && times[k] == times[k - 1] ? keys.back().second + 1 : 0});
    JointTrack track;
    track.joint = int(i);
    Trs prev{};
    for (size_t k = 0; k < keys.size(); ++k) {
      const Trs pose = poseAt(keys[k].first, keys[k].second);
      if (k > 0 && keys[k].first > keys[k - 1].first) {
        const double angle = angleBetween(prev.r, pose.r);
        const int steps = int(std::ceil(angle / maxRotationStep));
        for (int s = 1; s < steps; ++s) {
          const double t = keys[k - 1].first + (keys[k].first - keys[k - 1].first) * double(s) / double(steps);
          track.keys.push_back(Key{float(t), toFloat(poseAt(t, 0))});
        }
      }
      track.keys.push_back(Key{float(keys[k].first), toFloat(pose)});
      prev = pose;
    }
    // Float rounding of times must stay within [0, length] and sorted.
    for (Key& k : track.keys) k.time = std::clamp(k.time, 0.0f, clip.length);
    // X3D holds the first value before the first key and the last after the last one.
    if (track.keys.front().time > 0.0f) track.keys.insert(track.keys.begin(), Key{0.0f, toFloat(poseAt(0.0, 0))});
    if (track.keys.back().time < clip.length)
      track.keys.push_back(Key{clip.length, toFloat(poseAt(double(clip.length), keys.back().second))});
    clip.tracks.push_back(std::move(track));
  }
  return clip;
}

JointClip buildDefaultPose(const Humanoid& h, const BindPose& b) {
  JointClip clip;
  clip.length = kDefaultPoseLength;
  for (size_t i = 0; i < h.joints.size(); ++i)
    if (h.joints[i].parent < 0 || differs(b.restLocal[i], b.bindLocal[i]))
      clip.tracks.push_back({int(i), {Key{0.0f, toFloat(b.restLocal[i])}}});
  return clip;
}

}  // namespace hanim::x3d
