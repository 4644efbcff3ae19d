#include "converters/x3d2ogre/gltf_export.h"

#include "core/gltf_writer.h"

namespace hanim::x3d {

std::string conversionGlb(const Conversion& c, Diagnostics& diags) {
  GltfModel model;
  model.skeleton = &c.skeleton.skeleton;
  model.clips = &c.skeleton.clips;
  const bool hasMesh = !c.mesh.submeshes.empty();
  if (hasMesh) {
    model.mesh = &c.mesh;
    model.materials = &c.materials;
  }
  model.generator = "hanim x3d2ogre";
  if (hasMesh) model.images = loadGltfImages(c.textureFiles, diags);
  return writeGlb(model);
}

}  // namespace hanim::x3d
