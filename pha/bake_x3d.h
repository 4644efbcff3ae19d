// `pha bake --format x3d`: the model's own H-Anim 2.0 humanoid performing the baked clip, in an X3D
// 4.0 scene written by core's X3D writer (core/x3d_writer.h):
// - the skeleton's joints, nested as in the skeleton (names as the bones, DEF hanim_NAME, center =
//   the bone's model-space bind position, rotation 0 0 1 0 in the default pose, R3.3), each
//   standard joint with its standard segment, the `joints` list, no sites; named after the model;
//   loa = the highest LOA whose joints are all present (jointsAtLoa), or -1 (no claim) when some
//   joint belongs to a higher LOA than that;
// - with a mesh: the mesh as the skin, one Shape per submesh (its .material's colours as an X3D
//   Material, an ImageTexture and the texture coordinates when a texture URL is given for it),
//   one Coordinate and Normal for all submeshes, skinCoordIndex/skinCoordWeight per joint from the
//   bone assignments (at most 4 per vertex, in thousandths summing to 1; a vertex without any
//   follows the lowest bone its geometry uses, as OGRE does);
//   without a mesh: a mannequin, one simple shape per segment (a sphere at the joint and a
//   cylinder to each child joint, a larger sphere for a joint without children);
// - one looping TimeSensor (DEF = the clip's name), an OrientationInterpolator per animated joint
//   and a PositionInterpolator for the root only (R3.7), ROUTEd to the joints' rotation /
//   translation: the "compiled" animation of pha-spec §2;
// - a Viewpoint "Follow" (bound first) that the same TimeSensor moves along the root's horizontal
//   path at a fixed offset (in front of the figure, a little to its left and above, far enough
//   for the whole figure to fit a 45 degree view), looking at the figure's middle; the static
//   "Front" viewpoint follows it.
//
// Mapping: a bone's local pose L relative to its parent becomes the X3D joint fields that give
// the same deformation relative to the bind pose: with B the model bind transforms,
// D = B(parent) * L * B(joint)^-1; rotation = rotation of D, translation = t(D) - c + R(D) c
// (c = center). With identity bind rotations this is simply rotation = L's rotation, translation =
// L's translation minus the bind offset. Scale is not written (clips rotate, R3.7). A joint other
// than a root whose translation exceeds kX3dJointTranslationTolerance at some key is reported
// ("anim.translation", naming the joint) and written without it.
#pragma once

#include "core/clip.h"
#include "core/diagnostics.h"
#include "core/material.h"
#include "core/mesh.h"
#include "core/skeleton.h"

#include <map>
#include <string>
#include <vector>

namespace hanim::pha {

/// Metres: a baked translation of a non-root joint up to this is float noise of the bind-pose
/// arithmetic (about 1e-7 m for a 2 m figure) and is left out silently; above it, with a warning.
constexpr double kX3dJointTranslationTolerance = 1e-4;

/// What the X3D bake draws. Pointers are borrowed and must outlive bakeX3d().
struct X3dBakeModel {
  std::string name;                    ///< the humanoid's name (the model file's stem); made XML-safe
  const Skeleton* skeleton = nullptr;  ///< required, valid (Skeleton::validate() passes)
  const Mesh* mesh = nullptr;          ///< the skin (bone indices refer to `skeleton`); null = a mannequin
  /// Materials matched to SubMesh::material by name; null or no match = a grey default Material.
  const std::vector<Material>* materials = nullptr;
  /// ImageTexture url entries by Material::texture (relative to the X3D file); a texture without an
  /// entry is not drawn.
  std::map<std::string, std::vector<std::string>> textureUrls;
  std::string program;          ///< the program's name, for the title ("" = none)
  std::string diagnosticsFile;  ///< the file warnings name (the program); "" = none
};

/// The X3D document text. Deterministic (positions with 6 decimals, rotations and key fractions
/// with 7). Joint names are made XML-safe (characters other than letters, digits, '_' and '-'
/// become '_'). Warnings ("anim.translation") go to `report` when given. Throws
/// std::invalid_argument on a bone index out of range or a baked clip whose tracks do not share
/// their key times.
std::string bakeX3d(const X3dBakeModel& model, const Clip& baked, Diagnostics* report = nullptr);

/// The mannequin bake of a skeleton alone (bakeX3d with no mesh), named `humanoidName`.
std::string bakeX3d(const Skeleton& skeleton, const Clip& baked, const std::string& humanoidName);

/// The X3D joint fields for one local pose (the mapping above); exposed for tests.
struct X3dJointPose {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
};
X3dJointPose x3dJointPose(const Transform& parentBindModel, const Transform& local, const Transform& bindModel);

}  // namespace hanim::pha
