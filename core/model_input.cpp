#include "core/model_input.h"

#include "core/atomic_file.h"
#include "core/ogre_xml.h"
#include "core/process_temp_dir.h"
#include "core/tool_process.h"

#include <atomic>
#include <filesystem>

namespace fs = std::filesystem;

namespace hanim {

namespace {

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

std::string withoutGz(const std::string& name) {
  return endsWith(name, ".gz") ? name.substr(0, name.size() - 3) : name;
}

/// A fresh folder inside the process's temporary folder for one model.
std::string freshFolder(const std::string& what) {
  static std::atomic<unsigned> next{0};
  const fs::path p = fs::path(processTempDir()) / ("model-" + std::to_string(next++) + "-" + what);
  fs::create_directories(p);
  return p.string();
}

/// OgreXMLConverter IN OUT (binary -> XML); throws InputError [ogre.convert] with its log's last line.
void binaryToXml(const std::string& in, const std::string& out) {
  const std::string log = out + ".log";
  ProcessOptions o;
  o.timeoutSeconds = 120;
  const ProcessResult r = runProcess("OgreXMLConverter", {"-q", "-log", log, in, out}, o);
  if (!r.started)
    throw InputError(
        in, 0, 0,
        "a binary OGRE file needs OgreXMLConverter (package ogre-1.12-tools), which cannot be run: " + r.error,
        "ogre.convert");
  std::error_code ec;
  if (!r.succeeded() || !fs::is_regular_file(out, ec)) {
    std::string why = r.err;
    if (why.empty()) {
      try {
        why = readFile(log);
      } catch (const std::exception&) {
      }
    }
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    const size_t nl = why.find_last_of('\n');
    if (nl != std::string::npos) why = why.substr(nl + 1);
    throw InputError(in, 0, 0,
                     "OgreXMLConverter could not read this binary OGRE file" + (why.empty() ? "" : ": " + why),
                     "ogre.convert");
  }
  fs::remove(log, ec);
}

}  // namespace

std::string ogreBinaryAsXml(const std::string& path) {
  const std::string out = (fs::path(freshFolder("ogre")) / (fs::path(path).filename().string() + ".xml")).string();
  binaryToXml(path, out);
  return out;
}

std::optional<ModelForm> modelFormOf(const std::string& path) {
  const std::string name = withoutGz(fs::path(path).filename().string());
  if (endsWith(name, ".mesh.xml") || endsWith(name, ".skeleton.xml")) return ModelForm::OgreXml;
  if (endsWith(name, ".mesh") || endsWith(name, ".skeleton")) return ModelForm::OgreBinary;
  for (const char* e : {".x3d", ".x3dv", ".wrl", ".x3dz", ".x3dvz"})
    if (endsWith(name, e)) return ModelForm::X3d;
  return std::nullopt;
}

OgreXmlModel ogreXmlModel(const std::string& path, const X3dModelConverter& x3d, Diagnostics& report) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path, 0, 0, "cannot read the model file", "io");
  const std::optional<ModelForm> form = modelFormOf(path);
  if (!form)
    throw InputError(path, 0, 0,
                     "not a model file: give an OGRE .mesh.xml/.skeleton.xml, a binary .mesh/.skeleton or an X3D "
                     "H-Anim humanoid (.x3d, .x3dv, .wrl)",
                     "model.form");
  OgreXmlModel m;
  m.form = *form;
  const std::string dir = fs::path(path).parent_path().string();
  m.sourceDir = dir.empty() ? "." : dir;
  if (*form == ModelForm::OgreXml) {
    m.path = path;
    return m;
  }
  const std::string name = fs::path(path).filename().string();
  if (*form == ModelForm::OgreBinary) {
    const std::string out = freshFolder("ogre");
    m.path = (fs::path(out) / (name + ".xml")).string();
    binaryToXml(path, m.path);
    if (endsWith(name, ".mesh")) {
      // The mesh links to its skeleton by name (Mira.skeleton): beside the mesh, binary or XML.
      const std::string link = fs::path(readMeshXmlFile(m.path).skeletonLink).filename().string();
      if (!link.empty()) {
        const std::string target = (fs::path(out) / (endsWith(link, ".xml") ? link : link + ".xml")).string();
        const fs::path binary = fs::path(m.sourceDir) / link, xml = fs::path(m.sourceDir) / (link + ".xml");
        if (!endsWith(link, ".xml") && fs::is_regular_file(binary, ec))
          binaryToXml(binary.string(), target);
        else if (fs::is_regular_file(endsWith(link, ".xml") ? binary : xml, ec))
          fs::copy_file(endsWith(link, ".xml") ? binary : xml, target, fs::copy_options::overwrite_existing, ec);
      }
    }
    return m;
  }
  if (!x3d) throw InputError(path, 0, 0, "this tool cannot convert X3D models", "model.form");
  std::string stem = withoutGz(name);
  stem = stem.substr(0, stem.find_last_of('.'));
  if (stem.empty()) stem = "model";
  const std::string out = freshFolder("x3d");
  x3d(path, out, stem, report);
  const fs::path mesh = fs::path(out) / (stem + ".mesh.xml"), skeleton = fs::path(out) / (stem + ".skeleton.xml");
  if (fs::is_regular_file(mesh, ec))
    m.path = mesh.string();
  else if (fs::is_regular_file(skeleton, ec))
    m.path = skeleton.string();
  else
    throw InputError(path, 0, 0, "the converter wrote no OGRE files for this humanoid", "ogre.convert");
  return m;
}

}  // namespace hanim
