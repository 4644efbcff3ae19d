#include "pha/bake_gltf.h"

#include "core/gltf_writer.h"

namespace hanim::pha {

std::string bakeGlb(const Skeleton& skeleton, const Clip& baked, const Mesh* mesh) {
  // The model writer shared with `x3d2ogre --gltf` (core/gltf_writer.h): no materials here, the
  // baked mesh comes from OGRE XML without its material script.
  const std::vector<Clip> clips{baked};
  GltfModel model;
  model.skeleton = &skeleton;
  model.clips = &clips;
  model.mesh = mesh;
  model.generator = "hanim pha bake";
  return writeGlb(model);
}

}  // namespace hanim::pha
