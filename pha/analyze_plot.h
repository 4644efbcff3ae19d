// `pha analyze --plot OUT.png`: joint angles over time with the transition windows shaded, blended
// (top panel) and without transitions (bottom panel), so a person can see a jerk. Drawn by a small
// self-contained rasteriser and written as PNG (stored deflate blocks: no library, deterministic).
#pragma once

#include "pha/analyze.h"

#include <string>
#include <vector>

namespace hanim::pha {

struct PlotOptions {
  int width = 1200;    ///< pixels, >= 200
  int height = 640;    ///< pixels, >= 200 (two panels)
  int joints = 6;      ///< how many joints: those that turn the most over the program (1..8)
  double fps = 120.0;  ///< samples per second of program time
  double from = 0.0;   ///< time range drawn, seconds; to <= from means the whole program
  double to = 0.0;
};

struct Plot {
  std::string png;                   ///< the PNG bytes
  std::vector<std::string> joints;   ///< the joints drawn, in legend colour order
  std::vector<std::string> colours;  ///< their colours as #rrggbb
};

/// Draws the angle of each chosen joint's local rotation from its bind pose (degrees, 0..180)
/// against program time. Transition windows are shaded, joints marked by a vertical line.
Plot plotProgram(const Timeline& timeline, const Skeleton& skeleton, const BlendSettings& settings,
                 const PlotOptions& options);

/// PNG encoding of an RGB image (row-major, top row first, 3 bytes per pixel: `rgb` holds
/// width * height * 3 bytes, width and height > 0), exposed for tests.
std::string encodePng(int width, int height, const std::vector<unsigned char>& rgb);

}  // namespace hanim::pha
