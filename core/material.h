// OGRE material scripts (.material): the subset the converter writes and the viewer reads — one
// technique, one pass, fixed-function lighting colours, optionally one texture unit.
//
// Written form (one block per material, in the given order, deterministic):
//   material NAME
//   {
//     technique
//     {
//       pass
//       {
//         ambient R G B
//         diffuse R G B A
//         specular R G B SHININESS
//         emissive R G B
//         [scene_blend alpha_blend
//          depth_write off]               (only when alpha < 1)
//         [texture_unit { texture FILE }]  (only when `texture` is not empty)
//       }
//     }
//   }
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace hanim {

struct Material {
  std::string name;          ///< OGRE material name; non-empty, no whitespace or braces
  glm::vec3 diffuse{0.8f};   ///< RGB in [0, 1]; X3D Material.diffuseColor (default 0.8)
  glm::vec3 ambient{0.16f};  ///< RGB in [0, 1]; X3D ambientIntensity * diffuseColor (default 0.2 * 0.8)
  glm::vec3 specular{0.0f};  ///< RGB in [0, 1]; X3D specularColor (default 0)
  float shininess = 25.6f;   ///< OGRE shininess exponent (0..128); X3D shininess (0..1) * 128, default 0.2 -> 25.6
  glm::vec3 emissive{0.0f};  ///< RGB in [0, 1]; X3D emissiveColor
  float alpha = 1.0f;        ///< opacity in [0, 1] = 1 - X3D transparency; < 1 turns on alpha blending
  std::string texture;       ///< texture file name as OGRE resolves it (usually the bare file name); "" = none
  bool operator==(const Material& o) const {
    return name == o.name && diffuse == o.diffuse && ambient == o.ambient && specular == o.specular &&
           shininess == o.shininess && emissive == o.emissive && alpha == o.alpha && texture == o.texture;
  }
};

/// Serialises materials as an OGRE .material script. Throws std::invalid_argument for an empty or
/// duplicate name, or a name or texture containing whitespace, quotes, braces or a newline (OGRE's
/// script lexer would split them), and for non-finite numbers.
std::string writeMaterialScript(const std::vector<Material>& materials);

/// Parses a .material script: every `material NAME { technique { pass { ... } } }` block; the
/// first pass of the first technique gives the colours; unknown attributes and nested blocks are
/// skipped; `material A : B` inheritance keeps only the name (no base lookup). Missing colour
/// components take Material's defaults; `diffuse vertexcolour` keeps the default. Throws
/// std::runtime_error with "NAME:LINE: message" on unbalanced braces or a malformed number.
std::vector<Material> readMaterialScript(std::string_view text, const std::string& name = "material");

}  // namespace hanim
