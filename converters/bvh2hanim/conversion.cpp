#include "converters/bvh2hanim/conversion.h"

#include "converters/x3d2ogre/conversion.h"
#include "core/model_input.h"
#include "core/ogre_xml.h"

namespace hanim::bvh {

std::string bvhStem(const std::string& path) {
  std::string name = path.substr(path.find_last_of('/') + 1);
  if (name.size() > 4) {
    std::string ext = name.substr(name.size() - 4);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".bvh") name.resize(name.size() - 4);
  }
  return name;
}

BvhConversion convertBvhFile(const std::string& path, BvhConvertOptions options, Diagnostics& diags,
                             const BvhLimits& limits) {
  const BvhFile file = readBvhFile(path, limits);
  HumanoidOptions& ho = options.humanoid;
  if (ho.clipName.empty()) ho.clipName = bvhStem(path);
  if (ho.name.empty()) ho.name = ho.clipName;
  BvhConversion c;
  c.humanoid = bvhToHumanoid(file, ho, diags);
  c.frames = file.frames;
  c.frameTime = file.frameTime;
  if (options.model) {
    c.retarget = retargetOnto(c.humanoid.scene, *options.model, options.modelName, options.clipsOnly, path, diags,
                              c.humanoid.places);
    c.x3d = writeX3dHumanoid(c.retarget->scene);
  } else {
    X3dHumanoidScene scene = c.humanoid.scene;
    if (options.clipsOnly)
      for (X3dJoint& j : scene.joints) j.segmentShapes.clear();
    c.x3d = writeX3dHumanoid(scene);
  }
  return c;
}

Skeleton readModelSkeleton(const std::string& path, Diagnostics& diags) {
  const std::optional<ModelForm> form = modelFormOf(path);
  if (path.size() > 13 && path.compare(path.size() - 13, 13, ".skeleton.xml") == 0)
    return readSkeletonXmlFile(path).skeleton;
  if (form == ModelForm::X3d) return x3d::convertClipsFromX3d(path, diags).skeleton;
  throw InputError(path, 0, 0, "--model takes an X3D humanoid (.x3d, .x3dv, .wrl...) or an OGRE .skeleton.xml",
                   "model.form");
}

}  // namespace hanim::bvh
