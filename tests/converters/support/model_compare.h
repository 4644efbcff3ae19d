// Comparing two conversions number by number (the same humanoid read from two encodings): bones,
// bind poses, clips and their keys, submeshes, vertices, indices and weights.
#pragma once

#include "converters/x3d2ogre/conversion.h"
#include "core/diagnostics.h"

#include <map>
#include <string>

namespace hanim::test {

/// gtest expectations that `a` and `b` hold the same model: names, structure and counts exactly,
/// numbers within `tol` (positions in metres, quaternions by component up to sign, times in s).
/// Clips are compared as curves: both sampled (slerp) at every key time of either.
void expectSameModel(const x3d::Conversion& a, const x3d::Conversion& b, double tol, bool compareClips = true);

/// How many diagnostics of each rule id.
std::map<std::string, int> ruleCounts(const Diagnostics& d);

}  // namespace hanim::test
