// Which of the PHA parser's errors are faults of structure that the schema (pha/schema/pha.rng,
// pha-spec R10.15) can judge, and which it cannot (names, ranges, types, recursion: `pha check`
// alone decides those).
#pragma once

#include "core/diagnostics.h"

namespace hanim::pha::test {

/// True when `d`, an error of hanim::pha::parseModule, reports a fault the schema must reject:
/// an unknown element or attribute, a wrong child, a missing required attribute, a wrong root, a
/// misplaced `else` or `param`, a non-boolean `virtual`/`override`, a literal that is not D4.8
/// number syntax, an empty body.
bool isStructuralFault(const Diagnostic& d);

}  // namespace hanim::pha::test
