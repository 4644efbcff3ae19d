#include "pha/pose.h"

#include "pha/simd.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>

namespace hanim::pha {

void blendPose(Pose& a, const Pose& b, float w, RotationInterpolation r, const std::vector<uint8_t>* mask) {
  const size_t n = a.size() < b.size() ? a.size() : b.size();
  for (size_t i = 0; i < n; ++i)
    if (!mask || (*mask)[i]) blendInto(a[i], b[i], w, r);
}

SkeletonLayout::SkeletonLayout(const Skeleton& skeleton) {
  const std::string problem = skeleton.validate();
  if (!problem.empty()) throw std::invalid_argument("invalid skeleton: " + problem);
  order_ = skeleton.order();
  const size_t n = skeleton.bones.size();
  parent_.resize(n);
  for (size_t i = 0; i < n; ++i) parent_[i] = skeleton.bones[i].parent;

  // The slots: a list schedule of four bones per group, longest chain below first.
  std::vector<std::vector<int>> children(n);
  for (size_t i = 0; i < n; ++i)
    if (parent_[i] >= 0) children[size_t(parent_[i])].push_back(int(i));
  std::vector<int> height(n, 1);
  for (auto it = order_.rbegin(); it != order_.rend(); ++it)
    if (parent_[size_t(*it)] >= 0)
      height[size_t(parent_[size_t(*it)])] = std::max(height[size_t(parent_[size_t(*it)])], height[size_t(*it)] + 1);
  std::vector<int> ready;
  for (size_t i = 0; i < n; ++i)
    if (parent_[i] < 0) ready.push_back(int(i));
  slotOfBone_.assign(n, -1);
  boneOfSlot_.clear();
  while (!ready.empty()) {
    std::stable_sort(ready.begin(), ready.end(), [&](int a, int b) {
      return height[size_t(a)] != height[size_t(b)] ? height[size_t(a)] > height[size_t(b)] : a < b;
    });
    const size_t take = std::min<size_t>(4, ready.size());
    std::vector<int> next(ready.begin() + long(take), ready.end());
    for (size_t l = 0; l < 4; ++l) {
      const int b = l < take ? ready[l] : -1;
      if (b >= 0) {
        slotOfBone_[size_t(b)] = int(boneOfSlot_.size());
        for (int c : children[size_t(b)]) next.push_back(c);
      }
      boneOfSlot_.push_back(b);
    }
    ready = std::move(next);
  }
  groupParents_.resize(boneOfSlot_.size() / 4);
  for (size_t g = 0; g < groupParents_.size(); ++g) {
    GroupParents& gp = groupParents_[g];
    gp.roots = 0;
    for (int l = 0; l < 4; ++l) {
      const int b = boneOfSlot_[g * 4 + size_t(l)];
      const int p = b >= 0 ? parent_[size_t(b)] : -1;
      if (p < 0) {
        gp.roots |= 1 << l;
        gp.offset[l] = 0;
        continue;
      }
      const size_t ps = size_t(slotOfBone_[size_t(p)]);
      gp.offset[l] = uint32_t((ps / 4) * SoaTransform::kComponents * 4 + ps % 4);
    }
  }
}

void SkeletonLayout::toSoa(const Transform* pose, SoaPose& out) const {
  out.assign(groupCount(), SoaTransform::identity());
  for (size_t s = 0; s < boneOfSlot_.size(); ++s)
    if (boneOfSlot_[s] >= 0) out[s / 4].set(int(s % 4), pose[boneOfSlot_[s]]);
}

// A Transform is ten floats in SoaTransform's component order (translation, quaternion x y z w,
// scale), so each lane is written with two 4-float stores and one 2-float store.
static_assert(sizeof(Transform) == 10 * sizeof(float) && offsetof(Transform, rotation) == 3 * sizeof(float) &&
                  offsetof(Transform, scale) == 7 * sizeof(float) && sizeof(glm::quat) == 4 * sizeof(float),
              "Transform is translation, rotation (x, y, z, w), scale, packed");

void SkeletonLayout::fromSoa(const SoaPose& pose, Transform* out) const {
  using namespace simd;
  for (size_t g = 0; g < pose.size(); ++g) {
    const SoaTransform& p = pose[g];
    F4 a0 = load(p.tx), a1 = load(p.ty), a2 = load(p.tz), a3 = load(p.qx);  // lane l: tx ty tz qx
    F4 b0 = load(p.qy), b1 = load(p.qz), b2 = load(p.qw), b3 = load(p.sx);  // lane l: qy qz qw sx
    F4 c0 = load(p.sy), c1 = load(p.sz), c2 = splat(0.0f), c3 = c2;         // lane l: sy sz
    transpose(a0, a1, a2, a3);
    transpose(b0, b1, b2, b3);
    transpose(c0, c1, c2, c3);
    const F4 a[4] = {a0, a1, a2, a3}, b[4] = {b0, b1, b2, b3}, c[4] = {c0, c1, c2, c3};
    for (int l = 0; l < 4; ++l) {
      const int bone = boneOfSlot_[g * 4 + size_t(l)];
      if (bone < 0) continue;
      float* f = reinterpret_cast<float*>(out + bone);
      storeUnaligned(f, a[l]);
      storeUnaligned(f + 4, b[l]);
      storeUnaligned2(f + 8, c[l]);
    }
  }
}

void SkeletonLayout::localToModel(const SoaPose& local, SoaPose& model) const {
  using namespace simd;
  if (groupParents_.empty()) return;      // an empty pose's data() may be null
  const float* M = model.data()->data();  // the groups are contiguous: group g at M + 40 g
  for (size_t g = 0; g < groupParents_.size(); ++g) {
    const GroupParents& gp = groupParents_[g];
    const SoaTransform& L = local[g];
    SoaTransform& out = model[g];
    if (gp.roots == 15) {
      out = L;
      continue;
    }
    // Parents lie in earlier groups (already written): gather the four lanes' parents.
    const float *p0 = M + gp.offset[0], *p1 = M + gp.offset[1], *p2 = M + gp.offset[2], *p3 = M + gp.offset[3];
    auto parent = [&](int c) { return set(p0[c * 4], p1[c * 4], p2[c * 4], p3[c * 4]); };
    const F4 ptx = parent(0), pty = parent(1), ptz = parent(2);
    const F4 pqx = parent(3), pqy = parent(4), pqz = parent(5), pqw = parent(6);
    const F4 psx = parent(7), psy = parent(8), psz = parent(9);
    const F4 lqx = load(L.qx), lqy = load(L.qy), lqz = load(L.qz), lqw = load(L.qw);
    // rotation = pR * R (glm's quaternion product, term by term)
    F4 qw = pqw * lqw - pqx * lqx - pqy * lqy - pqz * lqz;
    F4 qx = pqw * lqx + pqx * lqw + pqy * lqz - pqz * lqy;
    F4 qy = pqw * lqy + pqy * lqw + pqz * lqx - pqx * lqz;
    F4 qz = pqw * lqz + pqz * lqw + pqx * lqy - pqy * lqx;
    // scale = pS * S
    F4 sx = psx * load(L.sx), sy = psy * load(L.sy), sz = psz * load(L.sz);
    // translation = pR * (pS * T) + pT, the rotation as glm applies a quaternion to a vector:
    // uv = cross(q.xyz, v), uuv = cross(q.xyz, uv), v + ((uv * q.w) + uuv) * 2
    const F4 vx = psx * load(L.tx), vy = psy * load(L.ty), vz = psz * load(L.tz);
    const F4 uvx = pqy * vz - vy * pqz, uvy = pqz * vx - vz * pqx, uvz = pqx * vy - vx * pqy;
    const F4 uuvx = pqy * uvz - uvy * pqz, uuvy = pqz * uvx - uvz * pqx, uuvz = pqx * uvy - uvx * pqy;
    const F4 two = splat(2.0f);
    F4 tx = vx + ((uvx * pqw) + uuvx) * two + ptx;
    F4 ty = vy + ((uvy * pqw) + uuvy) * two + pty;
    F4 tz = vz + ((uvz * pqw) + uuvz) * two + ptz;
    if (gp.roots) {  // roots and padding keep their local transform
      const F4 m = laneMask(gp.roots);
      tx = select(m, load(L.tx), tx);
      ty = select(m, load(L.ty), ty);
      tz = select(m, load(L.tz), tz);
      qx = select(m, lqx, qx);
      qy = select(m, lqy, qy);
      qz = select(m, lqz, qz);
      qw = select(m, lqw, qw);
      sx = select(m, load(L.sx), sx);
      sy = select(m, load(L.sy), sy);
      sz = select(m, load(L.sz), sz);
    }
    store(out.tx, tx);
    store(out.ty, ty);
    store(out.tz, tz);
    store(out.qx, qx);
    store(out.qy, qy);
    store(out.qz, qz);
    store(out.qw, qw);
    store(out.sx, sx);
    store(out.sy, sy);
    store(out.sz, sz);
  }
}

void SkeletonLayout::localToModel(const Transform* local, Transform* model) const {
  for (int b : order_) {
    const int p = parent_[size_t(b)];
    model[b] = p < 0 ? local[b] : compose(model[p], local[b]);
  }
}

std::vector<uint8_t> SkeletonLayout::subtree(int bone) const {
  std::vector<uint8_t> in(parent_.size(), 0);
  if (bone < 0 || size_t(bone) >= parent_.size()) return in;
  in[size_t(bone)] = 1;
  for (int b : order_) {  // parents come first, so one pass marks every descendant
    const int p = parent_[size_t(b)];
    if (p >= 0 && in[size_t(p)]) in[size_t(b)] = 1;
  }
  return in;
}

}  // namespace hanim::pha
