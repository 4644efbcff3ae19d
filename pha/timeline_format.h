// Writing a Timeline for people and programs: the `pha timeline` text table and the JSON of
// architecture.md §5.
#pragma once

#include "pha/timeline.h"

#include <string>

namespace hanim::pha {

/// The JSON of architecture.md §5, keys in the contract's order, one clip per line, ending in a
/// newline. Numbers are rounded to 12 significant digits (0.9 * 0.8 prints as 0.72, not
/// 0.7200000000000001) so that output is stable and readable; an automatic transition whose length
/// is not computed yet has "seconds": null and "ticks": null. Clips of a parallel branch (R9) carry
/// "branch" (0-based) and "joints" (possibly empty = all joints).
std::string timelineJson(const Timeline& timeline);

/// A fixed-width table: one row per clip instance with start, seconds, ticks, rate, transition,
/// clip and innermost procedure, after a header line with the totals.
std::string timelineTable(const Timeline& timeline);

/// `v` rounded to 12 significant digits (what the JSON prints).
double roundForOutput(double v);

}  // namespace hanim::pha
