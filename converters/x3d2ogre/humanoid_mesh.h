// The mesh of a humanoid: segment (and site) shapes rigidly weighted to their joint, skin shapes
// weighted by the joints' skinCoordIndex/skinCoordWeight, all placed in OGRE model space in the
// bind pose; one submesh and one material per distinct X3D Appearance.
#pragma once

#include "converters/x3d/humanoid.h"
#include "converters/x3d2ogre/conversion.h"
#include "core/material.h"
#include "core/mesh.h"

#include <glm/glm.hpp>

#include <map>
#include <string>
#include <vector>

namespace hanim::x3d {

/// Where the joints are in the bind pose (bone i = joint i).
struct BindFrames {
  /// Per joint: model-space matrix of the joint's children frame in the bind pose (the frame its
  /// Segment shapes are written in): the bone's bind model transform times T(-center).
  std::vector<glm::dmat4> jointChildFrame;
  glm::dmat4 humanoid{1.0};  ///< humanoid frame -> model space (the HAnimHumanoid transform)
  int rootBone = 0;          ///< bone that takes unweighted skin vertices and rigid skin shapes
};

struct MeshBuild {
  Mesh mesh;
  std::vector<Material> materials;  ///< one per submesh, same order
  /// Material::texture (a bare file name) -> the image file's path as found next to the X3D file;
  /// the first file found wins when two folders hold images of the same name.
  std::map<std::string, std::string> textureFiles;
  size_t triangles = 0;
};

/// Builds the mesh. Geometry problems (bad indices, unknown node types, missing textures, skin
/// weight problems) are warnings naming the node or joint; never throws on bad indices (malformed
/// numbers still throw InputError from the field parsers).
MeshBuild buildHumanoidMesh(const Humanoid& humanoid, const BindFrames& frames, const std::string& baseName,
                            const ConvertOptions& options, Diagnostics& diags);

}  // namespace hanim::x3d
