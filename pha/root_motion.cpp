#include "pha/root_motion.h"

#include <cmath>

namespace hanim::pha {

glm::quat yawOf(const glm::quat& q) {
  const float n = std::sqrt(q.w * q.w + q.y * q.y);
  if (n < 1e-6f) return glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  glm::quat t(q.w / n, 0.0f, q.y / n, 0.0f);
  return t.w < 0.0f ? -t : t;
}

float headingOf(const glm::quat& q) {
  const glm::vec3 f = yawOf(q) * glm::vec3(0.0f, 0.0f, 1.0f);  // +Z turned by the yaw
  return std::atan2(f.x, f.z);
}

RootFrame nextRootFrame(const RootEnds& clip, RootState& state, RootMotion mode) {
  RootFrame f;
  f.start = clip.first.translation;
  if (mode == RootMotion::Absolute || !state.started) {
    f.origin = f.start;  // the first clip keeps its own start; absolute: every clip does
  } else {
    f.origin = state.origin;
    f.turn = glm::normalize(state.heading * glm::conjugate(yawOf(clip.first.rotation)));
  }
  // Where this clip ends, in the accumulated frame: the next clip starts there.
  const Transform end = f.apply(clip.last);
  state.started = true;
  state.origin = end.translation;
  state.heading = yawOf(end.rotation);
  return f;
}

std::vector<RootFrame> accumulateRootMotion(const std::vector<RootEnds>& clips, RootMotion mode) {
  std::vector<RootFrame> frames;
  frames.reserve(clips.size());
  RootState state;
  for (const RootEnds& c : clips) frames.push_back(nextRootFrame(c, state, mode));
  return frames;
}

}  // namespace hanim::pha
