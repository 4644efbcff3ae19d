// The blender/sampler: the pose of a linked program (pha/timeline.h) at any time (pha-spec §7-§9).
//
// Build a Blender once per (timeline, skeleton, settings); then pose(t) gives the local pose and
// modelPose(t) the model-space pose at any program time, forwards, backwards or at random, with
// no allocation (after the first call with an SoaPose of the right size). It binds every clip to the skeleton by bone
// name (R11.1), fixes quaternion signs (R7.8), lays out root motion (§8), builds every transition segment (R7.2),
// computes automatic lengths (R7.3), clamps (R7.5) and, in mode 3, moves the segments to make room (R7.4).
//
// Viewer controls: "play without transitions" = a second Blender with settings.transitions =
// false; "play a fragment [t0, t1]" = evaluate times in [t0, t1] (pose() clamps to the program);
// "play one low-level clip" = clipPose(). A Blender is not thread-safe (it keeps playback cursors);
// use one per thread. (Its working poses during a call are per thread, shared by the Blenders the
// thread runs.)
//
// A frame works on SoA poses (pha/soa_pose.h), four joints at a time: the clip sampled through a
// per-player cursor (pha/sampler.h), the transition segment and branches blended
// (pha/soa_blend.h), local-to-model (SkeletonLayout); referencePose()/referenceModelPose() keep
// the same frame in plain scalar code, one bone at a time, as the benchmark's in-run baseline and
// the tests' second path (docs/blending.md "Speed").
#pragma once

#include "core/diagnostics.h"
#include "core/skeleton.h"
#include "pha/blend_mode.h"
#include "pha/clip_cache.h"
#include "pha/pose.h"
#include "pha/root_motion.h"
#include "pha/sampler.h"
#include "pha/soa_blend.h"
#include "pha/timeline.h"
#include "pha/transition.h"
#include "pha/weight_function.h"

#include <memory>
#include <optional>
#include <vector>

namespace hanim::pha {

/// How a program is blended. Every field has the spec's default.
struct BlendSettings {
  /// R7.4; nullopt = the Timeline's `mode` (the linker's --mode / configuration value).
  std::optional<BlendMode> mode;
  /// R7.6 default weight function of the program (configuration / --weight).
  WeightFunction weight = WeightFunction::Cosine;
  /// Per-call override, indexed like Timeline::calls, for the transition that call decides; wins
  /// over Transition::weightFunction (the call's own `weight="cubic"`, R7.6 extension, which in
  /// turn wins over `weight`). Empty or nullopt = no override.
  std::vector<std::optional<WeightFunction>> callWeights;
  /// R7.7 rotation NLERP/SLERP and translation linear/spline (also used for blending, D7.7).
  Interpolation interpolation;
  /// §8 root motion; Accumulate by default.
  RootMotion rootMotion = RootMotion::Accumulate;
  /// R7.2/R7.3 tunables (0.5 deg rule, speed floor, --pair-only).
  TransitionSettings transition;
  /// false: clips are played back to back with no transition (R11.2 "play without transitions");
  /// root motion still accumulates.
  bool transitions = true;
  /// How the clips' rotation keys are stored (pha/sampler.h). Exact by default; Quantized halves
  /// the key memory within the bound documented there. Bakes use Exact.
  RotationKeys rotationKeys = RotationKeys::Exact;
  /// Bind the clips through this cache, shared with other Blenders (a crowd on one clip library,
  /// pha/clip_cache.h); null = each Blender binds its own. Its skeleton must be the Blender's and
  /// its RotationKeys this `rotationKeys` (else the constructor throws std::invalid_argument).
  std::shared_ptr<BoundClipCache> clipCache;
};

/// One generated transition (one per boundary between consecutive clips of a lane, and one per
/// branch at each edge of a parallel).
struct TransitionInfo {
  uint32_t from = kNone;  ///< instance before the joint (Timeline::instances); kNone = a parallel's hold
  uint32_t to = kNone;    ///< instance after the joint; kNone = a parallel's hold
  uint32_t lane = 0;      ///< the lane (branch) whose joints it drives
  BlendMode mode = BlendMode::AcrossJoint;  ///< as applied (mode 3 falls back to 2 at parallel edges)
  WeightFunction weight = WeightFunction::Cosine;
  double joint = 0.0;      ///< program seconds of the joint (mode 3: end of the compressed first segment)
  double begin = 0.0;      ///< window start, program seconds (begin == end when seconds == 0)
  double end = 0.0;        ///< window end
  double seconds = 0.0;    ///< the length used, >= 0
  double requested = 0.0;  ///< given length, or the computed one, before R7.5 clamping (seconds)
  double limit = 0.0;      ///< the R7.5 limit for this boundary (seconds)
  TransitionOrigin origin = TransitionOrigin::Auto;  ///< D6.4 (Clamped only for given lengths, D7.5)
  AutoLength autoLength;   ///< R7.3 figures (always computed, also for given lengths, for the analyser)
  std::vector<int> bones;  ///< the paired bones (D7.2)
};

class Blender {
 public:
  /// Builds the blender. Throws std::invalid_argument for an invalid skeleton or a timeline that
  /// is not linked (clip pointers null, instances out of order). Clips whose tracks name bones the
  /// skeleton lacks are bound partially and noted in diagnostics() (R11.1).
  Blender(const Timeline& timeline, const Skeleton& skeleton, BlendSettings settings = {});
  ~Blender();
  Blender(Blender&&) noexcept;
  Blender& operator=(Blender&&) noexcept;

  /// Program length in seconds (Timeline::seconds).
  double duration() const { return duration_; }
  size_t boneCount() const { return bind_.size(); }
  const Skeleton& skeleton() const { return skeleton_; }
  const SkeletonLayout& layout() const { return layout_; }
  const BlendSettings& settings() const { return settings_; }
  BlendMode mode() const { return mode_; }
  /// Index of the root-motion bone (humanoid_root, else the first root bone), or -1.
  int rootBone() const { return rootBone_; }

  /// The local pose at program time t (seconds; clamped to [0, duration()]) into `out`
  /// (boneCount() entries). Bones no clip animates keep their bind pose.
  void pose(double t, Transform* out);
  void pose(double t, Pose& out) {
    out.resize(bind_.size());
    pose(t, out.data());
  }
  /// The model-space pose at t (forward kinematics of pose(t)).
  void modelPose(double t, Transform* out);
  /// pose() and modelPose() in SoA form (layout().groupCount() groups; `out` is resized), the
  /// form the others convert from.
  void pose(double t, SoaPose& out);
  void modelPose(double t, SoaPose& out);

  /// The scalar reference of pose()/modelPose(): the same frame one bone at a time on
  /// Transforms (BoundClip::referenceSample, TransitionSegment::sample, blendInto, applyBranch,
  /// SkeletonLayout's scalar localToModel). Equal to pose()/modelPose() up to rounding (tested);
  /// the benchmark measures it as the in-run baseline. Not for playback.
  void referencePose(double t, Transform* out);
  void referenceModelPose(double t, Transform* out);

  /// The local pose of one low-level clip (Timeline::clips index) at its own clip time, without
  /// root motion or blending (R11.2 "play one low-level clip").
  void clipPose(uint32_t clipRef, double clipTime, Transform* out);

  /// Every generated transition, lane 0 first then the branches, in time order within a lane.
  const std::vector<TransitionInfo>& transitions() const { return infos_; }
  /// The transition an instance decides (its `transition` field), or nullptr (none/last clip).
  const TransitionInfo* transitionOf(uint32_t instance) const;
  /// Where each instance plays after mode 3 insertion (equal to the Timeline's start/seconds in
  /// modes 1 and 2): program seconds.
  double instanceStart(uint32_t instance) const { return starts_[instance]; }
  double instanceSeconds(uint32_t instance) const { return lengths_[instance]; }
  /// The root-motion frame of an instance (§8).
  const RootFrame& rootFrame(uint32_t instance) const { return frames_[instance]; }

  /// Warnings (R7.5 shortened given lengths, naming the call; unbound tracks) and notes.
  const Diagnostics& diagnostics() const { return diagnostics_; }

  /// Writes what blending decided back into a timeline (the same one it was built from, or a
  /// copy): every Auto transition gets known = true and its seconds/ticks; shortened given ones
  /// become Clamped with the limit; mode 3 moves instance starts and lengths (rates follow).
  /// This is what `pha timeline --json` shows as "seconds".
  void annotate(Timeline& timeline) const;

 private:
  struct Segment;
  struct Boundary;
  struct Chain;
  struct SoaTransition;
  /// Where a chain is at a time: the segment to sample and, inside a window, the transition.
  struct Step {
    size_t segment = 0;
    const Boundary* window = nullptr;
    BlendWeights weights;
  };
  void buildChains();
  void layRootMotion();
  void buildBoundaries();
  SoaTransition soaTransition(const TransitionSegment& segment) const;
  Step locate(Chain& c, double t);
  SoaCursor& cursorFor(Chain& c, size_t segment);
  void evalChain(Chain& c, double t, SoaPose& out);
  void sampleSegment(Chain& c, size_t segment, double t, SoaPose& out);
  void referenceEvalChain(Chain& c, double t, Transform* out);
  void referenceSampleSegment(Segment& s, double t, Transform* out);

  Timeline timeline_;  // a copy (cheap: clip files are shared), so the caller need not keep it
  Skeleton skeleton_;
  SkeletonLayout layout_;
  BlendSettings settings_;
  BlendMode mode_ = BlendMode::AcrossJoint;
  double duration_ = 0.0;
  int rootBone_ = -1;
  int rootSlot_ = -1;
  Pose bind_;
  SoaPose bindSoa_;
  std::vector<std::shared_ptr<const BoundClip>> clips_;  // by Timeline::clips index
  std::vector<double> starts_, lengths_;
  std::vector<RootFrame> frames_;  // by instance
  std::vector<Chain> chains_;      // lane 0 first
  std::vector<TransitionInfo> infos_;
  std::vector<int> infoOfInstance_;
  Diagnostics diagnostics_;
  Pose scratchBranch_, scratchTransition_, scratchModelLocal_;
};

/// Fills the automatic transition lengths, clamping and mode-3 starts into `timeline` (what
/// `pha timeline --json` shows as "seconds"): builds a Blender on `model`, or, when null, on the
/// skeleton of the timeline's first clip file that has bones (clips attach by bone name, R11.1),
/// and calls annotate(). Returns the Blender's diagnostics (R7.5 warnings). A timeline without
/// clip instances, or without any clip file with bones when `model` is null, is left as is (and
/// the result is empty). Throws as the Blender constructor does.
Diagnostics fillTransitionLengths(Timeline& timeline, const Skeleton* model = nullptr, BlendSettings settings = {});

}  // namespace hanim::pha
