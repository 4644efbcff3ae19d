// Loads a converted humanoid for the viewer: OGRE .mesh.xml, the .skeleton.xml it links to, and
// the .material scripts found beside it and in the resource folders (R11.1, R11.4).
#pragma once

#include "core/diagnostics.h"
#include "core/material_library.h"
#include "core/mesh.h"
#include "core/ogre_xml.h"

#include <string>
#include <vector>

namespace hanim::viewer {

struct ViewerModel {
  std::string meshFile;      ///< the .mesh.xml as opened
  std::string skeletonFile;  ///< the .skeleton.xml as opened; "" for a mesh without skeleton link
  Mesh mesh;
  SkeletonFile skeleton;  ///< the base skeleton (and the animations it carries, for --clip)
  MaterialLibrary materials;
};

/// Finds `name` (a file name without folder, R11.4 `model`) in `dirs`, first match wins;
/// returns "" when none has it.
std::string findInDirs(const std::string& name, const std::vector<std::string>& dirs);

/// Loads the model `meshPath`. The skeleton named by the mesh's skeletonlink ("Jin.skeleton")
/// is looked up as "Jin.skeleton.xml" (then the link as written) beside the mesh, then in
/// `resourceDirs`. Materials: every .material file beside the mesh and in `resourceDirs`.
/// Throws hanim::InputError for an unreadable or invalid mesh or skeleton, a binary OGRE .mesh
/// (no reader: convert with `OgreXMLConverter` to .mesh.xml), or a missing linked skeleton.
/// Warnings (material problems) go to `report`.
ViewerModel loadModel(const std::string& meshPath, const std::vector<std::string>& resourceDirs, Diagnostics& report);

/// pha-view's `--model FILE`: an OGRE XML mesh, a binary OGRE .mesh or an X3D humanoid, the last
/// two converted to OGRE XML first (core/model_input.h; X3D by running x3d2ogre,
/// viewer/x3d_clip_tool.h, whose diagnostics go to stderr), then loadModel with `resourceDirs`
/// (for a converted model its source folder first, for its materials and textures). Throws what
/// those throw.
ViewerModel loadAnyModel(const std::string& model, const std::vector<std::string>& resourceDirs, Diagnostics& report);

}  // namespace hanim::viewer
