// The OGRE material scripts (.material) a model's submeshes name: colours and a texture.
//
// The viewer needs only what it can show: the first pass of the first technique, its ambient /
// diffuse / specular / emissive colours and the first texture_unit's texture file. Everything else
// in the script (shaders, scene blending, further passes) is skipped by brace matching.
// (core/material.h, the converter's own reader, replaces this once it exists; see docs/viewer.md.)
#pragma once

#include "core/diagnostics.h"

#include <glm/glm.hpp>

#include <map>
#include <string>
#include <vector>

namespace hanim::viewer {

struct ViewerMaterial {
  std::string name;
  glm::vec4 ambient{1.0f};                     ///< RGBA in [0,1]; OGRE default 1 1 1 1
  glm::vec4 diffuse{1.0f};                     ///< RGBA in [0,1]; OGRE default 1 1 1 1
  glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};  ///< RGBA; OGRE default 0 0 0 0 (alpha kept 1)
  float shininess = 0.0f;                      ///< specular exponent (the 5th number of `specular`)
  glm::vec4 emissive{0.0f, 0.0f, 0.0f, 1.0f};
  /// OGRE `cull_hardware` of the pass: "clockwise" (the default: back faces of counter-clockwise
  /// triangles are not drawn), "anticlockwise" (front faces are not drawn) or "none".
  std::string cullHardware = "clockwise";
  std::string texture;    ///< texture file as written (relative to the script); "" = none
  std::string scriptDir;  ///< folder of the .material file, for resolving `texture`
  std::string file;       ///< the .material file and line, for messages
  int line = 0;
};

class MaterialLibrary {
 public:
  /// Parses one .material script. Problems (unbalanced braces, bad numbers) are reported as
  /// warnings in `report` with file:line and the material is kept with what was read; a material
  /// defined twice keeps the first definition (OGRE refuses the second) with a warning.
  void loadScript(const std::string& path, Diagnostics& report);
  /// Loads every *.material file of a folder (sorted by name, for deterministic results).
  void loadFolder(const std::string& dir, Diagnostics& report);
  /// The material, or null.
  const ViewerMaterial* find(const std::string& name) const;
  size_t size() const { return materials_.size(); }

 private:
  std::map<std::string, ViewerMaterial> materials_;
};

}  // namespace hanim::viewer
