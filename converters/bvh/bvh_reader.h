// The one BVH reader of the suite (bvh2hanim, pha .bvh clip files). Reads BVH as written in the
// wild: any rotation order per joint, 3 or 6 channels on any joint (or none), End Site, names
// with colons or other punctuation (`mixamorig:Hips`), CRLF or LF line ends, tabs, a number
// written `.0333`. Every problem is an InputError with the file's line and column:
//   [bvh]          not BVH, or a syntax error (a missing brace, OFFSET, a keyword out of place)
//   [bvh.number]   a malformed or non-finite number (NaN, inf, 1e999), or one beyond +-1e9
//   [bvh.channels] a CHANNELS count other than 0, 3 or 6, an unknown or repeated channel name
//   [bvh.frames]   `Frames:` disagrees with the rows of the data (a truncated file, extra values)
//   [bvh.name]     a joint name used twice
//   [limit]        over BvhLimits (checked before anything that large is allocated)
#pragma once

#include "converters/bvh/bvh_file.h"

#include <cstdint>
#include <string>
#include <string_view>

namespace hanim::bvh {

struct BvhLimits {
  /// Bytes of the file. Default 1 GiB.
  uint64_t maxBytes = uint64_t(1) << 30;
  /// Joints (ROOT and JOINT). Default 4,096 (the largest captures have about 200).
  int maxJoints = 4096;
  /// Nesting depth of joints. Default 256.
  int maxDepth = 256;
  /// Frames. Default 1,000,000 (9 hours at 30 fps).
  int maxFrames = 1'000'000;
  /// Values of the motion (frames x channels). Default 50,000,000 (400 MB as doubles).
  uint64_t maxValues = 50'000'000;
};

/// Reads BVH text; `path` is only for diagnostics. Throws InputError (see above).
BvhFile parseBvh(std::string_view text, const std::string& path, const BvhLimits& limits = {});

/// Reads a BVH file; InputError [io] when it cannot be read, [limit] when larger than maxBytes.
BvhFile readBvhFile(const std::string& path, const BvhLimits& limits = {});

}  // namespace hanim::bvh
