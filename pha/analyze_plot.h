// `pha analyze --plot OUT.png`: joint angles over time, blended (top panel) and without
// transitions (bottom panel), so a person can see a jerk. A title names the program and the
// model; a legend names each joint's colour; axes are labelled with units; transition windows are
// shaded and numbered as in the analysis table (analysisTable: the n-th transition of the
// blender). Drawn on plot_canvas.h's raster and written as PNG.
#pragma once

#include "pha/analyze.h"
#include "pha/plot_canvas.h"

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
  std::string model;  ///< the model's name for the title (e.g. the --model file); "" = left out
};

/// A number drawn at a transition: its number in the analysis table and where it was drawn.
struct PlotTransitionMark {
  int number = 0;  ///< 1-based index into Blender::transitions() (the table's "#")
  /// Program seconds it marks: the middle of the window's part inside the plotted range (the
  /// joint when the transition has no length); the same in both panels.
  double time = 0.0;
  int panel = 0;   ///< 0 = blended, 1 = without transitions
  PlotText label;  ///< the number as drawn
};

struct Plot {
  std::string png;                        ///< the PNG bytes
  std::vector<std::string> joints;        ///< the joints drawn, in legend colour order
  std::vector<std::string> colours;       ///< their colours as #rrggbb
  std::string title;                      ///< the title line
  std::vector<PlotText> texts;            ///< every text drawn (title, legend, panel names, axes, ticks, numbers)
  std::vector<PlotTransitionMark> marks;  ///< the transition numbers drawn
  /// The time axis: x = plotLeft + (plotRight - plotLeft) * (t - t0) / (t1 - t0), both panels.
  int plotLeft = 0, plotRight = 0;
  double t0 = 0.0, t1 = 0.0;
  /// The two panels' frames (pixels, inclusive): panelTop[i]..panelBottom[i].
  int panelTop[2] = {0, 0}, panelBottom[2] = {0, 0};
};

/// Draws the angle of each chosen joint's local rotation from its bind pose (degrees, 0..180)
/// against program time over [from, to] (clamped to the program). Transition windows of the
/// blended program are shaded (blue: main sequence, orange: a branch of a parallel), the joints
/// between clips marked by grey lines in both panels, and each transition that trimAnalysis keeps
/// for the range numbered above its window in both panels (numbers that would overlap are set on a second or
/// third row; a number with no room left is not drawn and not in Plot::marks).
Plot plotProgram(const Timeline& timeline, const Skeleton& skeleton, const BlendSettings& settings,
                 const PlotOptions& options);

}  // namespace hanim::pha
