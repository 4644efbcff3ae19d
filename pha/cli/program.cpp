#include "pha/cli/program.h"

#include "converters/bvh2hanim/conversion.h"
#include "converters/x3d2ogre/conversion.h"

#include "core/atomic_file.h"
#include "core/diagnostics_json.h"

#include <filesystem>
#include <ostream>

namespace hanim::pha::cli {

void addProgramCommandOptions(OptionTable& t, ProgramOptions& o, bool formatAlias) {
  addProgramOptions(t, o.choice);
  addDiagnosticsOption(t, o.jsonDiagnostics, formatAlias);
}

void takeProgramFile(const std::vector<std::string>& positional, ProgramOptions& o) {
  if (positional.size() > 1) throw UsageError("one PHA file at a time, not '" + positional[1] + "' too");
  if (!positional.empty()) o.file = positional[0];
}

X3dModelConverter x3dModelConverter() {
  return [](const std::string& path, const std::string& outDir, const std::string& stem, Diagnostics& report) {
    x3d::ConvertOptions co;
    co.name = stem;
    Diagnostics d;
    const x3d::Conversion c = x3d::convertX3d(path, co, d);
    for (const Diagnostic& x : d.items)
      if (x.severity == Severity::Error) throw InputError(x.file, x.line, x.column, x.message, x.rule);
    for (const Diagnostic& x : d.items)  // the converter's notes concern the X3D file, not the program
      if (x.severity == Severity::Warning) report.items.push_back(x);
    OutputSet out(true);
    out.add(outDir + "/" + c.baseName + ".skeleton.xml", c.skeletonXml);
    if (!c.meshXml.empty()) {
      out.add(outDir + "/" + c.baseName + ".mesh.xml", c.meshXml);
      out.add(outDir + "/" + c.baseName + ".material", c.materialScript);
    }
    out.commit();
  };
}

X3dClipLoader x3dClipLoader(const Skeleton* model) {
  return [model](const std::string& path) {
    Diagnostics ignored;  // conversion notes are not the PHA program's business
    if (path.size() > 4 && path.compare(path.size() - 4, 4, ".bvh") == 0) {
      // a motion capture: the humanoid bvh2hanim writes, with its one clip named after the file
      bvh::BvhConvertOptions bo;
      bo.model = model;
      bo.modelName = "the program's model";
      bo.clipsOnly = true;
      const bvh::BvhConversion capture = bvh::convertBvhFile(path, bo, ignored);
      x3d::ConvertOptions co;
      co.clipsOnly = true;
      return x3d::convertX3dText(capture.x3d, path, co, ignored).skeleton;
    }
    return x3d::convertClipsFromX3d(path, ignored);
  };
}

Linked loadAndLink(const ProgramOptions& o, bool requireEntry, std::ostream& err) {
  Linked r;
  auto finish = [&](int status) {
    r.status = status;
    if (!o.jsonDiagnostics) err << r.diagnostics.format();
    return std::move(r);
  };
  std::string configPath = o.choice.config;
  if (configPath.empty() && !o.file.empty()) configPath = findConfig(o.file);
  if (!configPath.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(configPath, ec))
      throw UsageError("cannot read configuration '" + configPath + "'");
    r.config = readConfig(configPath, r.diagnostics);
    if (r.diagnostics.hasErrors()) return finish(1);
  }
  const std::string file = o.file.empty() ? r.config.file : o.file;
  if (file.empty()) throw UsageError("no PHA file given (and no configuration naming one)");
  LoadOptions lo;
  lo.root = o.choice.root;
  lo.config = r.config;
  lo.x3dClips = x3dClipLoader(o.clipModel);
  try {
    r.program = loadProgram(file, lo, r.diagnostics);
  } catch (const UnreadableInput& e) {
    r.diagnostics.error(file, 0, 0, e.what(), "io");
    return finish(2);
  }
  LinkOptions link;
  link.procedure = o.choice.procedure;
  link.requireEntry = requireEntry;
  link.mode = o.choice.mode ? o.choice.mode : (r.config.transition ? r.config.transition : 2);
  link.limits = o.choice.limits;
  link.arguments = entryArguments(r.config, o.choice);
  r.timeline = pha::link(r.program, link, r.diagnostics);
  return finish(r.diagnostics.hasErrors() ? 1 : 0);
}

std::string diagnosticsJson(const Diagnostics& d) { return hanim::diagnosticsJson(d).dump() + "\n"; }

}  // namespace hanim::pha::cli
