// Baking (pha-spec §2 step 4, "the compiled animation"): the whole blended program as one long
// clip for one model skeleton, with keys where the live blender has them.
#pragma once

#include "core/clip.h"
#include "pha/blender.h"

#include <vector>

namespace hanim::pha {

struct BakeOptions {
  /// 0 (default): keys at the clips' own key times (mapped to program time), at every segment
  /// start and end, at every transition window's start and end, and every 1/windowFps s inside
  /// the windows (weights are not linear there). > 0: keys every 1/fps s from 0 to the end
  /// (and at the end), nothing else.
  double fps = 0.0;
  /// Key density inside transition windows when fps == 0 (keys per second, > 0). Default 60.
  double windowFps = 60.0;
  /// The baked clip's name; "" = the timeline's entry procedure (R4.7: `main`).
  std::string name;
};

/// The program times (seconds, sorted, unique within 1e-6 s, from 0 to duration()) at which the
/// baked clip has keys.
std::vector<double> bakeKeyTimes(const Blender& blender, const Timeline& timeline, const BakeOptions& options);

/// The baked clip: one track for every bone some clip of the program animates (plus the root when
/// root motion moves it), keys at bakeKeyTimes(), values = blender.pose(t) retargeted to the model
/// (pha/retarget.h, R3.7; absolute local poses, core/clip.h), made hemisphere-continuous (R7.8).
/// Length = blender.duration().
Clip bakeClip(Blender& blender, const Timeline& timeline, const BakeOptions& options);

}  // namespace hanim::pha
