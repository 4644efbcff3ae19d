#include "pha/bake_gltf.h"

#include "core/gltf_writer.h"

namespace hanim::pha {

std::string bakeGlb(const Skeleton& skeleton, const Clip& baked, const Mesh* mesh,
                    const std::vector<Material>* materials, std::map<std::string, GltfImage> images) {
  const std::vector<Clip> clips{baked};
  GltfModel model;
  model.skeleton = &skeleton;
  model.clips = &clips;
  model.mesh = mesh;
  model.materials = materials;
  model.images = std::move(images);
  model.generator = "hanim pha bake";
  return writeGlb(model);
}

}  // namespace hanim::pha
