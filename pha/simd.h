// Four floats at a time: the SIMD layer of the player's per-frame work (pha/soa_pose.h).
//
// SSE2 on x86-64, which every x86-64 CPU has, so the default build needs no -march option; plain
// C++ loops elsewhere (same results: every operation is one IEEE operation per lane, in the order
// the scalar code uses, and SSE2 has no fused multiply-add to change the rounding).
// Masks are lanes with all bits set (true) or clear (false), as SSE comparisons give them.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

// HANIM_PHA_PORTABLE_SIMD forces the plain C++ lanes (to test them on an x86-64 machine).
#if (defined(__SSE2__) || defined(_M_X64)) && !defined(HANIM_PHA_PORTABLE_SIMD)
#include <emmintrin.h>
#define HANIM_PHA_SSE2 1
#endif

namespace hanim::pha::simd {

#ifdef HANIM_PHA_SSE2

struct F4 {
  __m128 v;
};
inline F4 load(const float* p) { return {_mm_load_ps(p)}; }  ///< 16-byte aligned
inline void store(float* p, F4 a) { _mm_store_ps(p, a.v); }
inline F4 splat(float x) { return {_mm_set1_ps(x)}; }
/// Lanes 0..3 = a, b, c, d.
inline F4 set(float a, float b, float c, float d) { return {_mm_setr_ps(a, b, c, d)}; }
inline F4 operator+(F4 a, F4 b) { return {_mm_add_ps(a.v, b.v)}; }
inline F4 operator-(F4 a, F4 b) { return {_mm_sub_ps(a.v, b.v)}; }
inline F4 operator*(F4 a, F4 b) { return {_mm_mul_ps(a.v, b.v)}; }
inline F4 operator/(F4 a, F4 b) { return {_mm_div_ps(a.v, b.v)}; }
inline F4 sqrt(F4 a) { return {_mm_sqrt_ps(a.v)}; }
inline F4 less(F4 a, F4 b) { return {_mm_cmplt_ps(a.v, b.v)}; }
inline F4 lessEqual(F4 a, F4 b) { return {_mm_cmple_ps(a.v, b.v)}; }
inline F4 operator&(F4 a, F4 b) { return {_mm_and_ps(a.v, b.v)}; }
inline F4 operator|(F4 a, F4 b) { return {_mm_or_ps(a.v, b.v)}; }
inline F4 operator^(F4 a, F4 b) { return {_mm_xor_ps(a.v, b.v)}; }
/// mask ? a : b, per lane.
inline F4 select(F4 mask, F4 a, F4 b) { return {_mm_or_ps(_mm_and_ps(mask.v, a.v), _mm_andnot_ps(mask.v, b.v))}; }
/// Bit i = lane i of the mask.
inline int bits(F4 mask) { return _mm_movemask_ps(mask.v); }
/// The sign bit of every lane (xor with it negates).
inline F4 signBit() { return {_mm_castsi128_ps(_mm_set1_epi32(int(0x80000000u)))}; }
/// A mask from four flags.
inline F4 mask(bool a, bool b, bool c, bool d) {
  return {_mm_castsi128_ps(_mm_setr_epi32(a ? -1 : 0, b ? -1 : 0, c ? -1 : 0, d ? -1 : 0))};
}
/// Rows r0..r3 become columns: after it, r0 = (r0[0], r1[0], r2[0], r3[0]), ...
inline void transpose(F4& r0, F4& r1, F4& r2, F4& r3) { _MM_TRANSPOSE4_PS(r0.v, r1.v, r2.v, r3.v); }
/// Unaligned 4-float store.
inline void storeUnaligned(float* p, F4 a) { _mm_storeu_ps(p, a.v); }
/// Lanes 0 and 1 to p[0], p[1].
inline void storeUnaligned2(float* p, F4 a) { _mm_storel_pi(reinterpret_cast<__m64*>(p), a.v); }

#else

struct F4 {
  float v[4];
};
inline F4 load(const float* p) { return {{p[0], p[1], p[2], p[3]}}; }
inline void store(float* p, F4 a) { std::memcpy(p, a.v, sizeof a.v); }
inline F4 splat(float x) { return {{x, x, x, x}}; }
inline F4 set(float a, float b, float c, float d) { return {{a, b, c, d}}; }
#define HANIM_PHA_F4_OP(op)                                                            \
  inline F4 operator op(F4 a, F4 b) {                                                  \
    return {{a.v[0] op b.v[0], a.v[1] op b.v[1], a.v[2] op b.v[2], a.v[3] op b.v[3]}}; \
  }
HANIM_PHA_F4_OP(+)
HANIM_PHA_F4_OP(-)
HANIM_PHA_F4_OP(*)
HANIM_PHA_F4_OP(/)
#undef HANIM_PHA_F4_OP
namespace detail {
inline float fromBits(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
inline uint32_t toBits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
template <class Op>
inline F4 bitwise(F4 a, F4 b, Op op) {
  F4 r;
  for (int i = 0; i < 4; ++i) r.v[i] = fromBits(op(toBits(a.v[i]), toBits(b.v[i])));
  return r;
}
inline F4 compare(bool a, bool b, bool c, bool d) {
  return {{fromBits(a ? ~0u : 0u), fromBits(b ? ~0u : 0u), fromBits(c ? ~0u : 0u), fromBits(d ? ~0u : 0u)}};
}
}  // namespace detail
inline F4 sqrt(F4 a) { return {{std::sqrt(a.v[0]), std::sqrt(a.v[1]), std::sqrt(a.v[2]), std::sqrt(a.v[3])}}; }
inline F4 less(F4 a, F4 b) {
  return detail::compare(a.v[0] < b.v[0], a.v[1] < b.v[1], a.v[2] < b.v[2], a.v[3] < b.v[3]);
}
inline F4 lessEqual(F4 a, F4 b) {
  return detail::compare(a.v[0] <= b.v[0], a.v[1] <= b.v[1], a.v[2] <= b.v[2], a.v[3] <= b.v[3]);
}
inline F4 operator&(F4 a, F4 b) {
  return detail::bitwise(a, b, [](uint32_t x, uint32_t y) { return x & y; });
}
inline F4 operator|(F4 a, F4 b) {
  return detail::bitwise(a, b, [](uint32_t x, uint32_t y) { return x | y; });
}
inline F4 operator^(F4 a, F4 b) {
  return detail::bitwise(a, b, [](uint32_t x, uint32_t y) { return x ^ y; });
}
inline F4 select(F4 m, F4 a, F4 b) {
  return detail::bitwise(detail::bitwise(m, a, [](uint32_t x, uint32_t y) { return x & y; }),
                         detail::bitwise(m, b, [](uint32_t x, uint32_t y) { return ~x & y; }),
                         [](uint32_t x, uint32_t y) { return x | y; });
}
inline int bits(F4 m) {
  int r = 0;
  for (int i = 0; i < 4; ++i) r |= int(detail::toBits(m.v[i]) >> 31) << i;
  return r;
}
inline F4 signBit() {
  const float s = detail::fromBits(0x80000000u);
  return {{s, s, s, s}};
}
inline F4 mask(bool a, bool b, bool c, bool d) { return detail::compare(a, b, c, d); }
inline void transpose(F4& r0, F4& r1, F4& r2, F4& r3) {
  F4 c[4] = {r0, r1, r2, r3};
  for (int i = 0; i < 4; ++i) {
    r0.v[i] = c[i].v[0];
    r1.v[i] = c[i].v[1];
    r2.v[i] = c[i].v[2];
    r3.v[i] = c[i].v[3];
  }
}
inline void storeUnaligned(float* p, F4 a) { std::memcpy(p, a.v, sizeof a.v); }
inline void storeUnaligned2(float* p, F4 a) { std::memcpy(p, a.v, 2 * sizeof(float)); }

#endif

namespace detail {
alignas(16) inline constexpr uint32_t kLaneMasks[16][4] = {
    {0, 0, 0, 0},     {~0u, 0, 0, 0},     {0, ~0u, 0, 0},     {~0u, ~0u, 0, 0},    {0, 0, ~0u, 0},   {~0u, 0, ~0u, 0},
    {0, ~0u, ~0u, 0}, {~0u, ~0u, ~0u, 0}, {0, 0, 0, ~0u},     {~0u, 0, 0, ~0u},    {0, ~0u, 0, ~0u}, {~0u, ~0u, 0, ~0u},
    {0, 0, ~0u, ~0u}, {~0u, 0, ~0u, ~0u}, {0, ~0u, ~0u, ~0u}, {~0u, ~0u, ~0u, ~0u}};
}  // namespace detail

/// The mask whose lane i is set when bit i of `laneBits` is (0..15).
inline F4 laneMask(int laneBits) {
#ifdef HANIM_PHA_SSE2
  return {_mm_castsi128_ps(_mm_load_si128(reinterpret_cast<const __m128i*>(detail::kLaneMasks[laneBits & 15])))};
#else
  F4 r;
  std::memcpy(r.v, detail::kLaneMasks[laneBits & 15], sizeof r.v);
  return r;
#endif
}

/// Lane i of a (a copy through memory; for the few per-lane scalar steps).
inline float lane(F4 a, int i) {
  alignas(16) float f[4];
  store(f, a);
  return f[i];
}

}  // namespace hanim::pha::simd
