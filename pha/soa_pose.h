// Poses in structure-of-arrays form: four joints at a time, each component of the four in one
// 16-byte row, so that one SIMD operation (pha/simd.h) works on four joints. The player samples,
// blends and composes in this form (pha/sampler.h, pha/soa_blend.h, SkeletonLayout in
// pha/pose.h) and converts to one Transform per bone only at the end.
#pragma once

#include "core/transform.h"

#include <vector>

namespace hanim::pha {

/// Four joints' local or model transforms (the lanes 0..3 of a group of slots, SkeletonLayout).
/// Component c of lane l is data()[c * 4 + l], in the order of the members.
struct alignas(16) SoaTransform {
  float tx[4], ty[4], tz[4];         ///< translation
  float qx[4], qy[4], qz[4], qw[4];  ///< rotation (unit quaternion)
  float sx[4], sy[4], sz[4];         ///< scale

  static constexpr int kComponents = 10;
  float* data() { return tx; }
  const float* data() const { return tx; }

  Transform get(int lane) const {
    Transform t;
    t.translation = glm::vec3(tx[lane], ty[lane], tz[lane]);
    t.rotation = glm::quat(qw[lane], qx[lane], qy[lane], qz[lane]);
    t.scale = glm::vec3(sx[lane], sy[lane], sz[lane]);
    return t;
  }
  void set(int lane, const Transform& t) {
    tx[lane] = t.translation.x;
    ty[lane] = t.translation.y;
    tz[lane] = t.translation.z;
    qx[lane] = t.rotation.x;
    qy[lane] = t.rotation.y;
    qz[lane] = t.rotation.z;
    qw[lane] = t.rotation.w;
    sx[lane] = t.scale.x;
    sy[lane] = t.scale.y;
    sz[lane] = t.scale.z;
  }
  /// Four identity transforms.
  static SoaTransform identity() {
    SoaTransform s;
    for (int l = 0; l < 4; ++l) s.set(l, Transform{});
    return s;
  }
};

/// A whole pose: SkeletonLayout::groupCount() groups; slot s is lane s % 4 of group s / 4.
using SoaPose = std::vector<SoaTransform>;

}  // namespace hanim::pha
