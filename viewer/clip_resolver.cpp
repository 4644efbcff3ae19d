#include "viewer/clip_resolver.h"

#include "core/model_input.h"
#include "viewer/x3d_clip_tool.h"

#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;

namespace hanim::viewer {

ClipSource resolveClip(const std::string& name, const std::string& root, const ViewerModel& model) {
  const Skeleton& sk = model.skeleton.skeleton;
  std::string tried;
  for (size_t dot = name.rfind('.'); dot != std::string::npos && dot > 0; dot = name.rfind('.', dot - 1)) {
    std::string module = name.substr(0, dot);
    std::string rel = module;
    for (char& c : rel)
      if (c == '.') c = '/';
    // R4.4: the first of FILE.skeleton.xml, FILE.skeleton (binary), FILE.x3d and FILE.bvh that exists
    for (const char* ext : {".skeleton.xml", ".skeleton", ".x3d", ".bvh"}) {
      const std::string file = (fs::path(root) / (rel + ext)).string();
      std::error_code ec;
      tried += (tried.empty() ? "" : ", ") + file;
      if (!fs::is_regular_file(file, ec)) continue;
      const std::string clip = name.substr(dot + 1);
      if (std::string(ext) == ".skeleton.xml") return loadClipSource(file, clip, sk);
      if (std::string(ext) == ".skeleton") return loadClipSource(ogreBinaryAsXml(file), clip, sk);
      // converted by x3d2ogre --clips-only; a capture by bvh2hanim first, retargeted onto the model
      SkeletonFile f = x3dClipTool(std::cerr, &sk)(file);
      for (Clip& c : f.clips)
        if (c.name == clip) return ClipSource(std::move(c), f.skeleton, sk, file);
      std::string have;
      for (const Clip& c : f.clips) have += (have.empty() ? "" : ", ") + c.name;
      throw InputError(file, 0, 0, "no clip named '" + clip + "' (it has: " + (have.empty() ? "none" : have) + ")",
                       "R11.1");
    }
    if (dot == 0) break;
  }
  if (model.skeletonFile.empty())
    throw InputError(model.meshFile, 0, 0,
                     "--clip " + name + ": the model has no skeleton" + (tried.empty() ? "" : " (tried " + tried + ")"),
                     "R11.1");
  try {
    return loadClipSource(model.skeletonFile, name, sk);
  } catch (const InputError& e) {
    if (tried.empty()) throw;
    InputError again = e;
    again.diagnostic.message += "; no clip file either (tried " + tried + ")";
    throw again;
  }
}

}  // namespace hanim::viewer
