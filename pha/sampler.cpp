#include "pha/sampler.h"

#include "core/quaternion.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hanim::pha {

BoundClip::BoundClip(const Clip& clip, const Skeleton& skeleton, BindReport* report)
    : name_(clip.name), length_(clip.length) {
  boneToTrack_.assign(skeleton.bones.size(), -1);
  for (const Track& tr : clip.tracks) {
    const int bone = skeleton.find(tr.bone);
    if (tr.keys.empty()) {
      if (report) report->emptyTracks.push_back(tr.bone);
      continue;
    }
    if (bone < 0 || boneToTrack_[size_t(bone)] >= 0) {
      if (report) report->unknownBones.push_back(tr.bone);
      continue;
    }
    std::vector<Key> keys = tr.keys;
    std::stable_sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.time < b.time; });
    std::vector<glm::quat> q(keys.size());
    for (size_t i = 0; i < keys.size(); ++i) q[i] = glm::normalize(keys[i].pose.rotation);
    const int flipped = makeHemisphereContinuous(q);  // R7.8, once on load
    if (report) report->flippedKeys += flipped;
    boneToTrack_[size_t(bone)] = int(tracks_.size());
    tracks_.push_back({bone, uint32_t(times_.size()), uint32_t(keys.size())});
    for (size_t i = 0; i < keys.size(); ++i) {
      times_.push_back(keys[i].time);
      translations_.push_back(keys[i].pose.translation);
      rotations_.push_back(q[i]);
      scales_.push_back(keys[i].pose.scale);
    }
  }
}

Transform BoundClip::key(size_t track, size_t k) const {
  const size_t i = tracks_[track].first + k;
  Transform r;
  r.translation = translations_[i];
  r.rotation = rotations_[i];
  r.scale = scales_[i];
  return r;
}

// Index (relative to the track) of the key starting the interval [k, k+1] that holds t, with
// times[k] <= t < times[k+1]; t is inside the key range (callers handle the ends).
uint32_t BoundClip::findInterval(const TrackRange& tr, float t, uint32_t* cursor) const {
  const float* k = times_.data() + tr.first;
  const uint32_t last = tr.count - 1;
  if (cursor) {
    uint32_t c = *cursor;
    // Forward playback moves at most a key or two per frame: try the cached interval and the next.
    for (int step = 0; step < 3 && c < last; ++step, ++c) {
      if (k[c] <= t && t < k[c + 1]) {
        *cursor = c;
        return c;
      }
      if (t < k[c]) break;  // went backwards: search
    }
  }
  const float* it = std::upper_bound(k, k + tr.count, t);  // first key with time > t
  uint32_t c = uint32_t(it - k);
  c = c == 0 ? 0 : c - 1;
  if (c >= last) c = last - 1;
  if (cursor) *cursor = c;
  return c;
}

namespace {

// Catmull-Rom (cardinal, tension 0) tangent at key i of a non-uniform sequence, in units per
// second: the central difference; the one-sided difference at the ends (two keys give a line).
inline glm::vec3 tangent(const float* time, const glm::vec3* p, uint32_t i, uint32_t count) {
  const uint32_t a = i == 0 ? 0 : i - 1;
  const uint32_t b = i + 1 < count ? i + 1 : count - 1;
  const float dt = time[b] - time[a];
  return dt > 0.0f ? (p[b] - p[a]) / dt : glm::vec3(0.0f);
}

}  // namespace

Transform BoundClip::sampleTrack(size_t trackIndex, float t, Interpolation interp, uint32_t* cursor) const {
  const TrackRange& tr = tracks_[trackIndex];
  const float* time = times_.data() + tr.first;
  const uint32_t last = tr.count - 1;
  Transform r;
  if (tr.count == 1 || t <= time[0]) return key(trackIndex, 0);
  if (t >= time[last]) return key(trackIndex, last);
  const uint32_t c = findInterval(tr, t, cursor);
  const uint32_t i = tr.first + c;
  const float span = time[c + 1] - time[c];
  const float u = span > 0.0f ? (t - time[c]) / span : 0.0f;
  if (interp.translation == TranslationInterpolation::Spline && tr.count > 2) {
    const glm::vec3* p = translations_.data() + tr.first;
    const glm::vec3 m0 = tangent(time, p, c, tr.count) * span;
    const glm::vec3 m1 = tangent(time, p, c + 1, tr.count) * span;
    const float u2 = u * u, u3 = u2 * u;
    r.translation =
        (2 * u3 - 3 * u2 + 1) * p[c] + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p[c + 1] + (u3 - u2) * m1;
  } else {
    r.translation = translations_[i] + (translations_[i + 1] - translations_[i]) * u;
  }
  r.scale = scales_[i] + (scales_[i + 1] - scales_[i]) * u;
  // Keys are already sign-continuous (R7.8), but nlerp/slerp also take the short way themselves.
  r.rotation = interp.rotation == RotationInterpolation::Slerp ? slerp(rotations_[i], rotations_[i + 1], u)
                                                               : nlerp(rotations_[i], rotations_[i + 1], u);
  return r;
}

void BoundClip::sample(float t, Interpolation interp, SampleCursor& cursor, Transform* pose) const {
  if (cursor.interval.size() != tracks_.size()) cursor = makeCursor();
  if (interp.rotation != RotationInterpolation::Nlerp || interp.translation != TranslationInterpolation::Linear) {
    for (size_t k = 0; k < tracks_.size(); ++k) pose[tracks_[k].bone] = sampleTrack(k, t, interp, &cursor.interval[k]);
    return;
  }
  // The default (NLERP, linear) inlined: no Transform temporaries, one reciprocal square root.
  for (size_t k = 0; k < tracks_.size(); ++k) {
    const TrackRange& tr = tracks_[k];
    const float* time = times_.data() + tr.first;
    Transform& o = pose[tr.bone];
    size_t i = tr.first;
    if (tr.count == 1 || t <= time[0]) {
    } else if (t >= time[tr.count - 1]) {
      i += tr.count - 1;
    } else {
      const uint32_t c = findInterval(tr, t, &cursor.interval[k]);
      i += c;
      const float span = time[c + 1] - time[c];
      const float u = span > 0.0f ? (t - time[c]) / span : 0.0f;
      o.translation = translations_[i] + (translations_[i + 1] - translations_[i]) * u;
      o.scale = scales_[i] + (scales_[i + 1] - scales_[i]) * u;
      const glm::quat& a = rotations_[i];
      glm::quat b = rotations_[i + 1];
      if (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0.0f) b = -b;  // keys are continuous; cheap guard
      glm::quat q(a.w + (b.w - a.w) * u, a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u, a.z + (b.z - a.z) * u);
      const float inv = 1.0f / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
      o.rotation = glm::quat(q.w * inv, q.x * inv, q.y * inv, q.z * inv);
      continue;
    }
    o.translation = translations_[i];
    o.rotation = rotations_[i];
    o.scale = scales_[i];
  }
}

}  // namespace hanim::pha
