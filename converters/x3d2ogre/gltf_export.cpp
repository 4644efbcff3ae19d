#include "converters/x3d2ogre/gltf_export.h"

#include "core/atomic_file.h"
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
  if (hasMesh)
    for (const auto& [name, path] : c.textureFiles) {
      std::string bytes;
      try {
        bytes = readFile(path);
      } catch (const std::exception& e) {
        diags.warning(path, 0, 0, std::string("cannot read the texture for the glTF output: ") + e.what(),
                      "gltf.texture");
        continue;
      }
      const std::string mime = gltfImageMimeType(bytes);
      if (mime.empty()) {
        diags.warning(path, 0, 0,
                      "texture is neither PNG nor JPEG (the image types glTF 2.0 allows); the glTF material has no "
                      "texture",
                      "gltf.texture");
        continue;
      }
      model.images[name] = GltfImage{std::move(bytes), mime};
    }
  return writeGlb(model);
}

}  // namespace hanim::x3d
