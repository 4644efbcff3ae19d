// The syntax of PHA names and the "did you mean" suggestions made from them, shared by the
// parser, loader and name resolution: which strings are names and dotted module names (D4.5), and
// which known names are near a misspelt one (D4.3/D4.6). Nothing here looks a name up in a
// program; pha/name_resolution.h does.
#pragma once

#include "core/edit_distance.h"

#include <string>
#include <string_view>
#include <vector>

namespace hanim::pha {

/// True when `s` matches [A-Za-z_][A-Za-z0-9_-]* (one component of a dotted name, D4.5).
bool isNameComponent(std::string_view s);

/// Splits "a.b.c" at dots. "a..b", ".a", "a." give empty components (callers reject them).
std::vector<std::string> splitDotted(std::string_view s);

/// Checks a dotted module name (`load`/`include` src, D4.5). Returns "" when valid, else why not
/// (`..`, `/`, `\`, an absolute path, an empty or ill-formed component).
std::string dottedNameProblem(std::string_view s);

/// The candidates nearest to `name` (at most `max`, closest first, ties in candidate order),
/// among those within a distance that still looks like a typo: max(2, |name| / 3).
/// Exact matches are left out.
std::vector<std::string> nearestNames(std::string_view name, const std::vector<std::string>& candidates,
                                      size_t max = 3);

/// "'a'", "'a' or 'b'", "'a', 'b' or 'c'" — for messages.
std::string quotedList(const std::vector<std::string>& names);

}  // namespace hanim::pha
