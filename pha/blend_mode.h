// Blend modes (pha-spec R7.4, R7.5, D7.5): where a transition's window lies relative to the joint
// between two segments, what weights the segments and the transition get inside it, and how long
// a transition may be.
#pragma once

#include "pha/weight_function.h"

#include <vector>

namespace hanim::pha {

/// Configuration `transition` (R7.4, R11.4). Values are the spec's numbers. Default AcrossJoint.
enum class BlendMode {
  EndOfFirst = 1,   ///< mode 1: window [J - T, J]; the second segment starts untouched
  AcrossJoint = 2,  ///< mode 2: window [J - T/2, J + T/2] (default)
  Insertion = 3,    ///< mode 3 (Extension): window [J', J' + T] inserted between the segments,
                    ///< which play faster to make room (see insertionLayout())
};

/// Which segment a transition is blended with at a given moment.
enum class BlendBase {
  First,   ///< the segment before the joint (mode 1; mode 2 first half)
  Second,  ///< the segment after the joint (mode 2 second half)
  None,    ///< the transition alone (mode 3)
};

/// The weights inside a transition window at progress x in [0, 1] (x = (t - begin) / T).
struct BlendWeights {
  BlendBase base = BlendBase::First;
  /// Weight of the transition segment against `base`, in [0, 1]: pose = blend(base, transition, w)
  /// (1 = only the transition). Mode 1: rising(x); mode 2: peak(x) (D7.5); mode 3: 1.
  float transition = 0.0f;
  /// Where the transition segment itself is sampled, in [0, 1] between its two keys (R7.2):
  /// x in modes 1 and 2 (the segment plays at constant pace and the weights shape the blend);
  /// rising(x) in mode 3, where nothing else eases the inserted segment (Decision).
  float param = 0.0f;
};

/// The weights for `mode` and weight function `f` at progress `x` (clamped to [0, 1]).
BlendWeights blendWeights(BlendMode mode, WeightFunction f, float x);

/// Offset of the window's start from the joint J, as a fraction of T: -1 (mode 1), -1/2 (mode 2),
/// 0 (mode 3, where J is the end of the compressed first segment).
double windowStartFraction(BlendMode mode);

/// R7.5: the longest transition allowed between segments of `first` and `second` seconds:
/// mode 1: first; mode 2: min(first, second) (which also keeps the two halves that meet inside a
/// segment from overlapping: T(i-1)/2 + T(i)/2 <= L(i)); mode 3 (Decision, the spec sets no
/// limit but time cannot be negative): (first + second) / 2, so each segment gives up at most half
/// its length to each neighbouring transition and never vanishes before its neighbours do.
double transitionLimit(BlendMode mode, double first, double second);

/// Mode 3 layout of one sequence: `seconds[i]` the segments' lengths (R6.3 layout), `transition[i]`
/// the length between segment i and i+1 (size seconds.size() - 1, each within transitionLimit).
/// Each transition takes its time from its two neighbours in proportion to their lengths:
/// segment i gives T(i-1) * L(i) / (L(i-1) + L(i)) + T(i) * L(i) / (L(i) + L(i+1)). The total length
/// is unchanged (R6.4). Returns the new lengths; starts follow as start(i+1) = start(i) + L'(i) + T(i).
std::vector<double> insertionLayout(const std::vector<double>& seconds, const std::vector<double>& transition);

}  // namespace hanim::pha
