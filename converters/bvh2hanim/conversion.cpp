#include "converters/bvh2hanim/conversion.h"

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

BvhConversion convertBvhFile(const std::string& path, HumanoidOptions options, Diagnostics& diags,
                             const BvhLimits& limits) {
  const BvhFile file = readBvhFile(path, limits);
  if (options.clipName.empty()) options.clipName = bvhStem(path);
  if (options.name.empty()) options.name = options.clipName;
  BvhConversion c;
  c.humanoid = bvhToHumanoid(file, options, diags);
  c.frames = file.frames;
  c.frameTime = file.frameTime;
  c.x3d = writeX3dHumanoid(c.humanoid.scene);
  return c;
}

}  // namespace hanim::bvh
