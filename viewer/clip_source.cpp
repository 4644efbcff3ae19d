#include "viewer/clip_source.h"

#include "core/ogre_xml.h"

#include <algorithm>
#include <cstdio>

namespace hanim::viewer {

std::string Interpolation::label() const {
  return std::string(slerp ? "SLERP" : "LERP") + "/" + (spline ? "spline" : "linear");
}

ClipSource::ClipSource(Clip clip, const Skeleton& clipSkeleton, const Skeleton& model, std::string file)
    : clip_(std::move(clip)), modelBind_(model.bindLocal()), file_(std::move(file)) {
  for (size_t i = 0; i < clip_.tracks.size(); ++i) {
    const Track& tr = clip_.tracks[i];
    const int bone = model.find(tr.bone);
    if (bone < 0 || tr.keys.empty()) continue;
    const int src = clipSkeleton.find(tr.bone);
    // a track whose bone is not in its own skeleton: take the keys as the model's own
    bindings_.push_back({i, bone, src >= 0 ? clipSkeleton.bones[size_t(src)].bind : model.bones[size_t(bone)].bind});
  }
}

void ClipSource::pose(double t, std::vector<Transform>& local) {
  local = modelBind_;
  const float ft = float(std::clamp(t, 0.0, double(clip_.length)));
  for (const Binding& b : bindings_) {
    const Transform k = sampleTrack(clip_.tracks[b.track], ft, settings_.interpolation.slerp);
    const Transform& m = modelBind_[size_t(b.bone)];
    Transform& out = local[size_t(b.bone)];
    out.translation = m.translation + (k.translation - b.source.translation);
    out.rotation = glm::normalize(m.rotation * glm::inverse(b.source.rotation) * k.rotation);
    out.scale = m.scale * (k.scale / b.source.scale);
  }
}

HudInfo ClipSource::info(double t) const {
  HudInfo h;
  h.program = file_;
  h.playing.push_back({0, "", clip_.name, {}, false});
  h.tick = std::clamp(t, 0.0, double(clip_.length));
  return h;
}

TimelineView ClipSource::timeline() const {
  TimelineView v;
  v.clips.push_back({0.0, double(clip_.length), clip_.name});
  return v;
}

ClipSource loadClipSource(const std::string& skeletonFile, const std::string& name, const Skeleton& model) {
  SkeletonFile f = readSkeletonXmlFile(skeletonFile);
  for (Clip& c : f.clips)
    if (c.name == name) return ClipSource(std::move(c), f.skeleton, model, skeletonFile);
  std::string have;
  for (const Clip& c : f.clips) have += (have.empty() ? "" : ", ") + c.name;
  throw InputError(skeletonFile, 0, 0,
                   "no animation named '" + name + "' (it has: " + (have.empty() ? "none" : have) + ")", "R11.1");
}

}  // namespace hanim::viewer
