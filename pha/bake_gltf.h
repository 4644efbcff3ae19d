// `pha bake --format gltf`: the baked clip as glTF 2.0 binary (.glb), written by core/gltf_writer.h
// (the writer of `x3d2ogre --gltf`): one node per bone (bind pose TRS), a skin, one animation
// named after the entry procedure (LINEAR samplers: rotation and, where they differ from the bind
// pose, translation and scale), and the skinned mesh when a mesh is given, with its materials
// and their embedded textures.
// Checked by the Khronos gltf-validator in tests (viewers.md §7: joint index 0 where weight is 0).
#pragma once

#include "core/clip.h"
#include "core/gltf_writer.h"
#include "core/material.h"
#include "core/mesh.h"
#include "core/skeleton.h"

#include <string>

namespace hanim::pha {

/// The .glb bytes. `mesh` may be null (skeleton and animation only); its bone indices refer to
/// `skeleton`'s bones, at most 4 weights per vertex are kept (renormalised), a vertex without any
/// weight is bound to bone 0. `materials` (null = none) are matched to the submeshes by name
/// (GltfModel::materials), `images` are their textures by Material::texture (loadGltfImages).
/// Throws std::invalid_argument on a bone index out of range.
std::string bakeGlb(const Skeleton& skeleton, const Clip& baked, const Mesh* mesh,
                    const std::vector<Material>* materials = nullptr, std::map<std::string, GltfImage> images = {});

}  // namespace hanim::pha
