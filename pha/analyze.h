// The transition analyser (style.md: every operation that changes quality has an analyser): per
// transition its length and origin, the pose gap the clips leave without blending, and the largest
// jump of angular velocity per joint across the transition window with and without blending; per
// program the largest angular speed and the root's path length.
//
// Method: the program is sampled at `fps` frames per second on a grid aligned to each window's
// start. A joint's angular velocity between frames k and k+1 is the rotation vector of
// q(k+1) * q(k)^-1 (local rotation) divided by the frame time, in deg/s; a "jump" is the length of
// the difference of two consecutive velocities (deg/s). Without blending, the same window is
// sampled from a blender with transitions off, where the pose gap shows as one frame of
// (gap / frame time) velocity: that is the jerk a viewer sees.
#pragma once

#include "pha/blender.h"

#include <string>
#include <vector>

namespace hanim::pha {

struct JointTransitionFigures {
  int bone = -1;             ///< index into the model skeleton's bones
  std::string joint;         ///< that bone's name
  double gapDeg = 0.0;       ///< angle between the first clip's last and the second's first pose, degrees [0, 180]
  double jumpWith = 0.0;     ///< largest angular-velocity jump in the window, blended, deg/s
  double jumpWithout = 0.0;  ///< the same with no transition, deg/s
};

struct TransitionAnalysis {
  /// 1-based position in Blender::transitions(): the table's "#" and the number the plot draws
  /// at the window (pha/analyze_plot.h); kept when the analysis is trimmed to a time range.
  int number = 0;
  TransitionInfo info;                         ///< where, how long, origin (pha/blender.h)
  std::string fromClip, toClip;                ///< qualified clip names ("" for a parallel's hold)
  double gapMeanDeg = 0.0;                     ///< mean pose gap over the paired bones (R7.3's delta), degrees
  double gapMaxDeg = 0.0;                      ///< largest pose gap, degrees
  std::string gapJoint;                        ///< where the largest gap is
  double jumpWith = 0.0;                       ///< max over joints of JointTransitionFigures::jumpWith, deg/s
  double jumpWithout = 0.0;                    ///< max over joints of jumpWithout, deg/s
  std::string jumpJoint;                       ///< the joint of jumpWith
  std::vector<JointTransitionFigures> joints;  ///< per paired bone, bone order
};

struct ProgramAnalysis {
  double seconds = 0.0;          ///< program length, seconds
  double fps = 0.0;              ///< sampling rate used, frames per second
  double maxAngularSpeed = 0.0;  ///< deg/s, over all joints and frames (blended)
  std::string maxSpeedJoint;     ///< the joint of maxAngularSpeed ("" when nothing turns)
  double maxSpeedTime = 0.0;     ///< program time of maxAngularSpeed, seconds
  double maxFrameTurnDeg = 0.0;  ///< largest rotation of any joint between two consecutive frames, degrees
  double rootPathLength = 0.0;   ///< metres travelled by the root bone (model space, 3D polyline)
  std::vector<TransitionAnalysis> transitions;  ///< one per Blender::transitions() entry, same order
  /// Set by trimAnalysis: the time range [from, to] (seconds) the transitions were kept for, and
  /// how many the whole program has.
  bool trimmed = false;
  double from = 0.0, to = 0.0;
  size_t allTransitions = 0;
};

/// Analyses a program on `skeleton` (the model). `fps` > 0 (default 120). Throws as Blender does.
ProgramAnalysis analyzeProgram(const Timeline& timeline, const Skeleton& skeleton, const BlendSettings& settings,
                               double fps = 120.0);

/// Keeps the transitions that lie in the time range [from, to] (seconds; `to` <= `from` keeps
/// all): those whose window [begin, end] meets it, or for a transition without length whose
/// joint lies in it. Numbers stay those of the whole program, so a trimmed table and the plot of
/// the same range agree. The per-program figures (speed, frame turn, root path) are left as
/// computed for the whole program.
void trimAnalysis(ProgramAnalysis& analysis, double from, double to);

/// The JSON text of an analysis (docs/blending.md describes the fields), with a trailing newline.
std::string analysisJson(const ProgramAnalysis& a, const Timeline& timeline);
/// A readable table.
std::string analysisTable(const ProgramAnalysis& a);

}  // namespace hanim::pha
