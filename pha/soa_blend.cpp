#include "pha/soa_blend.h"

#include "core/quaternion.h"
#include "pha/simd.h"

namespace hanim::pha {

namespace {

using namespace simd;

// Four transforms in registers.
struct Lanes {
  F4 tx, ty, tz, qx, qy, qz, qw, sx, sy, sz;
};

inline Lanes loadLanes(const SoaTransform& s) {
  return {load(s.tx), load(s.ty), load(s.tz), load(s.qx), load(s.qy),
          load(s.qz), load(s.qw), load(s.sx), load(s.sy), load(s.sz)};
}

inline void storeLanes(SoaTransform& s, const Lanes& v) {
  store(s.tx, v.tx);
  store(s.ty, v.ty);
  store(s.tz, v.tz);
  store(s.qx, v.qx);
  store(s.qy, v.qy);
  store(s.qz, v.qz);
  store(s.qw, v.qw);
  store(s.sx, v.sx);
  store(s.sy, v.sy);
  store(s.sz, v.sz);
}

// The first half of NLERP blending: translation and scale a + (b - a) w (final); the rotation
// a + (b' - a) w with b' = b negated where glm::dot(a, b) < 0, not yet normalised, and its squared
// length as glm::length sums it.
inline Lanes lerpHalf(const Lanes& a, const Lanes& b, F4 w, F4& length2) {
  Lanes o;
  o.tx = a.tx + (b.tx - a.tx) * w;
  o.ty = a.ty + (b.ty - a.ty) * w;
  o.tz = a.tz + (b.tz - a.tz) * w;
  o.sx = a.sx + (b.sx - a.sx) * w;
  o.sy = a.sy + (b.sy - a.sy) * w;
  o.sz = a.sz + (b.sz - a.sz) * w;
  const F4 dot = (a.qw * b.qw + a.qx * b.qx) + (a.qy * b.qy + a.qz * b.qz);
  const F4 flip = less(dot, splat(0.0f)) & signBit();
  o.qw = a.qw + ((b.qw ^ flip) - a.qw) * w;
  o.qx = a.qx + ((b.qx ^ flip) - a.qx) * w;
  o.qy = a.qy + ((b.qy ^ flip) - a.qy) * w;
  o.qz = a.qz + ((b.qz ^ flip) - a.qz) * w;
  length2 = (o.qw * o.qw + o.qx * o.qx) + (o.qy * o.qy + o.qz * o.qz);
  return o;
}

// The second half: glm::normalize (q * (1 / sqrt(length2)); the identity for a zero length).
inline void normalizeHalf(F4& qx, F4& qy, F4& qz, F4& qw, F4 length2) {
  const F4 zero = splat(0.0f);
  const F4 len = simd::sqrt(length2);
  const F4 inv = splat(1.0f) / len;
  const F4 degenerate = lessEqual(len, zero);
  qx = select(degenerate, zero, qx * inv);
  qy = select(degenerate, zero, qy * inv);
  qz = select(degenerate, zero, qz * inv);
  qw = select(degenerate, splat(1.0f), qw * inv);
}

// blendInto() on four lanes: translation and scale a + (b - a) w; rotation nlerp(a, b, w) as
// core computes it (b negated when glm::dot(a, b) < 0, then glm::normalize), or slerp per lane.
inline Lanes blend(const Lanes& a, const Lanes& b, float weight, RotationInterpolation r) {
  const F4 w = splat(weight);
  Lanes o;
  o.tx = a.tx + (b.tx - a.tx) * w;
  o.ty = a.ty + (b.ty - a.ty) * w;
  o.tz = a.tz + (b.tz - a.tz) * w;
  o.sx = a.sx + (b.sx - a.sx) * w;
  o.sy = a.sy + (b.sy - a.sy) * w;
  o.sz = a.sz + (b.sz - a.sz) * w;
  if (r == RotationInterpolation::Slerp) {
    alignas(16) float q[4][4];  // x, y, z, w rows
    for (int l = 0; l < 4; ++l) {
      const glm::quat s = slerp(glm::quat(lane(a.qw, l), lane(a.qx, l), lane(a.qy, l), lane(a.qz, l)),
                                glm::quat(lane(b.qw, l), lane(b.qx, l), lane(b.qy, l), lane(b.qz, l)), weight);
      q[0][l] = s.x;
      q[1][l] = s.y;
      q[2][l] = s.z;
      q[3][l] = s.w;
    }
    o.qx = load(q[0]);
    o.qy = load(q[1]);
    o.qz = load(q[2]);
    o.qw = load(q[3]);
    return o;
  }
  F4 length2;
  o = lerpHalf(a, b, w, length2);
  normalizeHalf(o.qx, o.qy, o.qz, o.qw, length2);
  return o;
}

inline Lanes selectLanes(F4 m, const Lanes& a, const Lanes& b) {
  return {select(m, a.tx, b.tx), select(m, a.ty, b.ty), select(m, a.tz, b.tz), select(m, a.qx, b.qx),
          select(m, a.qy, b.qy), select(m, a.qz, b.qz), select(m, a.qw, b.qw), select(m, a.sx, b.sx),
          select(m, a.sy, b.sy), select(m, a.sz, b.sz)};
}

}  // namespace

void blendGroup(SoaTransform& a, const SoaTransform& b, float w, int lanes, RotationInterpolation r) {
  if (!lanes) return;
  const Lanes va = loadLanes(a);
  const Lanes o = blend(va, loadLanes(b), w, r);
  storeLanes(a, lanes == 15 ? o : selectLanes(laneMask(lanes), o, va));
}

void blendTransitionGroup(SoaTransform& a, const SoaTransform& from, const SoaTransform& to, float param, float w,
                          int lanes, RotationInterpolation r) {
  if (!lanes) return;
  const Lanes va = loadLanes(a);
  const Lanes x = blend(loadLanes(from), loadLanes(to), param, r);
  const Lanes o = blend(va, x, w, r);
  storeLanes(a, lanes == 15 ? o : selectLanes(laneMask(lanes), o, va));
}

void blendTransition(SoaPose& pose, const uint32_t* groups, const int* lanes, const SoaTransform* from,
                     const SoaTransform* to, size_t count, float param, float w, RotationInterpolation r,
                     BlendScratch& scratch) {
  if (r == RotationInterpolation::Slerp) {
    for (size_t k = 0; k < count; ++k) blendTransitionGroup(pose[groups[k]], from[k], to[k], param, w, lanes[k], r);
    return;
  }
  if (scratch.x.size() < count) {
    scratch.x.resize(count);
    scratch.lengths.resize(count);
  }
  SoaTransform* x = scratch.x.data();
  BlendScratch::Row* len = scratch.lengths.data();
  F4 l2;
  auto normalizeAll = [&] {
    for (size_t k = 0; k < count; ++k) {
      F4 qx = load(x[k].qx), qy = load(x[k].qy), qz = load(x[k].qz), qw = load(x[k].qw);
      normalizeHalf(qx, qy, qz, qw, load(len[k].v));
      store(x[k].qx, qx);
      store(x[k].qy, qy);
      store(x[k].qz, qz);
      store(x[k].qw, qw);
    }
  };
  // x = from blended towards to by param (TransitionSegment::sample)
  const F4 p = splat(param);
  for (size_t k = 0; k < count; ++k) {
    storeLanes(x[k], lerpHalf(loadLanes(from[k]), loadLanes(to[k]), p, l2));
    store(len[k].v, l2);
  }
  normalizeAll();
  // pose blended towards x by w (blendInto)
  const F4 wv = splat(w);
  for (size_t k = 0; k < count; ++k) {
    storeLanes(x[k], lerpHalf(loadLanes(pose[groups[k]]), loadLanes(x[k]), wv, l2));
    store(len[k].v, l2);
  }
  normalizeAll();
  for (size_t k = 0; k < count; ++k) copyLanes(pose[groups[k]], x[k], lanes[k]);
}

void copyLanes(SoaTransform& a, const SoaTransform& b, int lanes) {
  if (lanes == 15) {
    a = b;
    return;
  }
  if (lanes) storeLanes(a, selectLanes(laneMask(lanes), loadLanes(b), loadLanes(a)));
}

}  // namespace hanim::pha
