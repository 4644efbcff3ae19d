// Every file the generator writes, as (path relative to samples/, bytes).
#pragma once

#include <string>
#include <vector>

namespace hanim::samples {

struct SampleFile {
  std::string path;     ///< relative to samples/, '/' separated (e.g. "humanoids/Mira.x3d")
  std::string content;  ///< the exact bytes; deterministic (no time stamps, fixed number format)
};

/// All sample files: humanoids/Mira.x3d, humanoids/Tomas.x3d, the clip files under programs/,
/// programs/morning/{Exercise,Warm_Up,Stretches}.pha, programs/dance/Dance.pha and
/// programs/resources.cfg, in a fixed order. Throws std::logic_error if the clip data breaks
/// its own checks (a planted foot that misses its place, a foot below the floor).
std::vector<SampleFile> generateSamples();

}  // namespace hanim::samples
