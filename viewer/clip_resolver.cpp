#include "viewer/clip_resolver.h"

#include <filesystem>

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
    const std::string file = (fs::path(root) / (rel + ".skeleton.xml")).string();
    std::error_code ec;
    if (fs::is_regular_file(file, ec)) return loadClipSource(file, name.substr(dot + 1), sk);
    tried += (tried.empty() ? "" : ", ") + file;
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
