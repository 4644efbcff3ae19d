#include "pha/cli/blend_options.h"

#include "core/ogre_xml.h"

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

std::string optionValue(const std::vector<std::string>& args, size_t& i) {
  if (i + 1 >= args.size()) throw UsageError("option " + args[i] + " needs a value");
  i += 2;
  return args[i - 1];
}

bool parseBlendOption(const std::vector<std::string>& args, size_t& i, BlendSettings& s) {
  const std::string& a = args[i];
  if (a == "--weight") {
    const std::string v = optionValue(args, i);
    const auto f = parseWeightFunction(v);
    if (!f) throw UsageError("--weight must be linear, cosine, circular or cubic, not '" + v + "'");
    s.weight = *f;
  } else if (a == "--slerp") {
    s.interpolation.rotation = RotationInterpolation::Slerp;
    ++i;
  } else if (a == "--spline") {
    s.interpolation.translation = TranslationInterpolation::Spline;
    ++i;
  } else if (a == "--pair-only") {
    s.transition.pairOnly = true;
    ++i;
  } else if (a == "--no-transitions") {
    s.transitions = false;
    ++i;
  } else if (a == "--speed-floor") {
    const std::string v = optionValue(args, i);
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end || !(d > 0.0) || !(d < 1e6))
      throw UsageError("--speed-floor must be a number of degrees per second > 0, not '" + v + "'");
    s.transition.speedFloor = d * 3.14159265358979323846 / 180.0;
  } else if (a == "--root-motion") {
    const std::string v = optionValue(args, i);
    if (v == "accumulate")
      s.rootMotion = RootMotion::Accumulate;
    else if (v == "absolute")
      s.rootMotion = RootMotion::Absolute;
    else
      throw UsageError("--root-motion must be accumulate or absolute, not '" + v + "'");
  } else {
    return false;
  }
  return true;
}

std::string blendOptionsHelp() {
  return "  --weight F         transition weight function: linear, cosine (default), circular, cubic (R7.6)\n"
         "  --slerp            spherical rotation interpolation (default NLERP, R7.7)\n"
         "  --spline           Catmull-Rom translation between keys (default linear, R7.7)\n"
         "  --pair-only        transitions pair only bones animated in both clips (R7.2, original)\n"
         "  --speed-floor D    floor of the mean speed for automatic lengths, deg/s (default 30, R7.3)\n"
         "  --root-motion M    accumulate (default) or absolute (§8)\n"
         "  --no-transitions   join clips with no transitions\n";
}

bool parseBlendCommandOption(const std::vector<std::string>& args, size_t& i, BlendCommandOptions& o) {
  if (args[i] == "--model") {
    o.model = optionValue(args, i);
  } else if (args[i] == "--force") {
    o.force = true;
    ++i;
  } else {
    return parseBlendOption(args, i, o.settings) || parseProgramOption(args, i, o.program);
  }
  return true;
}

void requireModel(const BlendCommandOptions& o) {
  if (o.model.empty()) throw UsageError("--model SKELETON.skeleton.xml (or MESH.mesh.xml) is required");
}

Model loadModel(const std::string& path) {
  if (!exists(path)) throw std::runtime_error(path + ": cannot read the model file");
  Model m;
  if (endsWith(path, ".mesh.xml")) {
    m.mesh = readMeshXmlFile(path);
    const size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    std::string link = m.mesh->skeletonLink;
    if (link.empty())
      throw InputError(path, 0, 0, "the mesh has no <skeletonlink>; pass its .skeleton.xml with --model");
    std::string sk = dir + link;
    if (!endsWith(sk, ".xml")) sk += ".xml";
    if (!exists(sk))
      throw std::runtime_error(sk + ": cannot read the mesh's skeleton (from <skeletonlink " + link + ">)");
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
  try {
    model = loadModel(path);
  } catch (const InputError& e) {
    err << e.diagnostic.format() << "\n";
    return 1;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

int loadBlendInputs(BlendCommandOptions& o, const std::string& output, BlendInputs& inputs) {
  if (!output.empty() && !o.force && exists(output)) {
    std::cerr << output << ": error: the output exists; use --force to replace it\n";
    return 2;
  }
  if (const int status = loadModelForCli(o.model, inputs.model, std::cerr)) return status;
  inputs.linked = loadAndLink(o.program, true, std::cerr);
  if (inputs.linked.status != 0 || !inputs.linked.timeline) return inputs.linked.status ? inputs.linked.status : 1;
  if (o.program.mode) o.settings.mode = BlendMode(o.program.mode);
  return 0;
}

int runBlendWork(const std::string& action, const std::function<void()>& work) {
  try {
    work();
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
