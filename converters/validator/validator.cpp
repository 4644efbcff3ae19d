// Entry points: one file (X3D in any encoding, or an OGRE skeleton, told apart by the content), the
// exit status.
#include "converters/validator/validator.h"

#include "converters/validator/x3d_humanoid.h"
#include "converters/x3d/scene.h"

#include "core/xml_document.h"

#include <algorithm>

namespace hanim::validate {

namespace {

void sortDiagnostics(FileReport& r) {
  for (HumanoidReport& h : r.humanoids)
    std::stable_sort(h.diagnostics.items.begin(), h.diagnostics.items.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                       return a.line != b.line ? a.line < b.line : a.column < b.column;
                     });
}

FileReport failed(const std::string& path, const Diagnostic& d) {
  FileReport r;
  r.file = path;
  r.unreadable = d.rule == "io";
  r.humanoids.emplace_back();
  r.humanoids.back().file = path;
  r.humanoids.back().diagnostics.items.push_back(d);
  r.humanoids.back().diagnostics.items.back().file = path;
  return r;
}

}  // namespace

FileReport validateScene(const x3d::Scene& scene, const Options& options) {
  FileReport r;
  r.file = scene.file();
  const std::vector<const x3d::Node*> humanoids = findHumanoids(scene);
  for (const x3d::Node* h : humanoids) {
    r.humanoids.emplace_back();
    HumanoidReport& hr = r.humanoids.back();
    hr.file = r.file;
    if (r.humanoids.size() == 1) hr.diagnostics.append(scene.diagnostics);
    validateHumanoid(scene, h, humanoids.size() == 1, options, hr);
    if (r.humanoids.size() == 1) {
      Figure f;
      f.report = &hr;
      f.where = Where{h->place.line, h->place.column};
      checkFileVersion(scene, f);
    }
  }
  if (humanoids.empty()) {
    r.humanoids.emplace_back();
    HumanoidReport& hr = r.humanoids.back();
    hr.file = r.file;
    hr.diagnostics.append(scene.diagnostics);
    Figure f;
    f.report = &hr;
    if (scene.root) f.where = Where{scene.root->place.line, scene.root->place.column};
    f.emit("humanoid.missing", f.where, "the file has no HAnimHumanoid; nothing to validate");
  }
  sortDiagnostics(r);
  return r;
}

FileReport validateFile(const std::string& path, const Options& options) {
  std::string root;
  try {
    // The encoding is told by the content (gzip, XML, ClassicVRML, VRML97; x3d/scene_input.h); an
    // XML file is an X3D scene or an OGRE skeleton, told by its root element.
    x3d::SceneInput input = x3d::readSceneInput(path);
    if (input.encoding != x3d::Encoding::Xml) return validateScene(*x3d::Scene::load(path), options);
    XmlDocument doc = XmlDocument::parseText(std::move(input.text), path);
    root = doc.root() ? std::string(nodeName(doc.root())) : std::string();
    if (root == "skeleton") {
      FileReport r = validateSkeletonDocument(doc, path, options);
      sortDiagnostics(r);
      return r;
    }
    if (root != "X3D") {
      const xmlNode* e = doc.root();
      return failed(path, Diagnostic{Severity::Error,
                                     path,
                                     e ? lineOf(e) : 0,
                                     e ? doc.columnOf(e) : 0,
                                     "the root element is <" + root +
                                         ">; expected an X3D file (<X3D>) or an OGRE skeleton (<skeleton>)",
                                     "input.kind",
                                     {},
                                     {}});
    }
  } catch (const InputError& e) {
    return failed(path, e.diagnostic);
  } catch (const std::exception& e) {
    return failed(path, Diagnostic{Severity::Error, path, 0, 0, e.what(), "io", {}, {}});
  }
  try {
    std::unique_ptr<x3d::Scene> scene = x3d::Scene::load(path);
    return validateScene(*scene, options);
  } catch (const InputError& e) {
    return failed(path, e.diagnostic);
  } catch (const std::exception& e) {
    return failed(path, Diagnostic{Severity::Error, path, 0, 0, e.what(), "input.invalid", {}, {}});
  }
}

int exitStatus(const std::vector<FileReport>& reports, bool werror) {
  bool bad = false;
  for (const FileReport& r : reports) {
    if (r.unreadable) return 2;
    for (const HumanoidReport& h : r.humanoids)
      bad |= h.diagnostics.hasErrors() || (werror && h.diagnostics.count(Severity::Warning) > 0);
  }
  return bad ? 1 : 0;
}

}  // namespace hanim::validate
