#include "viewer/pha_source.h"

#include "viewer/viewer.h"

#include <stdexcept>

#include "pha/blender.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "pha/retarget.h"
#include "pha/skinning_matrices.h"
#include "viewer/program_lanes.h"
#include "viewer/x3d_clip_tool.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace hanim::viewer {

namespace {

pha::BlendSettings blendSettings(const PlaySettings& s) {
  pha::BlendSettings p = s.blend;
  p.mode = pha::BlendMode(std::clamp(s.blendMode, 1, 3));
  p.interpolation.rotation =
      s.interpolation.slerp ? pha::RotationInterpolation::Slerp : pha::RotationInterpolation::Nlerp;
  p.interpolation.translation =
      s.interpolation.spline ? pha::TranslationInterpolation::Spline : pha::TranslationInterpolation::Linear;
  p.transitions = s.transitions;
  return p;
}

class PhaSource : public AnimationSource {
 public:
  PhaSource(pha::Program program, pha::Timeline timeline, const Skeleton& skeleton, const PlaySettings& settings,
            std::shared_ptr<PhaSourceCache> cache)
      : program_(std::move(program)), timeline_(std::move(timeline)), skeleton_(skeleton), cache_(std::move(cache)) {
    configure(settings);
  }

  double length() const override { return blender_->duration(); }

  void pose(double t, std::vector<Transform>& local) override {
    local.resize(blender_->boneCount());
    blender_->pose(t, local.data());
    retarget_->apply(local.data(), local.size());  // R3.7: the model keeps its proportions
  }

  // pose() in the blender's SoA form, composed and turned into skinning matrices four bones at a
  // time, the matrices written straight into the figure's uniform buffer.
  bool skinningMatrices(double t, glm::mat4* palette, std::vector<Transform>& model) override {
    const pha::SkeletonLayout& layout = blender_->layout();
    blender_->pose(t, local_);
    retarget_->apply(layout, local_);  // R3.7, as in pose()
    model_.resize(local_.size());
    layout.localToModel(local_, model_);
    skinning_.write(model_, palette);
    model.resize(blender_->boneCount());
    layout.fromSoa(model_, model.data());
    return true;
  }

  HudInfo info(double t) const override {
    HudInfo h;
    h.program = timeline_.program;
    h.procedure = timeline_.procedure;
    h.tickLength = timeline_.tickLength;
    h.tick = timeline_.tickLength > 0.0 ? t / timeline_.tickLength : 0.0;
    for (const uint32_t lane : lanes_->playingLanes(t)) {
      bool held = false;
      const uint32_t i = lanes_->instanceAt(lane, t, &held);
      if (i == pha::kNone) continue;
      HudClip c;
      if (lane != 0 && lane < timeline_.lanes.size()) {
        const pha::Lane& l = timeline_.lanes[lane];
        c.branch = int(l.branch) + 1;
        for (const std::string& j : l.joints) c.joints += (c.joints.empty() ? "" : " ") + j;
      }
      c.clip = timeline_.refOf(timeline_.instances[i]).name;
      // its call path, each procedure with the arguments it was expanded with (R10.14)
      for (const uint32_t n : timeline_.pathNodesOf(timeline_.instances[i])) {
        const std::string args = timeline_.argumentsText(n);
        c.path.push_back(timeline_.procedures[timeline_.paths[n].procedure] + (args.empty() ? "" : "(" + args + ")"));
      }
      c.held = held;
      h.playing.push_back(std::move(c));
    }
    for (const pha::TransitionInfo& tr : blender_->transitions()) {
      if (tr.seconds <= 0.0 || t < tr.begin || t > tr.end) continue;
      auto nameOf = [&](uint32_t inst) {
        if (inst == pha::kNone) return std::string("(hold)");
        const std::string& n = timeline_.refOf(timeline_.instances[inst]).name;
        const size_t dot = n.rfind('.');
        return dot == std::string::npos ? n : n.substr(dot + 1);
      };
      const std::string branch = tr.lane && tr.lane < timeline_.lanes.size()
                                     ? "branch " + std::to_string(timeline_.lanes[tr.lane].branch + 1) + ": "
                                     : std::string();
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s%s -> %s  %.0f%%  (%.2f s, %s)", branch.c_str(), nameOf(tr.from).c_str(),
                    nameOf(tr.to).c_str(), 100.0 * (t - tr.begin) / tr.seconds, tr.seconds, pha::originName(tr.origin));
      h.transitions.push_back(buf);
    }
    return h;
  }

  TimelineView timeline() const override {
    TimelineView v;
    const std::vector<int>& rows = lanes_->rows();
    for (uint32_t i = 0; i < timeline_.instances.size(); ++i) {
      const uint32_t lane = timeline_.instances[i].lane;
      const double s = blender_->instanceStart(i);
      v.clips.push_back({s, s + blender_->instanceSeconds(i), timeline_.refOf(timeline_.instances[i]).name,
                         lane < rows.size() ? rows[lane] : 0, int(lane)});
    }
    for (const pha::TransitionInfo& tr : blender_->transitions())
      if (tr.seconds > 0.0) v.transitions.push_back({tr.begin, tr.end, tr.lane < rows.size() ? rows[tr.lane] : 0});
    return v;
  }

  void configure(const PlaySettings& settings) override {
    lanes_.reset();
    pha::BlendSettings b = blendSettings(settings);
    if (cache_) b.clipCache = cache_->bindings(skeleton_, b.rotationKeys);
    blender_ = std::make_unique<pha::Blender>(timeline_, skeleton_, b);
    retarget_ = std::make_unique<pha::Retarget>(timeline_, skeleton_, blender_->rootBone());
    lanes_ = std::make_unique<ProgramLanes>(timeline_, *blender_);
    skinning_ = pha::SkinningMatrices(blender_->layout(), skeleton_);
  }

  std::vector<std::string> watchedFiles() const override {
    std::vector<std::string> f;
    for (const pha::Module& m : program_.modules) f.push_back(m.path);
    for (const pha::LoadedClipFile& c : program_.clipFiles) f.push_back(c.path);
    return f;
  }

 private:
  pha::Program program_;
  pha::Timeline timeline_;
  Skeleton skeleton_;
  std::shared_ptr<PhaSourceCache> cache_;  // null = the blender binds its own clips
  std::unique_ptr<pha::Blender> blender_;
  std::unique_ptr<pha::Retarget> retarget_;
  std::unique_ptr<ProgramLanes> lanes_;  // refers to timeline_ and *blender_
  pha::SoaPose local_, model_;           // the last pose, local and model space
  pha::SkinningMatrices skinning_;
};

}  // namespace

std::shared_ptr<pha::BoundClipCache> PhaSourceCache::bindings(const Skeleton& skeleton, pha::RotationKeys keys) {
  for (const auto& b : bound_)
    if (b->rotationKeys() == keys && pha::sameSkeleton(b->skeleton(), skeleton)) return b;
  bound_.push_back(std::make_shared<pha::BoundClipCache>(skeleton, keys));
  return bound_.back();
}

size_t PhaSourceCache::dropUnused() {
  size_t n = 0;
  for (const auto& b : bound_) n += b->dropUnused();
  return n;
}

std::unique_ptr<AnimationSource> makePhaSource(const PhaProgramSpec& spec, const Skeleton& skeleton,
                                               const PlaySettings& settings, Diagnostics* report) {
  Diagnostics diags;
  pha::LoadOptions lo;
  lo.root = spec.root;
  lo.x3dClips = x3dClipTool(std::cerr, &skeleton);  // .bvh captures retargeted onto it
  lo.files = spec.files;
  lo.clipCache = spec.cache ? &spec.cache->clipFiles : nullptr;
  pha::Program program;
  try {
    program = pha::loadProgram(spec.file, lo, diags);
  } catch (const pha::UnreadableInput& e) {
    diags.error(spec.file, 0, 0, e.what(), "io");
    throw SourceError(diags);
  }
  pha::LinkOptions opt;
  opt.procedure = spec.procedure.empty() ? "main" : spec.procedure;
  opt.mode = std::clamp(settings.blendMode, 1, 3);
  opt.limits = spec.limits;
  opt.arguments = spec.arguments;
  std::optional<pha::Timeline> tl;
  if (!diags.hasErrors()) tl = pha::link(program, opt, diags);
  if (!tl || diags.hasErrors()) throw SourceError(diags);
  auto source = std::make_unique<PhaSource>(std::move(program), std::move(*tl), skeleton, settings, spec.cache);
  if (report) report->items.insert(report->items.end(), diags.items.begin(), diags.items.end());
  return source;
}

}  // namespace hanim::viewer
