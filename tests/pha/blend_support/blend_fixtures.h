// Hand-made skeletons, clips and timelines for the blending tests (header-only, so the pha_tests
// glob needs no entry). Timelines are built directly (no parser/linker): each test states the
// exact layout it checks.
#pragma once

#include "core/clip.h"
#include "core/quaternion.h"
#include "core/skeleton.h"
#include "pha/timeline.h"

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hanim::blendtest {

constexpr double kPi = 3.14159265358979323846;
inline double deg(double r) { return r * 180.0 / kPi; }
inline float rad(double d) { return float(d * kPi / 180.0); }

inline glm::quat rotX(double degrees) { return quatFromAxisAngle(glm::vec3(1, 0, 0), rad(degrees)); }
inline glm::quat rotY(double degrees) { return quatFromAxisAngle(glm::vec3(0, 1, 0), rad(degrees)); }

/// humanoid_root > sacroiliac > l_hip > l_knee, sacroiliac > r_hip > r_knee,
/// humanoid_root > vl5 > skullbase, vl5 > l_shoulder > l_elbow, vl5 > r_shoulder > r_elbow.
/// Bind translations are non-zero (a figure about 1.7 m tall); bind rotations are identity (R3.3).
inline Skeleton smallSkeleton() {
  Skeleton s;
  auto add = [&](const char* name, int parent, glm::vec3 t) {
    Bone b;
    b.name = name;
    b.parent = parent;
    b.bind.translation = t;
    s.bones.push_back(b);
    return int(s.bones.size()) - 1;
  };
  const int root = add("humanoid_root", -1, {0.0f, 0.9f, 0.0f});
  const int sacro = add("sacroiliac", root, {0.0f, 0.0f, 0.0f});
  const int lhip = add("l_hip", sacro, {0.1f, -0.05f, 0.0f});
  add("l_knee", lhip, {0.0f, -0.4f, 0.0f});
  const int rhip = add("r_hip", sacro, {-0.1f, -0.05f, 0.0f});
  add("r_knee", rhip, {0.0f, -0.4f, 0.0f});
  const int vl5 = add("vl5", root, {0.0f, 0.1f, 0.0f});
  add("skullbase", vl5, {0.0f, 0.5f, 0.0f});
  const int ls = add("l_shoulder", vl5, {0.2f, 0.4f, 0.0f});
  add("l_elbow", ls, {0.0f, -0.3f, 0.0f});
  const int rs = add("r_shoulder", vl5, {-0.2f, 0.4f, 0.0f});
  add("r_elbow", rs, {0.0f, -0.3f, 0.0f});
  return s;
}

/// A track with rotation keys (degrees about X) at the given times, bind translation.
inline Track rotXTrack(const std::string& bone, const std::vector<std::pair<float, double>>& keys,
                       glm::vec3 translation = glm::vec3(0.0f)) {
  Track t;
  t.bone = bone;
  for (auto [time, d] : keys) {
    Key k;
    k.time = time;
    k.pose.translation = translation;
    k.pose.rotation = rotX(d);
    t.keys.push_back(k);
  }
  return t;
}

/// Builder of a Timeline without the parser: clips are added to one clip file; instances are laid
/// end to end on lane 0 (tickLength 1 s, so ticks == seconds) unless a parallel is added.
class TimelineBuilder {
 public:
  TimelineBuilder() {
    file_ = std::make_shared<SkeletonFile>();
    tl_.program = "test.pha";
    tl_.module = "Test";
    tl_.procedure = "main";
    tl_.tickLength = 1.0;
    tl_.procedures.push_back("Test.main");
    tl_.paths.push_back(pha::PathNode{});
    tl_.paths[0].procedure = 0;
    pha::Lane main;
    tl_.lanes.push_back(main);
  }
  /// Adds a clip to the library; returns its ClipRef index.
  uint32_t clip(Clip c) {
    clipsData_.push_back(std::move(c));
    return uint32_t(clipsData_.size() - 1);
  }
  /// Plays clip `c` for `seconds` after everything added so far (on `lane`), deciding the next
  /// boundary: nullopt = automatic (R4.10), 0 = none, > 0 = given. Returns the instance index.
  uint32_t play(uint32_t c, double seconds, std::optional<double> transition = std::nullopt, uint32_t lane = 0) {
    pha::ClipInstance in;
    in.start = laneEnd(lane);
    in.seconds = seconds;
    in.ticks = seconds;
    in.clip = c;
    in.path = 0;
    in.lane = lane;
    pha::CallSite cs;
    cs.file = "test.pha";
    cs.line = int(tl_.calls.size()) + 3;
    cs.column = 5;
    cs.callee = "Test.clip" + std::to_string(c);
    tl_.calls.push_back(cs);
    in.call = uint32_t(tl_.calls.size() - 1);
    in.transition.call = in.call;
    if (!transition) {
      in.transition.origin = pha::TransitionOrigin::Auto;
    } else if (*transition == 0.0) {
      in.transition.origin = pha::TransitionOrigin::None;
      in.transition.known = true;
    } else {
      in.transition.origin = pha::TransitionOrigin::Given;
      in.transition.known = true;
      in.transition.ticks = in.transition.seconds = in.transition.givenTicks = *transition;
    }
    const uint32_t previous = lastOfLane(lane);
    tl_.instances.push_back(in);
    const uint32_t id = uint32_t(tl_.instances.size() - 1);
    if (previous != pha::kNone) link(previous, id);
    if (lane < tl_.lanes.size()) {
      if (tl_.lanes[lane].first == pha::kNone) tl_.lanes[lane].first = id;
      tl_.lanes[lane].last = id;
    }
    if (lane == 0 && pendingParallelEnds_.size()) {  // clips after a parallel: every branch leads here
      for (uint32_t l : pendingParallelEnds_) link(tl_.lanes[l].last, id);
      pendingParallelEnds_.clear();
    }
    return id;
  }
  /// Opens a parallel at the current end of lane 0, lasting `seconds`; returns its index. Add
  /// branches with branch(), then play() on the returned lanes; close with endParallel().
  uint32_t parallel(double seconds) {
    pha::Parallel p;
    p.start = laneEnd(0);
    p.seconds = p.ticks = seconds;
    p.equalised = true;
    tl_.parallels.push_back(p);
    parallelOpen_ = uint32_t(tl_.parallels.size() - 1);
    return parallelOpen_;
  }
  uint32_t branch(std::vector<std::string> joints, double weight = -1.0) {
    pha::Lane l;
    l.parent = 0;
    l.parallel = parallelOpen_;
    l.branch = uint32_t(tl_.parallels[parallelOpen_].lanes.size());
    l.joints = std::move(joints);
    l.weight = weight;
    tl_.lanes.push_back(l);
    const uint32_t id = uint32_t(tl_.lanes.size() - 1);
    tl_.parallels[parallelOpen_].lanes.push_back(id);
    laneStart_.resize(tl_.lanes.size(), 0.0);
    laneStart_[id] = tl_.parallels[parallelOpen_].start;
    return id;
  }
  void endParallel() {
    const pha::Parallel& p = tl_.parallels[parallelOpen_];
    // The clip before the parallel leads into branch 0's first clip (timeline.h).
    const uint32_t before = lastOfLane(0);
    const uint32_t first0 = tl_.lanes[p.lanes[0]].first;
    if (before != pha::kNone) link(before, first0);
    pendingParallelEnds_ = p.lanes;
    mainEnd_ = p.start + p.seconds;
    afterParallel_ = true;
  }
  pha::Timeline build() {
    auto file = std::make_shared<SkeletonFile>();
    file->clips = clipsData_;
    pha::ClipFile cf;
    cf.module = "lib.Clips";
    cf.source = "lib/Clips.skeleton.xml";
    cf.path = "lib/Clips.skeleton.xml";
    cf.data = file;
    pha::Timeline tl = tl_;
    tl.files = {cf};
    tl.clips.clear();
    for (uint32_t i = 0; i < file->clips.size(); ++i) {
      pha::ClipRef r;
      r.name = "lib.Clips." + file->clips[i].name;
      r.file = 0;
      r.index = i;
      r.clip = &file->clips[i];
      r.length = file->clips[i].length;
      tl.clips.push_back(r);
    }
    for (auto& in : tl.instances) in.rate = tl.clips[in.clip].length / in.seconds;
    double end = 0.0;
    for (auto& in : tl.instances) end = std::max(end, in.start + in.seconds);
    for (auto& p : tl.parallels) end = std::max(end, p.start + p.seconds);
    tl.seconds = tl.ticks = end;
    // hasTransition: every instance with a successor (D6.2: not the last one of the program).
    for (auto& in : tl.instances) in.hasTransition = in.next != pha::kNone;
    return tl;
  }
  void setMode(int m) { tl_.mode = m; }

 private:
  double laneEnd(uint32_t lane) {
    if (lane == 0) {
      double e = afterParallel_ ? mainEnd_ : 0.0;
      for (auto& in : tl_.instances)
        if (in.lane == 0) e = std::max(e, in.start + in.seconds);
      return e;
    }
    double e = laneStart_[lane];
    for (auto& in : tl_.instances)
      if (in.lane == lane) e = std::max(e, in.start + in.seconds);
    return e;
  }
  uint32_t lastOfLane(uint32_t lane) {
    uint32_t r = pha::kNone;
    for (uint32_t i = 0; i < tl_.instances.size(); ++i)
      if (tl_.instances[i].lane == lane) r = i;
    if (lane == 0 && afterParallel_ && r != pha::kNone && tl_.instances[r].start < mainEnd_) return pha::kNone;
    return r;
  }
  void link(uint32_t a, uint32_t b) {
    if (a != pha::kNone && a != b) tl_.instances[a].next = b;
  }
  pha::Timeline tl_;
  std::shared_ptr<SkeletonFile> file_;
  std::vector<Clip> clipsData_;
  std::vector<double> laneStart_{0.0};
  uint32_t parallelOpen_ = 0;
  std::vector<uint32_t> pendingParallelEnds_;
  double mainEnd_ = 0.0;
  bool afterParallel_ = false;
};

/// The rotation angle (degrees, [0, 180]) of a quaternion.
inline double angleDeg(const glm::quat& q) { return deg(toAxisAngle(q).angle); }
/// The angle between two orientations, degrees.
inline double gapDeg(const glm::quat& a, const glm::quat& b) { return deg(angleBetween(a, b)); }

}  // namespace hanim::blendtest
