// How far apart two names are, for every "did you mean" of the suite (command-line options, PHA
// names, H-Anim joint names).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace hanim {

/// Edit distance (insertions, deletions, substitutions, and swaps of neighbours count 1; the
/// optimal string alignment distance): 0 for equal strings, at most max(|a|, |b|).
/// A distance over `atMost` is returned as `atMost + 1`, found without the whole table: at once when
/// the lengths differ by more than `atMost`, else as soon as two rows of the table both exceed it.
/// A caller that only takes names within a bound passes it, so a long name costs little.
/// `atMost` is below SIZE_MAX.
size_t editDistance(std::string_view a, std::string_view b, size_t atMost = SIZE_MAX - 1);

}  // namespace hanim
