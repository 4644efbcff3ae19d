// What the viewer plays: anything that gives a local pose of one model's skeleton at a time t.
// The viewer knows nothing of PHA or clips beyond this interface and the blending settings it
// hands on; ClipSource plays one low-level clip (--clip), PhaSource plays a linked PHA program
// through the pha library's blender.
#pragma once

#include "core/transform.h"
#include "pha/blender.h"

#include <string>
#include <vector>

namespace hanim::viewer {

/// Rotation x translation interpolation (pha-spec R7.7). Key I cycles the four combinations in
/// the order of index(): (LERP, linear), (SLERP, linear), (LERP, spline), (SLERP, spline).
struct Interpolation {
  bool slerp = false;   ///< rotation: false = NLERP ("LERP", the default), true = SLERP
  bool spline = false;  ///< translation: false = linear (default), true = Catmull-Rom spline
  int index() const { return (slerp ? 1 : 0) + (spline ? 2 : 0); }
  static Interpolation fromIndex(int i) { return {(i & 1) != 0, (i & 2) != 0}; }
  Interpolation next() const { return fromIndex((index() + 1) % 4); }
  /// "LERP/linear", "SLERP/spline", ...
  std::string label() const;
  bool operator==(const Interpolation& o) const { return slerp == o.slerp && spline == o.spline; }
};

/// Settings a source is asked to play with (keys I, M, T and the options behind them).
struct PlaySettings {
  Interpolation interpolation;
  int blendMode = 2;        ///< R7.4: 1 (end of first segment), 2 (across the joint, default), 3 (insertion)
  bool transitions = true;  ///< false = clips joined with no transition (R11.2 "without transitions")
  /// The other blending options (--weight, --root-motion, --pair-only, --speed-floor); its mode,
  /// interpolation and transitions are the fields above, which keys M, I and T change.
  pha::BlendSettings blend;
  bool operator==(const PlaySettings& o) const {
    return interpolation == o.interpolation && blendMode == o.blendMode && transitions == o.transitions &&
           blend.weight == o.blend.weight && blend.rootMotion == o.blend.rootMotion &&
           blend.transition.pairOnly == o.blend.transition.pairOnly &&
           blend.transition.speedFloor == o.blend.transition.speedFloor;
  }
};

/// A clip instance on the timeline strip.
struct TimelineBlock {
  double start = 0.0;  ///< seconds from the program's start
  double end = 0.0;    ///< seconds, >= start
  std::string label;   ///< clip name as written in the program
  /// The strip row (0 = top): the main sequence is on row 0; the branches of a parallel (R9)
  /// that play at the same time are on rows of their own (the lowest rows free over their time).
  int row = 0;
  int lane = 0;  ///< the timeline lane it plays in (0 = the main sequence, else a branch)
};

/// A transition on the timeline strip: the interval in which it is blended in (R7.4).
struct TimelineBand {
  double start = 0.0, end = 0.0;  ///< seconds
  int row = 0;                    ///< the row of its lane (TimelineBlock::row)
};

struct TimelineView {
  std::vector<TimelineBlock> clips;
  std::vector<TimelineBand> transitions;
  /// Number of rows: 1 + the largest row of a block (1 when there are no blocks).
  int rows() const {
    int r = 0;
    for (const TimelineBlock& b : clips) r = b.row > r ? b.row : r;
    return r + 1;
  }
};

/// One clip the HUD names at a time: the main sequence's, or one branch's of a parallel.
struct HudClip {
  int branch = 0;                 ///< 0 = the main sequence; else the 1-based branch of its parallel (R9)
  std::string joints;             ///< a branch's joints as written in the program; "" = every joint
  std::string clip;               ///< the clip (qualified name) whose segment holds t
  std::vector<std::string> path;  ///< its call path, outermost first (D6.4), each with its arguments (R10.14)
  bool held = false;              ///< the branch has ended and holds its last clip's end pose
};

/// What the HUD shows about the animation at a time.
struct HudInfo {
  std::string program;    ///< PHA file (or clip file for --clip)
  std::string procedure;  ///< entry procedure ("main"); empty for a single clip
  /// Every clip playing at t: the main sequence's one, or during a parallel one per branch of the
  /// innermost parallel playing (in branch order).
  std::vector<HudClip> playing;
  double tick = 0.0;        ///< t in ticks of the entry module (t / tickLength); t for a clip
  double tickLength = 0.0;  ///< seconds per tick; 0 = no ticks (a single clip)
  /// Every transition in progress at t ("left_step -> right_step  35%  (0.21 s, auto)"), prefixed
  /// with "branch N: " for a branch's.
  std::vector<std::string> transitions;
};

class AnimationSource {
 public:
  virtual ~AnimationSource() = default;
  /// Length in seconds, > 0 (the program's or the clip's).
  virtual double length() const = 0;
  /// Local pose of every bone of the model's skeleton at time t (seconds, clamped to [0, length]).
  /// `local` is resized to the bone count; bones the animation does not drive keep their bind pose.
  virtual void pose(double t, std::vector<Transform>& local) = 0;
  /// The skinning matrices of the pose at t, one per bone of the model's skeleton (model-space
  /// pose times inverse model-space bind, skinningPalette()'s maths in viewer/cpu_skinning.h),
  /// written straight into `palette` (the figure's uniform buffer), and the model-space pose into
  /// `model` (resized). Returns false when the source has no such path; the figure then composes
  /// pose() itself.
  virtual bool skinningMatrices(double t, glm::mat4* palette, std::vector<Transform>& model) {
    (void)t, (void)palette, (void)model;
    return false;
  }
  virtual HudInfo info(double t) const = 0;
  virtual TimelineView timeline() const = 0;
  /// Applies new settings; a source that cannot honour one (e.g. blend modes for a single clip)
  /// ignores it. May relink; throws hanim::InputError when that fails.
  virtual void configure(const PlaySettings& settings) = 0;
  /// Files whose change on disk should reload this source (program, modules, clip files).
  virtual std::vector<std::string> watchedFiles() const = 0;
};

}  // namespace hanim::viewer
