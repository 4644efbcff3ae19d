// The mesh of a humanoid: segment (and site) shapes rigidly weighted to their joint, skin shapes
// weighted by the joints' skinCoordIndex/skinCoordWeight, all placed in OGRE model space in the
// bind pose; one submesh per distinct material (the X3D Material's values and texture). Bone
// indices are joint indices (Humanoid::joints) and materials are unnamed: the stylesheets name the
// bones and the materials, and the conversion maps both (conversion.h).
#pragma once

#include "converters/x3d/humanoid.h"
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

/// A Shape that became triangles, and where it is in the humanoid.
struct ShapeUse {
  const Node* owner = nullptr;  ///< the Segment, Site or Joint it lies below, or the humanoid (skin)
  const Node* shape = nullptr;
  size_t submesh = 0;
};

/// A Shape that gave no triangles: `rule` names the diagnostic that says why ("mesh.ignored": not
/// a surface), "" when there was nothing to convert (no geometry, or geometry without faces).
struct SkippedShape {
  const Node* owner = nullptr;
  const Node* shape = nullptr;
  std::string rule;
};

struct MeshBuild {
  Mesh mesh;                          ///< assignments name joints; submesh materials are empty
  std::vector<Material> materials;    ///< one per submesh, same order, names empty
  std::vector<ShapeUse> shapes;       ///< every Shape that gave triangles, in the order they were read
  std::vector<SkippedShape> skipped;  ///< every Shape that gave none
  /// Per submesh: what limiting each vertex to 4 weights did (for the rule "skin.limit").
  std::vector<WeightReport> weightLimits;
  /// Material::texture (a bare file name) -> the image file's path as found next to the X3D file;
  /// the first file found wins when two folders hold images of the same name.
  std::map<std::string, std::string> textureFiles;
  size_t triangles = 0;
};

/// How shapes are read.
struct MeshOptions {
  int primitiveSegments = 24;  ///< divisions around Sphere/Cylinder/Cone (>= 3)
  /// Texture files must lie inside this folder once symlinks are resolved ("" = the folder of the
  /// file that names them).
  std::string confineTo;
};

/// Builds the mesh. Geometry problems (bad indices, unknown node types, missing textures, skin
/// weight problems) are warnings naming the node or joint; never throws on bad indices (malformed
/// numbers still throw InputError from the field parsers).
MeshBuild buildHumanoidMesh(const Humanoid& humanoid, const BindFrames& frames, const MeshOptions& options,
                            Diagnostics& diags);

}  // namespace hanim::x3d
