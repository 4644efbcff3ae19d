// Root motion (pha-spec §8, Extension): the root's horizontal translation (X, Z) and its yaw
// accumulate along a sequence of clips, so a repeated walk walks on instead of jumping back and a
// turn changes the direction of every later step. Height (Y) and pitch/roll stay absolute.
#pragma once

#include "core/transform.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <string>
#include <vector>

namespace hanim::pha {

/// Configuration `rootMotion`: "accumulate" (default) or "absolute" (off).
enum class RootMotion { Accumulate, Absolute };

/// The yaw part of a rotation: its twist about +Y (swing-twist decomposition), a unit quaternion
/// about the Y axis. A rotation whose twist is undefined (a half turn about a horizontal axis)
/// gives the identity.
glm::quat yawOf(const glm::quat& q);

/// The heading of a rotation in radians about +Y measured from +Z (§8 Decision), in (-pi, pi].
float headingOf(const glm::quat& q);

/// The rigid horizontal move applied to one clip instance's root track (§8 Decisions):
///   translation' = origin + turn * (translation - start) in X and Z, translation.y kept;
///   rotation'    = turn * rotation.
/// `start` is the root translation at the clip's time 0 (D7.4); `turn` is a yaw about +Y equal
/// to (heading reached so far) * yaw(first key)^-1, so each clip's displacement relative to its
/// first key is turned by the heading reached so far. The identity frame leaves the root alone.
struct RootFrame {
  glm::vec3 origin{0.0f};                  ///< where this clip's root starts, metres (only X and Z are used)
  glm::vec3 start{0.0f};                   ///< the clip's own root translation at time 0 (only X and Z are used)
  glm::quat turn{1.0f, 0.0f, 0.0f, 0.0f};  ///< yaw about +Y applied to displacement and rotation

  Transform apply(const Transform& root) const {
    Transform r = root;
    glm::vec3 d = root.translation - start;
    d.y = 0.0f;
    d = turn * d;
    r.translation = glm::vec3(origin.x + d.x, root.translation.y, origin.z + d.z);
    r.rotation = turn * root.rotation;
    return r;
  }
};

/// The first and last root poses of each clip instance in sequence order (D7.4 poses, before
/// root motion). A clip with no root track passes the root's bind pose for both (§8: it leaves
/// the root where it was).
struct RootEnds {
  Transform first, last;
};

/// The accumulated position and heading reached so far along a sequence (§8).
struct RootState {
  bool started = false;                       ///< false before the first clip (which keeps its own start)
  glm::vec3 origin{0.0f};                     ///< where the previous clip ended (X, Z used), metres
  glm::quat heading{1.0f, 0.0f, 0.0f, 0.0f};  ///< yaw reached so far (about +Y)
};

/// The frame of the next clip of a sequence given the state reached so far, and the state after
/// it (where it ends, turned). RootMotion::Absolute returns the identity frame and leaves the
/// state's position at the clip's own end.
RootFrame nextRootFrame(const RootEnds& clip, RootState& state, RootMotion mode);

/// One RootFrame per clip instance: the first keeps its own start (origin = its start, no turn);
/// each later one starts where the previous ended, turned by the heading reached so far.
/// RootMotion::Absolute gives identity frames (origin = start, turn = identity).
std::vector<RootFrame> accumulateRootMotion(const std::vector<RootEnds>& clips, RootMotion mode);

}  // namespace hanim::pha
