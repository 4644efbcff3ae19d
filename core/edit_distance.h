// How far apart two names are, for every "did you mean" of the suite (command-line options, PHA
// names, H-Anim joint names).
#pragma once

#include <cstddef>
#include <string_view>

namespace hanim {

/// Edit distance (insertions, deletions, substitutions, and swaps of neighbours count 1; the
/// optimal string alignment distance): 0 for equal strings, at most max(|a|, |b|).
size_t editDistance(std::string_view a, std::string_view b);

}  // namespace hanim
