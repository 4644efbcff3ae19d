// OGRE material scripts (.material): the subset the converter writes and the viewer reads — one
// technique, one pass, fixed-function lighting colours, face culling, optionally one texture unit.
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
//         [cull_hardware anticlockwise|none]  (only when not the default clockwise)
//         [scene_blend alpha_blend
//          depth_write off]                    (only when alpha < 1)
//         [texture_unit { texture FILE }]       (only when `texture` is not empty)
//       }
//     }
//   }
//
// Read: any script OGRE accepts, taking from each material what the fields below hold (the first
// pass of the first technique); everything else (shaders, further passes, scene blending, texture
// unit settings) is skipped by brace matching.
#pragma once

#include "core/diagnostics.h"

#include <glm/glm.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace hanim {

/// OGRE `cull_hardware` of a pass: which triangles are not drawn, by their winding on screen.
enum class CullHardware {
  Clockwise,      ///< OGRE's default: clockwise ones, the back faces of counter-clockwise meshes
  Anticlockwise,  ///< anticlockwise ones, the front faces
  None,           ///< none: both sides are drawn
};

/// One material. The defaults are X3D's (what the converter writes for a Material node with no
/// fields); ogrePassDefaults() gives what OGRE draws for a pass that sets nothing.
struct Material {
  std::string name;          ///< OGRE material name; non-empty, no whitespace or braces
  glm::vec3 diffuse{0.8f};   ///< RGB in [0, 1]; X3D Material.diffuseColor (default 0.8)
  glm::vec3 ambient{0.16f};  ///< RGB in [0, 1]; X3D ambientIntensity * diffuseColor (default 0.2 * 0.8)
  glm::vec3 specular{0.0f};  ///< RGB in [0, 1]; X3D specularColor (default 0)
  float shininess = 25.6f;   ///< OGRE shininess exponent (0..128); X3D shininess (0..1) * 128, default 0.2 -> 25.6
  glm::vec3 emissive{0.0f};  ///< RGB in [0, 1]; X3D emissiveColor
  float alpha =
      1.0f;  ///< opacity in [0, 1] = 1 - X3D transparency (the 4th number of `diffuse`); < 1 turns on alpha blending
  std::string texture;  ///< texture file name as written, relative to the script's folder (usually the bare file name);
                        ///< "" = none
  CullHardware cullHardware = CullHardware::Clockwise;  ///< the faces not drawn; written only when not Clockwise
  /// Line of `material NAME` in the script it was read from (1-based), for messages; 0 = not read
  /// from a script. Where a material was written, not what it is: operator== ignores it.
  int line = 0;

  bool operator==(const Material& o) const {
    return name == o.name && diffuse == o.diffuse && ambient == o.ambient && specular == o.specular &&
           shininess == o.shininess && emissive == o.emissive && alpha == o.alpha && texture == o.texture &&
           cullHardware == o.cullHardware;
  }
};

/// What OGRE 1.12 draws for a pass whose script sets nothing (OGRE's Pass defaults): ambient and
/// diffuse 1 1 1, specular and emissive 0 0 0, shininess 0, alpha 1, no texture, culling
/// clockwise; name "" and line 0.
Material ogrePassDefaults();

/// Serialises materials as an OGRE .material script. Throws std::invalid_argument for an empty or
/// duplicate name, or a name or texture containing whitespace, quotes, braces or a newline (OGRE's
/// script lexer would split them), and for non-finite numbers.
std::string writeMaterialScript(const std::vector<Material>& materials);

/// Reads a .material script (`file` names it in messages), recovering from every problem.
///
/// Each `material NAME [: BASE] { ... }` block gives one Material, in script order (a name given
/// twice gives two; the caller decides which counts). Each starts as `defaults` (name and line
/// replaced) and takes from the first pass of the first technique:
///   - `ambient`, `diffuse`, `emissive` (or `self_illumination`): R G B [A], each a number (no
///     range check; OGRE clamps when it draws). The A of `diffuse` is `alpha`; the A of the others
///     is not kept. `vertexcolour` instead of the numbers keeps the defaults.
///   - `specular R G B [A] SHININESS`: 3 numbers set the colour only, 4 the colour and the
///     shininess, 5 or more the colour and the 5th as shininess.
///   - `cull_hardware clockwise|anticlockwise|none`.
///   - `texture FILE` in a `texture_unit` of that pass: the first such FILE.
/// Numbers beyond those listed are ignored. `BASE` is not looked up (inheritance keeps only the
/// name); other top-level statements (`import ...`, shader programs, abstract passes) are skipped
/// with their block.
///
/// Problems are warnings in `diags` at FILE:LINE (column 0, rule "material.syntax"), and reading
/// goes on:
///   - an attribute with fewer than 3 numbers, or a value that is not a number: that attribute is
///     skipped (the material keeps what it had);
///   - a `cull_hardware` value other than the three: skipped;
///   - `material` without a name: the keyword is skipped;
///   - a material without `{ ... }` body, or with unbalanced braces, and a top-level block with
///     unbalanced braces: reading stops there, a material whose body was cut is kept as read.
std::vector<Material> readMaterialScript(std::string_view text, const std::string& file, const Material& defaults,
                                         Diagnostics& diags);

/// The same with Material's defaults (X3D's), strict: throws std::runtime_error
/// "FILE:LINE: message" for the first problem the recovering form would report.
std::vector<Material> readMaterialScript(std::string_view text, const std::string& file = "material");

}  // namespace hanim
