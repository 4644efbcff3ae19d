// One BVH file -> the X3D text of its humanoid (bvh2hanim, and the pha CLI's .bvh clip files):
// read (converters/bvh/bvh_reader.h), named and turned into a humanoid with one clip
// (converters/bvh/bvh_humanoid.h), written by core's X3D writer (core/x3d_writer.h).
#pragma once

#include "converters/bvh/bvh_humanoid.h"
#include "converters/bvh/bvh_reader.h"

#include <string>

namespace hanim::bvh {

struct BvhConversion {
  HumanoidConversion humanoid;
  int frames = 0;
  double frameTime = 0.0;  ///< seconds
  std::string x3d;         ///< the X3D document
};

/// The stem of a capture's outputs: its file name without folder and without ".bvh" (any case).
std::string bvhStem(const std::string& path);

/// Reads and converts one file; the clip and the humanoid are named `options.clipName` /
/// `options.name` (both default to the stem). Throws InputError for unreadable or bad input;
/// notes and warnings go to `diags`.
BvhConversion convertBvhFile(const std::string& path, HumanoidOptions options, Diagnostics& diags,
                             const BvhLimits& limits = {});

}  // namespace hanim::bvh
