#include "pha/weight_function.h"

#include <cmath>

namespace hanim::pha {

namespace {
constexpr float kPi = 3.14159265358979323846f;

float clamp01(float x) {
  if (!(x > 0.0f)) return 0.0f;  // also NaN
  return x < 1.0f ? x : 1.0f;
}
}  // namespace

float risingWeight(WeightFunction f, float xIn) {
  const float x = clamp01(xIn);
  switch (f) {
    case WeightFunction::Linear:
      return x;
    case WeightFunction::Cosine:
      return 0.5f - 0.5f * std::cos(kPi * x);
    case WeightFunction::Circular:
      // D7.6: a quarter circle of radius 1/2 centred at (0, 1/2) then one centred at (1, 1/2).
      if (x <= 0.5f) return 0.5f - std::sqrt(std::fmax(0.0f, 0.25f - x * x));
      return 0.5f + std::sqrt(std::fmax(0.0f, 0.25f - (1.0f - x) * (1.0f - x)));
    case WeightFunction::Cubic:
      return x * x * (3.0f - 2.0f * x);
  }
  return x;
}

float peakWeight(WeightFunction f, float xIn) {
  const float x = clamp01(xIn);
  return x < 0.5f ? risingWeight(f, 2.0f * x) : risingWeight(f, 2.0f - 2.0f * x);
}

std::optional<WeightFunction> parseWeightFunction(std::string_view name) {
  if (name == "linear") return WeightFunction::Linear;
  if (name == "cosine") return WeightFunction::Cosine;
  if (name == "circular") return WeightFunction::Circular;
  if (name == "cubic") return WeightFunction::Cubic;
  return std::nullopt;
}

const char* weightFunctionName(WeightFunction f) {
  switch (f) {
    case WeightFunction::Linear:
      return "linear";
    case WeightFunction::Cosine:
      return "cosine";
    case WeightFunction::Circular:
      return "circular";
    case WeightFunction::Cubic:
      return "cubic";
  }
  return "cosine";
}

}  // namespace hanim::pha
