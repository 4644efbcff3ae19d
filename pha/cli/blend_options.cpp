#include "pha/cli/blend_options.h"

#include "core/ogre_xml.h"
#include "core/output_policy.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace hanim::pha::cli {

namespace {
bool exists(const std::string& p) { return std::ifstream(p).good(); }
bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}
}  // namespace

void addBlendCommandOptions(OptionTable& t, BlendCommandOptions& o, bool formatAlias) {
  addModelOption(t, o.models, false);
  addBlendOptions(t, o.settings);
  addProgramCommandOptions(t, o.program, formatAlias);
  t.group("output");
  t.flag("--force", "replace an existing output", [&o] { o.force = true; });
}

const std::string& requireModel(const BlendCommandOptions& o) {
  if (o.models.empty()) throw UsageError("--model FILE is required (an OGRE .mesh.xml or .skeleton.xml)");
  return o.models.front();
}

Model loadModel(const std::string& given, Diagnostics& report) {
  const OgreXmlModel xml = ogreXmlModel(given, x3dModelConverter(), report);
  const std::string& path = xml.path;
  Model m;
  m.sourceDir = xml.sourceDir;
  if (endsWith(path, ".mesh.xml")) {
    m.mesh = readMeshXmlFile(path);
    m.meshPath = path;
    const size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    std::string link = m.mesh->skeletonLink;
    if (link.empty())
      throw InputError(given, 0, 0, "the mesh has no <skeletonlink>; pass its .skeleton.xml with --model");
    std::string sk = dir + link;
    if (!endsWith(sk, ".xml")) sk += ".xml";
    if (!exists(sk))
      throw std::runtime_error(given + ": cannot read the mesh's skeleton (from <skeletonlink " + link + ">)");
    m.skeletonPath = sk;
  } else {
    m.skeletonPath = path;
  }
  m.skeleton = readSkeletonXmlFile(m.skeletonPath).skeleton;
  const std::string problem = m.skeleton.validate();
  if (!problem.empty()) throw InputError(m.skeletonPath, 0, 0, "invalid skeleton: " + problem);
  return m;
}

int loadModelForCli(const std::string& path, Model& model, std::ostream& err) {
  Diagnostics report;
  try {
    model = loadModel(path, report);
    err << report.format();
  } catch (const InputError& e) {
    err << report.format() << e.diagnostic.format() << "\n";
    return e.diagnostic.rule == "io" ? 2 : 1;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

int loadBlendInputs(BlendCommandOptions& o, const std::string& output, BlendInputs& inputs) {
  if (!output.empty()) {
    try {
      prepareOutputFile(output, o.force);
    } catch (const OutputError& e) {
      std::cerr << e.diagnostic.format() << "\n";
      return kExitUsage;
    }
  }
  if (const int status = loadModelForCli(requireModel(o), inputs.model, std::cerr)) return status;
  o.program.clipModel = &inputs.model.skeleton;  // .bvh clip files are retargeted onto it
  inputs.linked = loadAndLink(o.program, true, std::cerr);
  if (inputs.linked.status != 0 || !inputs.linked.timeline) return inputs.linked.status ? inputs.linked.status : 1;
  if (o.program.choice.mode) o.settings.mode = BlendMode(o.program.choice.mode);
  return 0;
}

int runBlendWork(const std::string& action, const std::function<void()>& work) {
  try {
    work();
  } catch (const OutputError& e) {
    std::cerr << e.diagnostic.format() << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: cannot " << action << ": " << e.what() << "\n";
    return 1;
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace hanim::pha::cli
