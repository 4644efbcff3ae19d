#include "pha/blend_mode.h"

#include <algorithm>

namespace hanim::pha {

BlendWeights blendWeights(BlendMode mode, WeightFunction f, float xIn) {
  const float x = std::clamp(xIn, 0.0f, 1.0f);
  BlendWeights w;
  switch (mode) {
    case BlendMode::EndOfFirst:
      w.base = BlendBase::First;
      w.transition = risingWeight(f, x);
      w.param = x;
      break;
    case BlendMode::AcrossJoint:
      // D7.5: first half blends the first segment with the transition, second half the transition
      // with the second segment; at x = 1/2 (the joint) only the transition's midpoint shows.
      w.base = x < 0.5f ? BlendBase::First : BlendBase::Second;
      w.transition = peakWeight(f, x);
      w.param = x;
      break;
    case BlendMode::Insertion:
      w.base = BlendBase::None;
      w.transition = 1.0f;
      w.param = risingWeight(f, x);
      break;
  }
  return w;
}

double windowStartFraction(BlendMode mode) {
  switch (mode) {
    case BlendMode::EndOfFirst:
      return -1.0;
    case BlendMode::AcrossJoint:
      return -0.5;
    case BlendMode::Insertion:
      return 0.0;
  }
  return -0.5;
}

double transitionLimit(BlendMode mode, double first, double second) {
  switch (mode) {
    case BlendMode::EndOfFirst:
      return first;
    case BlendMode::AcrossJoint:
      return std::min(first, second);
    case BlendMode::Insertion:
      return 0.5 * (first + second);
  }
  return std::min(first, second);
}

std::vector<double> insertionLayout(const std::vector<double>& L, const std::vector<double>& T) {
  std::vector<double> out = L;
  for (size_t i = 0; i + 1 < L.size() && i < T.size(); ++i) {
    const double sum = L[i] + L[i + 1];
    if (!(sum > 0.0) || !(T[i] > 0.0)) continue;
    out[i] -= T[i] * L[i] / sum;
    out[i + 1] -= T[i] * L[i + 1] / sum;
  }
  for (double& v : out) v = std::max(v, 0.0);  // only rounding can push it below 0
  return out;
}

}  // namespace hanim::pha
