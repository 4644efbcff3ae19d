// The project's own PHA programs (pha-spec §4, §9) and the model resource list (R11.4).
#pragma once

#include "samples/generator/sample_set.h"

#include <vector>

namespace hanim::samples {

/// programs/morning/{Exercise,Warm_Up,Stretches}.pha, programs/dance/Dance.pha and
/// programs/resources.cfg. Clip names and dotted module names match clipLibrary().
std::vector<SampleFile> phaPrograms();

}  // namespace hanim::samples
