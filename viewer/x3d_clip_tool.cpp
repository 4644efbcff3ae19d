#include "viewer/x3d_clip_tool.h"

#include "core/diagnostics.h"
#include "core/ogre_xml.h"
#include "core/process_temp_dir.h"
#include "core/tool_process.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string_view>

#include <unistd.h>

namespace fs = std::filesystem;

namespace hanim::viewer {

namespace {

constexpr double kTimeoutSeconds = 300.0;

bool isExecutable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

/// What the tool printed on stderr: its diagnostics, and any other lines as they were.
struct ToolOutput {
  Diagnostics diagnostics;
  std::string otherLines;
};

ToolOutput readToolOutput(const std::string& text) {
  ToolOutput o;
  for (size_t b = 0; b < text.size();) {
    size_t e = text.find('\n', b);
    if (e == std::string::npos) e = text.size();
    const std::string_view line(text.data() + b, e - b);
    if (auto d = parseDiagnosticLine(line))
      o.diagnostics.items.push_back(std::move(*d));
    else if (!line.empty())
      o.otherLines += std::string(line) + "\n";
    b = e + 1;
  }
  return o;
}

/// A folder of its own for one conversion, removed when it goes out of scope.
struct ConversionFolder {
  fs::path path;
  ConversionFolder() {
    static std::atomic<unsigned> next{0};
    path = fs::path(processTempDir()) / ("x3d2ogre-" + std::to_string(next++));
    fs::create_directories(path);
  }
  ~ConversionFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/// Runs `x3d2ogre [--clips-only] FILE -o OUT --name STEM --force`; the errors as documented for
/// x3dClipTool, `what` naming the job in messages ("the clips", "the model").
void runX3d2ogre(const std::string& file, const std::string& out, const std::string& stem, bool clipsOnly,
                 const std::string& what, std::ostream& diagnostics) {
  const std::string tool = findX3d2ogre();
  if (tool.empty())
    throw std::runtime_error(
        "x3d2ogre, which converts .x3d files, was not found beside pha-view or on PATH (set HANIM_X3D2OGRE "
        "to its path, or convert the file with x3d2ogre)");
  ProcessOptions o;
  o.timeoutSeconds = kTimeoutSeconds;
  std::vector<std::string> args;
  if (clipsOnly) args.push_back("--clips-only");
  for (const std::string& a : {file, std::string("-o"), out, std::string("--name"), stem, std::string("--force")})
    args.push_back(a);
  const ProcessResult r = runProcess(tool, args, o);
  if (!r.started) throw std::runtime_error("cannot run x3d2ogre: " + r.error);
  if (r.timedOut) {
    diagnostics << r.err;
    throw std::runtime_error(tool + " took longer than " + std::to_string(int(kTimeoutSeconds)) + " s converting " +
                             what + " and was stopped");
  }
  if (r.exitStatus == 1 || r.exitStatus == 2) {
    // The tool's first error is the file's problem (as the converter library would throw it);
    // the rest is passed on.
    ToolOutput t = readToolOutput(r.err);
    auto first = std::find_if(t.diagnostics.items.begin(), t.diagnostics.items.end(),
                              [](const Diagnostic& d) { return d.severity == Severity::Error; });
    std::optional<Diagnostic> problem;
    if (first != t.diagnostics.items.end()) {
      problem = *first;
      t.diagnostics.items.erase(first);
    }
    diagnostics << t.diagnostics.format() << t.otherLines;
    if (problem)
      throw InputError(problem->file.empty() ? file : problem->file, problem->line, problem->column, problem->message,
                       problem->rule);
    throw InputError(file, 0, 0,
                     "x3d2ogre cannot convert " + what + " (exit status " + std::to_string(r.exitStatus) + ")");
  }
  if (clipsOnly) {
    diagnostics << r.err;
  } else {
    // A model's conversion notes (sites, clips it has none of) concern the X3D file, not the run.
    const ToolOutput t = readToolOutput(r.err);
    for (const Diagnostic& d : t.diagnostics.items)
      if (d.severity != Severity::Note) diagnostics << d.format() << "\n";
    diagnostics << t.otherLines;
  }
  if (r.exitStatus != 0)
    throw std::runtime_error(
        tool + " ended " +
        (r.signal ? "by signal " + std::to_string(r.signal) : "with exit status " + std::to_string(r.exitStatus)) +
        " converting " + what);
}

SkeletonFile convert(const std::string& file, std::ostream& diagnostics) {
  std::string stem = fs::path(file).stem().string();
  if (stem.empty()) stem = "clips";
  const ConversionFolder out;
  runX3d2ogre(file, out.path.string(), stem, true, "its clips", diagnostics);
  const fs::path skeleton = out.path / (stem + ".skeleton.xml");
  if (!fs::exists(skeleton)) throw std::runtime_error(findX3d2ogre() + " wrote no " + skeleton.filename().string());
  return readSkeletonXmlFile(skeleton.string());
}

}  // namespace

std::string findX3d2ogre() {
  if (const char* given = std::getenv("HANIM_X3D2OGRE"); given && *given) return given;
  const std::string self = runningExecutable();
  if (!self.empty()) {
    const fs::path dir = fs::path(self).parent_path();
    for (const fs::path& p : {dir.parent_path() / "converters" / "x3d2ogre", dir / "x3d2ogre"})
      if (isExecutable(p)) return p.string();
  }
  return findOnPath("x3d2ogre");
}

pha::X3dClipLoader x3dClipTool(std::ostream& diagnostics) {
  return [&diagnostics](const std::string& file) { return convert(file, diagnostics); };
}

X3dModelConverter x3dModelTool(std::ostream& diagnostics) {
  return [&diagnostics](const std::string& file, const std::string& outDir, const std::string& stem, Diagnostics&) {
    runX3d2ogre(file, outDir, stem, false, "the model", diagnostics);
  };
}

}  // namespace hanim::viewer
