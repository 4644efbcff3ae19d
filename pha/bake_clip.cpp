#include "pha/bake_clip.h"

#include "core/quaternion.h"
#include "pha/retarget.h"

#include <algorithm>
#include <cmath>

namespace hanim::pha {

std::vector<double> bakeKeyTimes(const Blender& blender, const Timeline& tl, const BakeOptions& o) {
  const double end = blender.duration();
  std::vector<double> t{0.0, end};
  if (o.fps > 0.0) {
    const long n = long(std::floor(end * o.fps + 1e-9));
    for (long i = 0; i <= n; ++i) t.push_back(double(i) / o.fps);
  } else {
    for (uint32_t i = 0; i < tl.instances.size(); ++i) {
      const ClipInstance& in = tl.instances[i];
      const double start = blender.instanceStart(i), len = blender.instanceSeconds(i);
      const double rate = len > 0.0 ? tl.clips[in.clip].length / len : 0.0;
      t.push_back(start);
      t.push_back(start + len);
      const Clip& c = *tl.clips[in.clip].clip;
      if (rate > 0.0)
        for (const Track& tr : c.tracks)
          for (const Key& k : tr.keys) {
            const double pt = start + double(k.time) / rate;
            if (pt >= start && pt <= start + len) t.push_back(pt);
          }
    }
    const double step = 1.0 / (o.windowFps > 0.0 ? o.windowFps : 60.0);
    for (const TransitionInfo& w : blender.transitions()) {
      if (!(w.seconds > 0.0)) continue;
      t.push_back(w.begin);
      t.push_back(w.end);
      t.push_back(w.joint);
      const int n = int(std::ceil(w.seconds / step));
      for (int i = 1; i < n; ++i) t.push_back(w.begin + w.seconds * i / n);
    }
  }
  for (double& v : t) v = std::clamp(v, 0.0, end);
  std::sort(t.begin(), t.end());
  std::vector<double> out;
  for (double v : t)
    if (out.empty() || v - out.back() > 1e-6) out.push_back(v);
  if (out.size() > 1 && end - out.back() <= 1e-6) out.back() = end;
  return out;
}

Clip bakeClip(Blender& blender, const Timeline& tl, const BakeOptions& o) {
  const Skeleton& s = blender.skeleton();
  std::vector<uint8_t> animated(s.bones.size(), 0);
  for (const ClipRef& r : tl.clips)
    for (const Track& tr : r.clip->tracks) {
      const int b = s.find(tr.bone);
      if (b >= 0 && !tr.keys.empty()) animated[size_t(b)] = 1;
    }
  if (blender.rootBone() >= 0 && blender.settings().rootMotion == RootMotion::Accumulate)
    animated[size_t(blender.rootBone())] = 1;
  Clip c;
  c.name = o.name.empty() ? tl.procedure : o.name;
  c.length = float(blender.duration());
  for (size_t b = 0; b < s.bones.size(); ++b)
    if (animated[b]) {
      Track t;
      t.bone = s.bones[b].name;
      c.tracks.push_back(t);
    }
  const Retarget retarget(tl, s, blender.rootBone());  // R3.7: the model keeps its proportions
  Pose pose;
  for (double t : bakeKeyTimes(blender, tl, o)) {
    blender.pose(t, pose);
    retarget.apply(pose.data(), pose.size());
    size_t k = 0;
    for (size_t b = 0; b < s.bones.size(); ++b)
      if (animated[b]) {
        Key key;
        key.time = float(t);
        key.pose = pose[b];
        c.tracks[k++].keys.push_back(key);
      }
  }
  for (Track& tr : c.tracks) {
    std::vector<glm::quat> q;
    for (const Key& k : tr.keys) q.push_back(k.pose.rotation);
    makeHemisphereContinuous(q);  // R7.8 in the output too: readers interpolate naively
    for (size_t i = 0; i < q.size(); ++i) tr.keys[i].pose.rotation = q[i];
  }
  return c;
}

}  // namespace hanim::pha
