// Time warps: the fraction a TimeSensor sends can pass through ScalarInterpolators before it
// reaches the interpolator that drives a joint (TimeSensor.fraction_changed -> ScalarInterpolator
// .set_fraction, value_changed -> OrientationInterpolator.set_fraction), a legal X3D event chain
// that browsers run: a stepped replay, an ease-in/out. The joint's value at TimeSensor fraction x
// is then I(Sn(...S1(x))). Every stage is piecewise linear in its input, so the composition is
// piecewise linear in x between the points where some stage's input crosses one of its keys;
// warpPoints() finds those points, and sampling the last interpolator there gives a channel that
// is exactly the composed function under linear (slerp) interpolation — a step stays a step.
//
// Interpolator semantics (X3D 19775-1 §19.2.2): before the first key the first value, after the
// last key the last value; two equal keys are a step, the later value holding from that key on.
#pragma once

#include <algorithm>
#include <vector>

namespace hanim::x3d {

/// An X3D interpolator's value for input u: `keys` non-decreasing (equal keys = a step), one value
/// per key, `lerp(a, b, t)` between neighbours; the first value before the first key, the last
/// after the last; at a step `late` picks the later value (the value from the key on). Empty
/// keys give T().
template <class T, class Lerp>
T interpolate(const std::vector<double>& keys, const std::vector<T>& values, double u, bool late, Lerp lerp) {
  if (keys.empty()) return T();
  if (u < keys.front() || (u == keys.front() && !late)) return values.front();
  if (u > keys.back() || (u == keys.back() && late)) return values.back();
  const auto lo = std::lower_bound(keys.begin(), keys.end(), u);
  const auto hi = std::upper_bound(keys.begin(), keys.end(), u);
  if (lo != hi) return late ? values[size_t(hi - keys.begin()) - 1] : values[size_t(lo - keys.begin())];
  const size_t i = size_t(hi - keys.begin());  // keys[i - 1] < u < keys[i]
  return lerp(values[i - 1], values[i], (u - keys[i - 1]) / (keys[i] - keys[i - 1]));
}

/// A ScalarInterpolator: keys (non-decreasing, equal keys = a step) and one value per key.
struct ScalarCurve {
  std::vector<double> keys;
  std::vector<double> values;
  /// The value for input u; at a step, `late` picks the later value (the value from the key on).
  double at(double u, bool late = true) const;
};

/// One point of a composed warp: TimeSensor fraction `x` (in [0, 1]) and the input `u` the last
/// interpolator receives there; `late` says which side of a step of the last interpolator's keys
/// u stands on when it equals such a key. Points are in x order; two points with one x are a
/// discontinuity (a step of a warp, or the last interpolator's step crossed).
struct WarpPoint {
  double x = 0;
  double u = 0;
  bool late = true;
};

/// The points of `warps` (applied in order to the TimeSensor fraction, x in [0, 1]) where the
/// composition with an interpolator of keys `lastKeys` (non-decreasing) changes slope or jumps:
/// x = 0, x = 1, every key of every warp stage crossed, and every crossing of `lastKeys`.
/// Exact duplicates are dropped. With no warps the points are 0, the keys strictly inside (0, 1)
/// and 1 (steps twice).
std::vector<WarpPoint> warpPoints(const std::vector<ScalarCurve>& warps, const std::vector<double>& lastKeys);

}  // namespace hanim::x3d
