// AnimationSource for one low-level clip (pha-view --clip NAME, R11.2 "play one low-level clip").
#pragma once

#include "core/clip.h"
#include "core/skeleton.h"
#include "viewer/animation_source.h"

#include <string>

namespace hanim::viewer {

/// Plays `clip` on `model`'s skeleton. The clip's keys are absolute local poses of the skeleton it
/// was made on (`clipSkeleton`); on another skeleton they are attached by bone name the way OGRE
/// attaches an animation (R11.1): the delta from the clip skeleton's bind pose is applied to the
/// model's bind pose (T' = Tm + (T - Tc), R' = Rm Rc^-1 R, S' = Sm S / Sc). Tracks of bones the model
/// lacks are ignored. Translation is linear whatever the interpolation (core::sampleTrack has no
/// spline); rotation follows Interpolation::slerp.
class ClipSource : public AnimationSource {
 public:
  /// `file` is the skeleton file the clip was read from (for the HUD and live reload).
  ClipSource(Clip clip, const Skeleton& clipSkeleton, const Skeleton& model, std::string file);

  double length() const override { return clip_.length; }
  void pose(double t, std::vector<Transform>& local) override;
  HudInfo info(double t) const override;
  TimelineView timeline() const override;
  void configure(const PlaySettings& settings) override { settings_ = settings; }
  std::vector<std::string> watchedFiles() const override { return {file_}; }

 private:
  struct Binding {
    size_t track;      // index into clip_.tracks
    int bone;          // model bone index
    Transform source;  // bind pose of the bone in the clip's skeleton
  };
  Clip clip_;
  std::vector<Transform> modelBind_;
  std::vector<Binding> bindings_;
  std::string file_;
  PlaySettings settings_;
};

/// Reads the clip `name` from an OGRE skeleton XML file and binds it to `model`.
/// Throws hanim::InputError (file, rule "R11.1") when the file has no such animation, listing
/// the animations it has.
ClipSource loadClipSource(const std::string& skeletonFile, const std::string& name, const Skeleton& model);

}  // namespace hanim::viewer
