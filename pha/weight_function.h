// Transition weight functions (pha-spec R7.6, D7.6).
//
// A transition's progress `x` runs 0..1 over its window. Mode 1 uses the rising form (0 -> 1);
// mode 2 uses the peak form (0 -> 1 -> 0, the rising function mirrored about x = 1/2); mode 3
// eases the inserted transition with the rising form (see pha/blend_mode.h).
#pragma once

#include <optional>
#include <string_view>

namespace hanim::pha {

/// The shape of a transition's weight curve. Default (R7.6 Decision): Cosine.
enum class WeightFunction {
  Linear,    ///< f = x: constant slope, kinks at both ends
  Cosine,    ///< f = 1/2 - 1/2 cos(pi x): zero slope at both ends (default)
  Circular,  ///< two quarter-circle arcs, zero slope at both ends, vertical in the middle (D7.6)
  Cubic,     ///< smoothstep 3x^2 - 2x^3: zero slope at both ends, slope 1.5 in the middle
};

/// The rising weight f(x). `x` is clamped to [0, 1] (f(0) = 0, f(1) = 1 for every function);
/// NaN gives 0. The result is in [0, 1] and non-decreasing in x.
float risingWeight(WeightFunction f, float x);

/// The peak weight: f(2x) for x < 1/2, f(2 - 2x) otherwise (R7.6). `x` is clamped to [0, 1];
/// peak(0) = peak(1) = 0, peak(1/2) = 1.
float peakWeight(WeightFunction f, float x);

/// "linear", "cosine", "circular", "cubic" (the PHA `weight` attribute and `--weight` option
/// values, case-sensitive), or nullopt.
std::optional<WeightFunction> parseWeightFunction(std::string_view name);

/// The lower-case name parseWeightFunction() accepts.
const char* weightFunctionName(WeightFunction f);

}  // namespace hanim::pha
