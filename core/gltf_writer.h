// glTF 2.0 binary (.glb) of a humanoid model: skeleton, clips, skinned mesh and materials, written
// with tinygltf. Shared by `x3d2ogre --gltf` (the converted model) and `pha bake --format gltf`
// (one baked clip). The result passes the Khronos glTF validator with 0 errors (tested).
//
// Mapping (docs/x3d2ogre.md §"glTF output"):
// - One node per bone (bone i = node i), named after the bone, with its bind pose as TRS; parents
//   list their children; root bones are scene roots. One skin whose joints are all bones in index
//   order; inverse bind matrices = inverse of the model-space bind transforms.
//   glTF composes nodes by matrices; OGRE composes scale component-wise without shear
//   (core/transform.h). The two agree unless a bone with non-uniform scale has rotated children.
// - The mesh: one glTF mesh "body" on a node at the scene root (skinned meshes ignore their node
//   transform), one primitive per submesh with indices: POSITION (min/max), NORMAL, TEXCOORD_n
//   (OGRE and glTF both have v pointing down: copied as is), COLOR_0, JOINTS_0 / WEIGHTS_0 (at most
//   4 influences, lowest dropped, renormalised to sum 1; a vertex without any weight follows bone 0,
//   as in OGRE when bone 0 is the lowest bone used).
// - Materials (when given, matched to submeshes by name): pbrMetallicRoughness baseColorFactor =
//   (diffuse, alpha), metallicFactor 0, roughnessFactor 1 when specular is black (X3D: no
//   highlight) else sqrt(2 / (shininess + 2)) (the Phong exponent -> GGX roughness rule of thumb);
//   emissiveFactor = emissive; alphaMode BLEND when alpha < 1. A texture becomes baseColorTexture
//   with the image embedded in the .glb; the factor stays the diffuse colour (OGRE's texture unit
//   modulates the lit diffuse colour the same way).
// - Each clip is one animation of the same name. Per track: a rotation channel always, translation
//   and scale channels only when some key differs from the bind value (a missing channel keeps the
//   node's bind TRS, which is what OGRE does). Samplers are LINEAR (slerp for rotations; the
//   converter's keys are dense enough that OGRE's nlerp and slerp agree, converters/x3d2ogre/conversion.h). Key values
//   are the clip's absolute local poses unchanged; quaternions are made sign-continuous (same
//   rotations). glTF needs strictly increasing key times: a repeated time (a step) is moved forward
//   by one float ulp.
#pragma once

#include "core/clip.h"
#include "core/diagnostics.h"
#include "core/material.h"
#include "core/mesh.h"
#include "core/skeleton.h"

#include <map>
#include <string>
#include <vector>

namespace hanim {

/// An image file's bytes, embedded in the .glb.
struct GltfImage {
  std::string bytes;     ///< the file's content, PNG or JPEG (the image types glTF 2.0 allows)
  std::string mimeType;  ///< "image/png" or "image/jpeg" (gltfImageMimeType)
};

/// What goes into the .glb. Pointers are borrowed and must outlive writeGlb().
struct GltfModel {
  const Skeleton* skeleton = nullptr;        ///< required; valid (Skeleton::validate() passes), >= 1 bone
  const std::vector<Clip>* clips = nullptr;  ///< may be null (no animations); tracks naming no bone are skipped
  const Mesh* mesh = nullptr;                ///< may be null (skeleton only); bone indices refer to `skeleton`
  /// Materials matched to SubMesh::material by name; null or no match = glTF's default material.
  const std::vector<Material>* materials = nullptr;
  /// Images by Material::texture. A material whose texture has no entry here gets no texture.
  std::map<std::string, GltfImage> images;
  std::string generator = "hanim";  ///< asset.generator
};

/// "image/png" or "image/jpeg" from the file's first bytes (magic numbers); "" for any other type.
std::string gltfImageMimeType(const std::string& bytes);

/// GltfModel::images for the textures of a model's materials: `textureFiles` maps a texture name
/// (Material::texture) to the file to read. A file that cannot be read, or that is neither PNG nor
/// JPEG, is left out with a warning "gltf.texture" at that file in `diags` (its glTF material then
/// has no texture).
std::map<std::string, GltfImage> loadGltfImages(const std::map<std::string, std::string>& textureFiles,
                                                Diagnostics& diags);

/// The .glb bytes (deterministic: same model, same bytes). Throws std::invalid_argument when the
/// skeleton is missing, empty or invalid, a bone index is out of range, or an attribute array's
/// length differs from the positions'; std::runtime_error if tinygltf cannot serialise.
std::string writeGlb(const GltfModel& model);

}  // namespace hanim
