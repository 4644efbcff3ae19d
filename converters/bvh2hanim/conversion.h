// One BVH file -> the X3D text of its humanoid (bvh2hanim, and the pha CLI's .bvh clip files):
// read (converters/bvh/bvh_reader.h), named and turned into a humanoid with one clip
// (converters/bvh/bvh_humanoid.h), moved onto a model when one is given
// (converters/bvh/retarget.h), written by core's X3D writer (core/x3d_writer.h).
#pragma once

#include "converters/bvh/bvh_humanoid.h"
#include "converters/bvh/bvh_reader.h"
#include "converters/bvh/retarget.h"
#include "core/skeleton.h"

#include <optional>
#include <string>

namespace hanim::bvh {

struct BvhConvertOptions {
  HumanoidOptions humanoid;
  const Skeleton* model = nullptr;  ///< retarget onto it (not owned); nullptr = the capture's own humanoid
  std::string modelName;            ///< how notes name the model
  bool clipsOnly = false;           ///< no segment shapes: only the skeleton and the motion
};

struct BvhConversion {
  HumanoidConversion humanoid;             ///< the capture's own humanoid
  std::optional<RetargetResult> retarget;  ///< when a model was given (its scene is the one written)
  int frames = 0;
  double frameTime = 0.0;  ///< seconds
  std::string x3d;         ///< the X3D document
};

/// The stem of a capture's outputs: its file name without folder and without ".bvh" (any case).
std::string bvhStem(const std::string& path);

/// Reads and converts one file; the clip and the humanoid are named `humanoid.clipName` /
/// `humanoid.name` (both default to the stem). Throws InputError for unreadable or bad input;
/// notes and warnings go to `diags`.
BvhConversion convertBvhFile(const std::string& path, BvhConvertOptions options, Diagnostics& diags,
                             const BvhLimits& limits = {});

/// The skeleton of a model for --model: an OGRE .skeleton.xml as it is, an X3D humanoid (any
/// encoding) through the converter library. Throws InputError ([io] unreadable, [model.form] for
/// another kind of file, or the reader's error).
Skeleton readModelSkeleton(const std::string& path, Diagnostics& diags);

}  // namespace hanim::bvh
