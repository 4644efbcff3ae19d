// The DEF/USE expansion limits of the harnesses that load X3D or VRML scenes: robustness, not
// capacity. A campaign keeps finding small inputs that expand to a scene just under the limits (DAGs
// of USEd groups around one Box, docs/reliability.md); at the loader's defaults (~1M boxes) each
// such run takes seconds under ASan, and at 100,000 nodes / 500,000 vertices still 0.3-1.2 s in
// Release, so they dominate a campaign's time. The code paths are the same at any size; the
// defaults themselves are checked by tests/converters/x3d/worst_case_test.cpp and capacity by the
// benchmarks.
#pragma once

#include "converters/x3d/scene_limits.h"

namespace hanim::fuzz {

inline x3d::ExpansionLimits fuzzExpansionLimits() {
  x3d::ExpansionLimits limits;
  limits.maxNodes = 20'000;
  limits.maxJoints = 4'096;
  limits.maxVertices = 50'000;  // about 2,000 boxes
  return limits;
}

}  // namespace hanim::fuzz
