// The linked, flat runtime form of a PHA program (pha-spec.md §6): every clip instance the
// program plays, in playing order, with its place in time, its playback rate, the procedure
// chain that produced it and the transition from it into the next clip.
//
// This is runtime data (style.md: not the parsed module, which lives in pha/module.h). It is
// built by pha/linker.h, checked there, and read by the sampler/blender/baker/viewer. Everything
// is held in contiguous arrays indexed by 32-bit ids, so sampling walks plain vectors; names and
// call-site locations are kept in side tables only for messages and JSON.
//
// Units: times are seconds of program time unless a field says ticks. Ticks here are always the
// ENTRY procedure's ticks (all rescaling of R6.2 already applied); seconds = ticks * tickLength
// (R6.1).
#pragma once

#include "core/clip.h"
#include "core/ogre_xml.h"
#include "pha/expression.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hanim::pha {

/// "No index" for the uint32 id fields below.
inline constexpr uint32_t kNone = 0xffffffffu;

/// Where the length of a transition comes from (pha-spec D6.4, architecture.md §5 "origin").
enum class TransitionOrigin : uint8_t {
  Given,    ///< the call gave `transition` > 0; Transition::ticks/seconds hold it (rescaled)
  Auto,     ///< `transition` omitted (R4.10): the length is computed from clip data (R7.3) by the
            ///< blending stage; until it has been, Transition::known is false (JSON "seconds": null).
            ///< A computed length keeps Auto, also when it computes to 0 or is clamped (D7.5).
  None,     ///< the call gave `transition="0"`: clips are joined with no transition
  Clamped,  ///< given > 0 but shortened to the blend mode's limit (R7.5); set by the blending stage
};

/// "given" | "auto" | "none" | "clamped" (the JSON spelling).
const char* originName(TransitionOrigin origin);

/// The boundary from one clip instance into the next one of the same lane (see ClipInstance::next).
struct Transition {
  TransitionOrigin origin = TransitionOrigin::Auto;
  /// Whether ticks/seconds hold a length. True for Given, None (0) and Clamped; false for Auto
  /// until the blending stage computes it (R7.3) and sets it to true.
  bool known = false;
  /// Length in entry ticks (>= 0). For Given: the call's `transition` times every R6.2 factor above
  /// it. For None: 0. For Auto with known == false: 0 (meaningless; read `known` first).
  double ticks = 0.0;
  /// Length in seconds (= ticks * Timeline::tickLength once known; for a computed Auto length the
  /// blending stage sets seconds first and ticks = seconds / tickLength).
  double seconds = 0.0;
  /// The length the author asked for, in entry ticks, before R7.5 clamping (equal to `ticks` until
  /// the blending stage clamps; 0 for Auto/None). Lets the analyser report how much was cut.
  double givenTicks = 0.0;
  /// The call element whose `transition` (or its absence) decided this boundary (D6.3), index into
  /// Timeline::calls; warnings about this transition (R7.5) name that call.
  uint32_t call = kNone;
  /// The weight function the deciding call asked for with `weight="cubic"` etc. (R7.6 per-call
  /// extension): -1 = the program's default (configuration/CLI, else cosine); otherwise the value of
  /// hanim::pha::WeightFunction (pha/weight_function.h) as an integer: 0 linear, 1 cosine,
  /// 2 circular, 3 cubic (kept as a number so the linker does not depend on the blender).
  int8_t weightFunction = -1;
};

/// One loaded clip file (R4.4, R5.2: each is read once, shared by every instance).
struct ClipFile {
  std::string module;  ///< dotted name as written in `load src` (D4.9), e.g. "feet_movements1.Steps"
  std::string source;  ///< path relative to ROOT with '/' separators, e.g. "feet_movements1/Steps.skeleton.xml"
                       ///< (the JSON "source"); shows which of .skeleton.xml/.skeleton/.x3d won (R4.4)
  std::string path;    ///< the path that was opened (ROOT joined with `source`), for messages
  /// The skeleton and its animations as read (keys are absolute local poses, core/clip.h).
  /// Shared so that Timeline copies stay cheap and Clip pointers below stay valid.
  std::shared_ptr<const SkeletonFile> data;
};

/// One distinct clip used by the program (deduplicated: many instances share one ClipRef).
struct ClipRef {
  std::string name;            ///< fully qualified: module + "." + clip, e.g. "feet_movements1.Steps.left_step"
  uint32_t file = kNone;       ///< index into Timeline::files
  uint32_t index = kNone;      ///< index of the animation in files[file].data->clips
  const Clip* clip = nullptr;  ///< == &files[file].data->clips[index]; never null in a linked Timeline
  double length = 0.0;         ///< the clip's natural length L in seconds (> 0), i.e. clip->length
};

/// One element `call` (or `parallel`) of the source, for messages: warnings and errors about a
/// clip instance or a transition point back at the call that made it.
struct CallSite {
  std::string file;    ///< the module file as opened (path shown in diagnostics)
  int line = 0;        ///< 1-based
  int column = 0;      ///< 1-based
  std::string callee;  ///< the callee's fully qualified name (procedure or clip)
};

/// A node of the call-path tree: one expansion of one procedure. Paths are shared: every clip
/// instance of one procedure expansion points at the same node, so memory stays proportional
/// to the timeline (repetitions of one call share one node too).
struct PathNode {
  uint32_t parent = kNone;     ///< the caller's node; kNone for the entry procedure
  uint32_t procedure = kNone;  ///< index into Timeline::procedures (its fully qualified name)
  uint32_t call = kNone;       ///< the call that expanded it (index into Timeline::calls); kNone for the entry
  /// The arguments it was expanded with (R10.14; index into Timeline::arguments); kNone = none.
  uint32_t args = kNone;
};

/// The arguments of one procedure expansion (R10.2), in the order of its params, defaults included.
using Arguments = std::vector<std::pair<std::string, Value>>;

/// A lane is one sequence of consecutive clips that are joined by transitions: lane 0 is the
/// program's main sequence; every branch of a `parallel` (R9, Extension) is a lane of its own.
struct Lane {
  uint32_t parent = kNone;    ///< the lane the parallel sits in; kNone for lane 0
  uint32_t parallel = kNone;  ///< index into Timeline::parallels; kNone for lane 0
  uint32_t branch = 0;        ///< 0-based ordinal of the branch in its parallel (JSON "branch")
  /// Joint names the branch drives, each with every joint below it (R9); empty = all joints.
  std::vector<std::string> joints;
  /// Branch weight where branches overlap on a joint (R9); < 0 = not given (later branch wins).
  double weight = -1.0;
  uint32_t first = kNone;  ///< index of its first clip instance (clips of a lane are a
  uint32_t last = kNone;   ///< contiguous run [first, last] unless nested parallels interleave)
};

/// One `parallel` element as played (R9): its branches run over [start, start + seconds].
struct Parallel {
  double start = 0.0;           ///< seconds
  double seconds = 0.0;         ///< length: `duration` (rescaled) when given, else the longest branch
  double ticks = 0.0;           ///< the same in entry ticks
  bool equalised = false;       ///< true when `duration` was given: every branch was rescaled to it;
                                ///< false: shorter branches end early and hold their last pose
  uint32_t call = kNone;        ///< the `parallel` element (index into Timeline::calls; callee "parallel")
  std::vector<uint32_t> lanes;  ///< its branches, in document order
};

/// One played clip.
struct ClipInstance {
  /// Program time at which the clip starts, seconds (>= 0). Instances of one lane are in
  /// increasing start order and abut: start[i+1] == start[i] + seconds[i] (up to rounding; starts
  /// are computed from the tick sum, not by adding seconds, so they do not drift). Mode 3 (R7.4
  /// insertion) shifts starts; the blending stage does that, the linker lays out modes 1 and 2.
  double start = 0.0;
  double seconds = 0.0;  ///< how long it plays, seconds (> 0) = ticks * tickLength
  double ticks = 0.0;    ///< the same in entry ticks (> 0): the call's duration times all R6.2 factors
  /// Playback rate (R6.3) = ClipRef::length / seconds: clip time = (t - start) * rate, in
  /// [0, length]. 1 = natural speed, 2 = twice as fast.
  double rate = 1.0;
  uint32_t clip = kNone;  ///< index into Timeline::clips
  uint32_t path = kNone;  ///< innermost procedure expansion (Timeline::paths); walk parents for the chain
  uint32_t call = kNone;  ///< the clip call element that played it (Timeline::calls)
  uint32_t lane = 0;      ///< index into Timeline::lanes (0 = main sequence)
  /// The instance that follows in the same lane (index into Timeline::instances), kNone when it is
  /// the last of its lane. The last clip before a parallel points at the first clip of the
  /// parallel's first branch; the last clip of each branch points at the clip after the parallel.
  uint32_t next = kNone;
  /// Whether `transition` applies. False for the very last clip of the program (D6.2) and for the
  /// last clip of a lane with nothing after it (JSON: "transition" absent).
  bool hasTransition = false;
  /// The transition from this clip into `next` (R6.5, D6.1, D6.3).
  Transition transition;
};

/// A linked program. Built by link() (pha/linker.h); immutable afterwards except for the
/// transition lengths, clamping and mode-3 starts that the blending stage fills in.
struct Timeline {
  std::string program;      ///< the PHA file as given on the command line (JSON "program")
  std::string module;       ///< the entry module's dotted name (D4.9), e.g. "Walks"
  std::string procedure;    ///< the entry procedure's name as given (JSON "procedure"), e.g. "main"
  double tickLength = 0.0;  ///< seconds per tick, the entry module's (R6.1), > 0
  double ticks = 0.0;       ///< program length in ticks = sum of the entry's duration*repeat (R6.4)
  double seconds = 0.0;     ///< program length in seconds = ticks * tickLength
  int mode = 2;             ///< blend mode 1|2|3 (R7.4; default 2), only stored here (JSON "mode")

  std::vector<ClipInstance> instances;  ///< in playing order (depth-first order of the source)
  std::vector<ClipRef> clips;           ///< distinct clips, first-use order
  std::vector<ClipFile> files;          ///< every clip file loaded (R5.2), load order
  std::vector<std::string> procedures;  ///< fully qualified procedure names (D6.4), first-use order
  std::vector<PathNode> paths;          ///< call-path tree; paths[0] is the entry procedure
  std::vector<CallSite> calls;          ///< call elements referenced by instances/transitions
  std::vector<Lane> lanes;              ///< lanes[0] is the main sequence
  std::vector<Parallel> parallels;      ///< R9 groups, document order
  std::vector<Arguments> arguments;     ///< argument sets of PathNode::args (language 2)
  Arguments entryArguments;             ///< the entry procedure's (R10.2: defaults or --arg), JSON "arguments"

  /// The fully qualified procedure names from the entry down to the instance's procedure
  /// (JSON "path", e.g. {"Walks.main", "Walks.normal_walk"}).
  std::vector<std::string> pathOf(const ClipInstance& instance) const;
  /// The path nodes from the entry down to the instance's procedure (indices into paths).
  std::vector<uint32_t> pathNodesOf(const ClipInstance& instance) const;
  /// "steps=6, style='limp'" for path node `node`; "" when it has no arguments.
  std::string argumentsText(uint32_t node) const;
  const Clip& clipOf(const ClipInstance& instance) const { return *clips[instance.clip].clip; }
  const ClipRef& refOf(const ClipInstance& instance) const { return clips[instance.clip]; }
};

}  // namespace hanim::pha
