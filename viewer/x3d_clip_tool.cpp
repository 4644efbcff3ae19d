#include "viewer/x3d_clip_tool.h"

#include "core/atomic_file.h"
#include "core/diagnostics.h"
#include "core/ogre_xml.h"
#include "core/process_temp_dir.h"
#include "core/tool_process.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace hanim::viewer {

namespace {

constexpr double kTimeoutSeconds = 300.0;

bool isExecutable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

/// $ENV when set and not empty, else ../converters/NAME or NAME beside the running executable,
/// else NAME on $PATH ("" when none).
std::string findTool(const char* env, const std::string& name) {
  if (const char* given = std::getenv(env); given && *given) return given;
  const std::string self = runningExecutable();
  if (!self.empty()) {
    const fs::path dir = fs::path(self).parent_path();
    for (const fs::path& p : {dir.parent_path() / "converters" / name, dir / name})
      if (isExecutable(p)) return p.string();
  }
  return findOnPath(name);
}

/// A converter of the suite to run: its name in messages and where it was found.
struct Tool {
  std::string name, path;
};

Tool requireTool(const char* env, const std::string& name, const std::string& converts) {
  Tool t{name, findTool(env, name)};
  if (t.path.empty())
    throw std::runtime_error(name + ", which converts " + converts +
                             ", was not found beside pha-view or on PATH (set " + env +
                             " to its path, or convert the file with " + name + ")");
  return t;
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

/// `text` with every `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  if (from.empty()) return text;
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

/// A folder of its own for one conversion, removed when it goes out of scope.
struct ConversionFolder {
  fs::path path;
  explicit ConversionFolder(const std::string& job) {
    static std::atomic<unsigned> next{0};
    path = fs::path(processTempDir()) / (job + "-" + std::to_string(next++));
    fs::create_directories(path);
  }
  ConversionFolder(const ConversionFolder&) = delete;
  ConversionFolder& operator=(const ConversionFolder&) = delete;
  ~ConversionFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/// What becomes of the diagnostics of a run that succeeds.
enum class Notes {
  Pass,  ///< everything the tool printed, as it printed it
  Drop,  ///< its warnings and other lines, not its notes
};

/// Runs `tool args...` on FILE; the errors as documented for x3dClipTool, `what` naming the job in
/// messages ("its clips", "the model"). `hidden`, when not empty, is a path of the viewer's own
/// that the tool's messages call "the figure's model".
void runConverter(const Tool& tool, const std::vector<std::string>& args, const std::string& file,
                  const std::string& what, Notes notes, std::ostream& diagnostics, const std::string& hidden = {}) {
  ProcessOptions o;
  o.timeoutSeconds = kTimeoutSeconds;
  ProcessResult r = runProcess(tool.path, args, o);
  if (!r.started) throw std::runtime_error("cannot run " + tool.name + ": " + r.error);
  r.err = replaced(std::move(r.err), hidden, "the figure's model");
  if (r.timedOut) {
    diagnostics << r.err;
    throw std::runtime_error(tool.path + " took longer than " + std::to_string(int(kTimeoutSeconds)) +
                             " s converting " + what + " and was stopped");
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
                     tool.name + " cannot convert " + what + " (exit status " + std::to_string(r.exitStatus) + ")");
  }
  if (notes == Notes::Pass) {
    diagnostics << r.err;
  } else {
    const ToolOutput t = readToolOutput(r.err);
    for (const Diagnostic& d : t.diagnostics.items)
      if (d.severity != Severity::Note) diagnostics << d.format() << "\n";
    diagnostics << t.otherLines;
  }
  if (r.exitStatus != 0)
    throw std::runtime_error(
        tool.path + " ended " +
        (r.signal ? "by signal " + std::to_string(r.signal) : "with exit status " + std::to_string(r.exitStatus)) +
        " converting " + what);
}

Tool x3d2ogre() { return requireTool("HANIM_X3D2OGRE", "x3d2ogre", ".x3d files"); }

/// `x3d2ogre [--clips-only] FILE -o OUT --name STEM --force`.
void runX3d2ogre(const std::string& file, const std::string& out, const std::string& stem, bool clipsOnly,
                 const std::string& what, Notes notes, std::ostream& diagnostics) {
  std::vector<std::string> args;
  if (clipsOnly) args.push_back("--clips-only");
  for (const std::string& a : {file, std::string("-o"), out, std::string("--name"), stem, std::string("--force")})
    args.push_back(a);
  runConverter(x3d2ogre(), args, file, what, notes, diagnostics);
}

/// TMP/STEM.skeleton.xml, which x3d2ogre wrote, read.
SkeletonFile readConverted(const fs::path& folder, const std::string& stem) {
  const fs::path skeleton = folder / (stem + ".skeleton.xml");
  if (!fs::exists(skeleton)) throw std::runtime_error(x3d2ogre().path + " wrote no " + skeleton.filename().string());
  return readSkeletonXmlFile(skeleton.string());
}

SkeletonFile convertX3d(const std::string& file, std::ostream& diagnostics) {
  std::string stem = fs::path(file).stem().string();
  if (stem.empty()) stem = "clips";
  const ConversionFolder out("x3d2ogre");
  runX3d2ogre(file, out.path.string(), stem, true, "its clips", Notes::Pass, diagnostics);
  return readConverted(out.path, stem);
}

/// The model captures are retargeted onto, as bvh2hanim's --model file: written at the first
/// capture, removed with the loader.
class ModelFile {
 public:
  explicit ModelFile(const Skeleton* model) : model_(model && !model->bones.empty() ? model : nullptr) {}

  /// "" without a model.
  std::string path() {
    if (!model_) return "";
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!folder_) {
      auto folder = std::make_unique<ConversionFolder>("model");
      const std::string p = (folder->path / "model.skeleton.xml").string();
      writeFileAtomic(p, writeSkeletonXml(*model_, {}), true);
      folder_ = std::move(folder);
      path_ = p;
    }
    return path_;
  }

 private:
  const Skeleton* model_;
  std::mutex mutex_;
  std::unique_ptr<ConversionFolder> folder_;
  std::string path_;
};

SkeletonFile convertCapture(const std::string& file, ModelFile& modelFile, std::ostream& diagnostics) {
  const std::string model = modelFile.path();
  const ConversionFolder out("bvh2hanim");
  std::vector<std::string> args = {"--clips-only", file, "-o", out.path.string(), "--force"};
  if (!model.empty()) {
    args.push_back("--model");
    args.push_back(model);
  }
  runConverter(requireTool("HANIM_BVH2HANIM", "bvh2hanim", ".bvh files"), args, file, "the capture", Notes::Pass,
               diagnostics, model);
  // bvh2hanim names its output after the capture (its stem without .bvh), as the pha program's
  // converter names the clip
  std::vector<fs::path> written;
  for (const fs::directory_entry& e : fs::directory_iterator(out.path))
    if (e.path().extension() == ".x3d") written.push_back(e.path());
  if (written.size() != 1) throw std::runtime_error(findBvh2hanim() + " wrote no X3D file for " + file);
  const std::string x3d = written[0].string();
  const std::string stem = written[0].stem().string();
  try {
    runX3d2ogre(x3d, out.path.string(), stem, true, "the capture's clip", Notes::Drop, diagnostics);
  } catch (const InputError& e) {
    throw std::runtime_error("x3d2ogre cannot convert bvh2hanim's X3D of " + file + ": " + e.diagnostic.format());
  }
  return readConverted(out.path, stem);
}

bool isCapture(const std::string& file) { return file.size() > 4 && file.compare(file.size() - 4, 4, ".bvh") == 0; }

}  // namespace

std::string findX3d2ogre() { return findTool("HANIM_X3D2OGRE", "x3d2ogre"); }

std::string findBvh2hanim() { return findTool("HANIM_BVH2HANIM", "bvh2hanim"); }

pha::X3dClipLoader x3dClipTool(std::ostream& diagnostics, const Skeleton* model) {
  auto modelFile = std::make_shared<ModelFile>(model);
  return [&diagnostics, modelFile](const std::string& file) {
    return isCapture(file) ? convertCapture(file, *modelFile, diagnostics) : convertX3d(file, diagnostics);
  };
}

X3dModelConverter x3dModelTool(std::ostream& diagnostics) {
  return [&diagnostics](const std::string& file, const std::string& outDir, const std::string& stem, Diagnostics&) {
    // a model's conversion notes (sites, clips it has none of) concern the X3D file, not the run
    runX3d2ogre(file, outDir, stem, false, "the model", Notes::Drop, diagnostics);
  };
}

}  // namespace hanim::viewer
