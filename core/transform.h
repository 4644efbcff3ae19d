// A bone's local transform and its model-space composition, exactly as OGRE 1.12 composes nodes
// (ogre-xml.md §5.1: no shear, scale inherited component-wise).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace hanim {

/// Translation, rotation and scale of a node relative to its parent.
struct Transform {
  glm::vec3 translation{0.0f};                 ///< metres, in the parent's frame
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  ///< unit quaternion (w, x, y, z)
  glm::vec3 scale{1.0f};                       ///< per-axis factor; 1 = none. Non-uniform scale under
                                               ///< rotated parents is composed as OGRE does (no shear)
  bool operator==(const Transform& o) const {
    return translation == o.translation && rotation == o.rotation && scale == o.scale;
  }
};

/// `parent` then `local` (OGRE's Node::updateFromParentImpl with inherited orientation and scale):
/// rotation = pR * R, scale = pS * S, translation = pR * (pS * T) + pT.
inline Transform compose(const Transform& parent, const Transform& local) {
  Transform r;
  r.rotation = parent.rotation * local.rotation;
  r.scale = parent.scale * local.scale;
  r.translation = parent.rotation * (parent.scale * local.translation) + parent.translation;
  return r;
}

/// The 4x4 matrix T * R * S of a transform.
glm::mat4 toMatrix(const Transform& t);

}  // namespace hanim
