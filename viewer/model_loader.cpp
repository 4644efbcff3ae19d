#include "viewer/model_loader.h"

#include "core/model_input.h"
#include "viewer/x3d_clip_tool.h"

#include <iostream>

#include <filesystem>

namespace fs = std::filesystem;

namespace hanim::viewer {

namespace {
bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
bool isFile(const std::string& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}
}  // namespace

std::string findInDirs(const std::string& name, const std::vector<std::string>& dirs) {
  for (const std::string& d : dirs) {
    const std::string p = (fs::path(d) / name).string();
    if (isFile(p)) return p;
  }
  return {};
}

ViewerModel loadModel(const std::string& meshPath, const std::vector<std::string>& resourceDirs, Diagnostics& report) {
  if (!isFile(meshPath)) throw InputError(meshPath, 0, 0, "model file not found or not a file", "R11.4");
  if (endsWith(meshPath, ".mesh"))
    throw InputError(meshPath, 0, 0,
                     "binary OGRE meshes cannot be read here; use the converter's .mesh.xml "
                     "(OgreXMLConverter FILE.mesh makes one)",
                     "R11.1");
  ViewerModel m;
  m.meshFile = meshPath;
  m.mesh = readMeshXmlFile(meshPath);
  const std::string dir = fs::path(meshPath).parent_path().string();
  std::vector<std::string> dirs{dir.empty() ? "." : dir};
  dirs.insert(dirs.end(), resourceDirs.begin(), resourceDirs.end());
  if (!m.mesh.skeletonLink.empty()) {
    const std::string link = fs::path(m.mesh.skeletonLink).filename().string();
    std::string sk = findInDirs(endsWith(link, ".xml") ? link : link + ".xml", dirs);
    if (sk.empty() && endsWith(link, ".xml")) sk = findInDirs(link, dirs);
    if (sk.empty()) {
      const std::string binary = findInDirs(link, dirs);
      throw InputError(
          meshPath, 0, 0,
          "the skeleton '" + m.mesh.skeletonLink + "' the mesh links to was not found as " + link +
              ".xml beside the mesh or in the resource folders" +
              (binary.empty() ? "" : " (only the binary " + binary + " exists, which cannot be read here)"),
          "R11.1");
    }
    m.skeletonFile = sk;
    m.skeleton = readSkeletonXmlFile(sk);
    const std::string problem = m.skeleton.skeleton.validate();
    if (!problem.empty()) throw InputError(sk, 0, 0, "invalid skeleton: " + problem, "R11.1");
  }
  for (const std::string& d : dirs) m.materials.loadFolder(d, report);
  return m;
}

ViewerModel loadAnyModel(const std::string& model, const std::vector<std::string>& resourceDirs, Diagnostics& report) {
  const OgreXmlModel xml = ogreXmlModel(model, x3dModelTool(std::cerr), report);
  std::vector<std::string> dirs = resourceDirs;
  if (xml.form != ModelForm::OgreXml) dirs.insert(dirs.begin(), xml.sourceDir);
  return loadModel(xml.path, dirs, report);
}

}  // namespace hanim::viewer
