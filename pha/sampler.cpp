#include "pha/sampler.h"

#include "core/quaternion.h"
#include "pha/simd.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace hanim::pha {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kQuantum = 32767.0f;  // a quantised component is round(q * 32767)

int16_t quantize(float c) { return int16_t(std::lround(std::clamp(c, -1.0f, 1.0f) * kQuantum)); }

}  // namespace

void SoaCursor::bind(const BoundClip* clip) {
  clip_ = clip;
  groups_.resize(clip ? clip->animatedGroups() : 0);
  interval_.assign(clip ? clip->trackCount() : 0, 0);
  for (Group& g : groups_)
    for (int l = 0; l < 4; ++l) {  // an empty range: every lane is fetched by the first sample
      g.lo[l] = kInf;
      g.hi[l] = -kInf;
    }
}

void SoaCursor::reserve(size_t groups, size_t tracks) {
  groups_.reserve(groups);
  interval_.reserve(tracks);
}

BoundClip::BoundClip(const Clip& clip, const Skeleton& skeleton, BindReport* report, RotationKeys keys)
    : BoundClip(clip, skeleton, SkeletonLayout(skeleton), report, keys) {}

BoundClip::BoundClip(const Clip& clip, const Skeleton& skeleton, const SkeletonLayout& layout, BindReport* report,
                     RotationKeys keys)
    : name_(clip.name), length_(clip.length), keys_(keys) {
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
    std::vector<Key> k = tr.keys;
    std::stable_sort(k.begin(), k.end(), [](const Key& a, const Key& b) { return a.time < b.time; });
    std::vector<glm::quat> q(k.size());
    for (size_t i = 0; i < k.size(); ++i) q[i] = glm::normalize(k[i].pose.rotation);
    const int flipped = makeHemisphereContinuous(q);  // R7.8, once on load
    if (report) report->flippedKeys += flipped;
    bool translates = false;
    for (const Key& key : k)
      translates |= key.pose.translation != k[0].pose.translation || key.pose.scale != k[0].pose.scale;
    boneToTrack_[size_t(bone)] = int(tracks_.size());
    tracks_.push_back({bone, layout.slotOf(bone), uint32_t(times_.size()), uint32_t(k.size()),
                       uint32_t(translations_.size()), translates, std::nextafter(k[0].time, kInf)});
    for (size_t i = 0; i < k.size(); ++i) {
      times_.push_back(k[i].time);
      if (keys_ == RotationKeys::Exact)
        rotations_.push_back(q[i]);
      else
        quantized_.push_back({quantize(q[i].x), quantize(q[i].y), quantize(q[i].z), quantize(q[i].w)});
      if (translates || i == 0) {
        translations_.push_back(k[i].pose.translation);
        scales_.push_back(k[i].pose.scale);
      }
    }
  }
  // The SoA side: the bind pose with every constant translation and scale in place, and the
  // groups of four slots that have a track.
  const std::vector<Transform> bind = skeleton.bindLocal();
  layout.toSoa(bind.data(), base_);
  for (size_t j = 0; j < tracks_.size(); ++j) {
    const TrackRange& tr = tracks_[j];
    if (tr.translates) {
      translating_.push_back(uint32_t(j));
      continue;
    }
    Transform t = base_[size_t(tr.slot) / 4].get(tr.slot % 4);
    t.translation = translations_[tr.tsFirst];
    t.scale = scales_[tr.tsFirst];
    base_[size_t(tr.slot) / 4].set(tr.slot % 4, t);
  }
  for (size_t g = 0; g < layout.groupCount(); ++g) {
    AnimatedGroup a{uint32_t(g), {-1, -1, -1, -1}, 0};
    for (int l = 0; l < 4; ++l) {
      const int b = layout.boneAt(g * 4 + size_t(l));
      if (b >= 0 && boneToTrack_[size_t(b)] >= 0) {
        a.track[l] = boneToTrack_[size_t(b)];
        a.tracked |= 1 << l;
      }
    }
    if (a.tracked) active_.push_back(a);
  }
}

glm::quat BoundClip::rawRotation(size_t i) const {
  if (keys_ == RotationKeys::Exact) return rotations_[i];
  const QuantizedKey& k = quantized_[i];
  const float s = 1.0f / kQuantum;
  return glm::quat(float(k.w) * s, float(k.x) * s, float(k.y) * s, float(k.z) * s);
}

glm::quat BoundClip::heldRotation(size_t i) const {
  return keys_ == RotationKeys::Exact ? rotations_[i] : glm::normalize(rawRotation(i));
}

Transform BoundClip::key(size_t track, size_t k) const {
  const TrackRange& tr = tracks_[track];
  Transform r;
  const size_t ts = tr.tsFirst + (tr.translates ? k : 0);
  r.translation = translations_[ts];
  r.rotation = heldRotation(tr.first + k);
  r.scale = scales_[ts];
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
  if (!tr.translates) {
    r.translation = translations_[tr.tsFirst];
    r.scale = scales_[tr.tsFirst];
  } else {
    const glm::vec3* p = translations_.data() + tr.tsFirst;
    if (interp.translation == TranslationInterpolation::Spline && tr.count > 2) {
      const glm::vec3 m0 = tangent(time, p, c, tr.count) * span;
      const glm::vec3 m1 = tangent(time, p, c + 1, tr.count) * span;
      const float u2 = u * u, u3 = u2 * u;
      r.translation =
          (2 * u3 - 3 * u2 + 1) * p[c] + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p[c + 1] + (u3 - u2) * m1;
    } else {
      r.translation = p[c] + (p[c + 1] - p[c]) * u;
    }
    const glm::vec3* s = scales_.data() + tr.tsFirst;
    r.scale = s[c] + (s[c + 1] - s[c]) * u;
  }
  // Keys are already sign-continuous (R7.8), but nlerp/slerp also take the short way themselves.
  r.rotation = interp.rotation == RotationInterpolation::Slerp ? slerp(rawRotation(i), rawRotation(i + 1), u)
                                                               : nlerp(rawRotation(i), rawRotation(i + 1), u);
  return r;
}

void BoundClip::referenceSample(float t, Interpolation interp, SampleCursor& cursor, Transform* pose) const {
  if (cursor.interval.size() != tracks_.size()) cursor = makeCursor();
  if (interp.rotation != RotationInterpolation::Nlerp) {
    for (size_t k = 0; k < tracks_.size(); ++k) pose[tracks_[k].bone] = sampleTrack(k, t, interp, &cursor.interval[k]);
    return;
  }
  const bool spline = interp.translation == TranslationInterpolation::Spline;
  // NLERP inlined: no Transform temporaries, one reciprocal square root.
  for (size_t k = 0; k < tracks_.size(); ++k) {
    const TrackRange& tr = tracks_[k];
    const float* time = times_.data() + tr.first;
    Transform& o = pose[tr.bone];
    uint32_t c = 0;
    if (tr.count == 1 || t <= time[0]) {
    } else if (t >= time[tr.count - 1]) {
      c = tr.count - 1;
    } else {
      c = findInterval(tr, t, &cursor.interval[k]);
      const size_t i = tr.first + c;
      const float span = time[c + 1] - time[c];
      const float u = span > 0.0f ? (t - time[c]) / span : 0.0f;
      if (tr.translates && spline) {
        const Transform x = sampleTrack(k, t, interp, &cursor.interval[k]);
        o.translation = x.translation;
        o.scale = x.scale;
      } else if (tr.translates) {
        const size_t ts = tr.tsFirst + c;
        o.translation = translations_[ts] + (translations_[ts + 1] - translations_[ts]) * u;
        o.scale = scales_[ts] + (scales_[ts + 1] - scales_[ts]) * u;
      } else {
        o.translation = translations_[tr.tsFirst];
        o.scale = scales_[tr.tsFirst];
      }
      const glm::quat a = rawRotation(i);
      glm::quat b = rawRotation(i + 1);
      if (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0.0f) b = -b;  // keys are continuous; cheap guard
      glm::quat q(a.w + (b.w - a.w) * u, a.x + (b.x - a.x) * u, a.y + (b.y - a.y) * u, a.z + (b.z - a.z) * u);
      const float inv = 1.0f / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
      o.rotation = glm::quat(q.w * inv, q.x * inv, q.y * inv, q.z * inv);
      continue;
    }
    o = key(k, c);
  }
}

// Fetches the key pairs of the lanes in `lanes` for clip time t. The ranges partition the time
// line exactly as sampleTrack() decides: t <= first key time holds the first key; after it and
// t >= last key time holds the last key; between, the interval with times[c] <= t < times[c+1].
void BoundClip::refill(const AnimatedGroup& g, SoaCursor::Group& cache, int lanes, float t, SoaCursor& cursor) const {
  const float held = simd::lane(simd::laneMask(15), 0);  // all bits set
  for (int l = 0; l < 4; ++l) {
    if (!(lanes >> l & 1)) continue;
    glm::quat a, b;
    if (g.track[l] < 0) {  // a slot the clip does not animate: the bind rotation, for ever
      cache.lo[l] = -kInf;
      cache.hi[l] = kInf;
      cache.t0[l] = 0.0f;
      cache.span[l] = 1.0f;
      cache.held[l] = held;
      const SoaTransform& bind = base_[g.group];
      a = b = glm::quat(bind.qw[l], bind.qx[l], bind.qy[l], bind.qz[l]);
    } else {
      const TrackRange& tr = tracks_[size_t(g.track[l])];
      const float* time = times_.data() + tr.first;
      const uint32_t last = tr.count - 1;
      if (tr.count == 1 || t <= time[0] || t >= time[last]) {
        const uint32_t k = tr.count == 1 || t <= time[0] ? 0 : last;
        cache.lo[l] = k == 0 ? -kInf : std::max(time[last], tr.afterFirst);
        cache.hi[l] = k == 0 && tr.count > 1 ? tr.afterFirst : kInf;
        cache.t0[l] = time[k];
        cache.span[l] = 1.0f;
        cache.held[l] = held;
        a = b = heldRotation(tr.first + k);
      } else {
        const uint32_t c = findInterval(tr, t, &cursor.interval_[size_t(g.track[l])]);
        cache.lo[l] = std::max(time[c], tr.afterFirst);
        cache.hi[l] = time[c + 1];
        cache.t0[l] = time[c];
        cache.span[l] = time[c + 1] - time[c];  // > 0: t lies in [times[c], times[c+1])
        cache.held[l] = 0.0f;
        a = rawRotation(tr.first + c);
        b = rawRotation(tr.first + c + 1);
        if (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0.0f) b = -b;  // R7.8, as referenceSample()
      }
    }
    cache.ax[l] = a.x;
    cache.ay[l] = a.y;
    cache.az[l] = a.z;
    cache.aw[l] = a.w;
    cache.bx[l] = b.x;
    cache.by[l] = b.y;
    cache.bz[l] = b.z;
    cache.bw[l] = b.w;
  }
}

void BoundClip::sample(float t, Interpolation interp, SoaCursor& cursor, SoaPose& pose) const {
  using namespace simd;
  if (base_.empty()) return;  // a default-constructed clip: nothing bound
  if (cursor.clip_ != this) cursor.bind(this);
  std::copy(base_.begin(), base_.end(), pose.begin());
  const F4 tv = splat(t);
  // First the lanes that left their key interval fetch their new keys, then every group is
  // interpolated: two passes, so that the second is a run of independent SIMD work.
  for (size_t k = 0; k < active_.size(); ++k) {
    SoaCursor::Group& c = cursor.groups_[k];
    const int valid = bits(lessEqual(load(c.lo), tv) & less(tv, load(c.hi)));
    if (valid != 15) refill(active_[k], c, ~valid & 15, t, cursor);
  }
  for (size_t k = 0; k < active_.size(); ++k) {
    const SoaCursor::Group& c = cursor.groups_[k];
    // NLERP in the order of referenceSample(): a + (b - a) u, then times 1 / sqrt(w² + x² + y² + z²)
    const F4 u = (tv - load(c.t0)) / load(c.span);
    const F4 ax = load(c.ax), ay = load(c.ay), az = load(c.az), aw = load(c.aw);
    const F4 qw = aw + (load(c.bw) - aw) * u;
    const F4 qx = ax + (load(c.bx) - ax) * u;
    const F4 qy = ay + (load(c.by) - ay) * u;
    const F4 qz = az + (load(c.bz) - az) * u;
    const F4 inv = splat(1.0f) / simd::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
    const F4 held = load(c.held);
    SoaTransform& out = pose[active_[k].group];
    store(out.qx, select(held, ax, qx * inv));
    store(out.qy, select(held, ay, qy * inv));
    store(out.qz, select(held, az, qz * inv));
    store(out.qw, select(held, aw, qw * inv));
  }
  if (interp.rotation == RotationInterpolation::Slerp) {  // SLERP (R7.7) lane by lane, same key pairs
    for (size_t k = 0; k < active_.size(); ++k) {
      const SoaCursor::Group& c = cursor.groups_[k];
      SoaTransform& out = pose[active_[k].group];
      for (int l = 0; l < 4; ++l) {
        if (c.held[l] != 0.0f) continue;  // a NaN pattern when set
        const glm::quat q = slerp(glm::quat(c.aw[l], c.ax[l], c.ay[l], c.az[l]),
                                  glm::quat(c.bw[l], c.bx[l], c.by[l], c.bz[l]), (t - c.t0[l]) / c.span[l]);
        out.qx[l] = q.x;
        out.qy[l] = q.y;
        out.qz[l] = q.z;
        out.qw[l] = q.w;
      }
    }
  }
  for (uint32_t j : translating_) {  // the root (R3.7): translation and scale, one track at a time
    const TrackRange& tr = tracks_[j];
    const Transform x = sampleTrack(j, t, interp, &cursor.interval_[j]);
    SoaTransform& out = pose[size_t(tr.slot) / 4];
    const int l = tr.slot % 4;
    out.tx[l] = x.translation.x;
    out.ty[l] = x.translation.y;
    out.tz[l] = x.translation.z;
    out.sx[l] = x.scale.x;
    out.sy[l] = x.scale.y;
    out.sz[l] = x.scale.z;
  }
}

}  // namespace hanim::pha
