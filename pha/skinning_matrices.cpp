#include "pha/skinning_matrices.h"

#include "pha/simd.h"

namespace hanim::pha {

SkinningMatrices::SkinningMatrices(const SkeletonLayout& layout, const Skeleton& skeleton)
    : bones_(skeleton.bones.size()) {
  std::vector<Transform> bind = skeleton.bindModel();
  for (Transform& b : bind) b.rotation = glm::inverse(b.rotation);
  layout.toSoa(bind.data(), bind_);
  boneOfSlot_.resize(layout.groupCount() * 4);
  for (size_t s = 0; s < boneOfSlot_.size(); ++s) boneOfSlot_[s] = layout.boneAt(s);
}

void SkinningMatrices::write(const SoaPose& model, glm::mat4* out) const {
  using namespace simd;
  const F4 one = splat(1.0f), two = splat(2.0f), zero = splat(0.0f);
  for (size_t g = 0; g < bind_.size(); ++g) {
    const SoaTransform& p = model[g];
    const SoaTransform& b = bind_[g];
    // R = Rpose * Rbind^-1 (glm's quaternion product)
    const F4 pw = load(p.qw), px = load(p.qx), py = load(p.qy), pz = load(p.qz);
    const F4 iw = load(b.qw), ix = load(b.qx), iy = load(b.qy), iz = load(b.qz);
    const F4 w = pw * iw - px * ix - py * iy - pz * iz;
    const F4 x = pw * ix + px * iw + py * iz - pz * iy;
    const F4 y = pw * iy + py * iw + pz * ix - px * iz;
    const F4 z = pw * iz + pz * iw + px * iy - py * ix;
    // S = Spose / Sbind
    const F4 sx = load(p.sx) / load(b.sx), sy = load(p.sy) / load(b.sy), sz = load(p.sz) / load(b.sz);
    // glm::mat4_cast(R), then the columns scaled by S
    const F4 xx = x * x, yy = y * y, zz = z * z, xz = x * z, xy = x * y, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
    F4 c0x = (one - two * (yy + zz)) * sx, c0y = (two * (xy + wz)) * sx, c0z = (two * (xz - wy)) * sx;
    F4 c1x = (two * (xy - wz)) * sy, c1y = (one - two * (xx + zz)) * sy, c1z = (two * (yz + wx)) * sy;
    F4 c2x = (two * (xz + wy)) * sz, c2y = (two * (yz - wx)) * sz, c2z = (one - two * (xx + yy)) * sz;
    // translation: Ppose - M * (Pbind, 0), summed as glm's matrix-vector product
    const F4 bx = load(b.tx), by = load(b.ty), bz = load(b.tz);
    F4 tx = load(p.tx) - ((c0x * bx + c1x * by) + c2x * bz);
    F4 ty = load(p.ty) - ((c0y * bx + c1y * by) + c2y * bz);
    F4 tz = load(p.tz) - ((c0z * bx + c1z * by) + c2z * bz);
    // to one matrix per lane: each column's x, y, z, w rows transposed into four lanes' columns
    F4 c0w = zero, c1w = zero, c2w = zero, tw = one;
    transpose(c0x, c0y, c0z, c0w);
    transpose(c1x, c1y, c1z, c1w);
    transpose(c2x, c2y, c2z, c2w);
    transpose(tx, ty, tz, tw);
    const F4 col0[4] = {c0x, c0y, c0z, c0w}, col1[4] = {c1x, c1y, c1z, c1w}, col2[4] = {c2x, c2y, c2z, c2w},
             col3[4] = {tx, ty, tz, tw};
    for (int l = 0; l < 4; ++l) {
      const int bone = boneOfSlot_[g * 4 + size_t(l)];
      if (bone < 0) continue;
      float* m = &out[bone][0][0];
      storeUnaligned(m, col0[l]);
      storeUnaligned(m + 4, col1[l]);
      storeUnaligned(m + 8, col2[l]);
      storeUnaligned(m + 12, col3[l]);
    }
  }
}

}  // namespace hanim::pha
