// pha-view: plays PHA programs (or one clip) on converted humanoids; see docs/viewer.md.
#include "core/atomic_file.h"
#include "core/diagnostics_json.h"
#include "core/model_input.h"
#include "core/ogre_xml.h"
#include "core/output_policy.h"
#include "core/tool_process.h"
#include "viewer/clip_resolver.h"
#include "viewer/frame_bench.h"
#include "viewer/headless_display.h"
#include "viewer/mannequin.h"
#include "viewer/pha_source.h"
#include "viewer/view_options.h"
#include "viewer/viewer.h"
#include "viewer/x3d_clip_tool.h"
#include "viewer/x_display.h"

#include <malloc.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

namespace fs = std::filesystem;
using namespace hanim;
using namespace hanim::viewer;

namespace {

/// --diagnostics json: the run's diagnostics are gathered and printed as one JSON document at
/// the end (core/diagnostics_json.h); text: each batch as FILE:LINE:COL lines on stderr.
bool jsonDiagnostics = false;
Diagnostics gathered;

void printDiagnostics(const Diagnostics& d) {
  if (jsonDiagnostics) {
    gathered.items.insert(gathered.items.end(), d.items.begin(), d.items.end());
    return;
  }
  for (const Diagnostic& x : d.items) std::cerr << x.format() << "\n";
}

/// DIR/animation.mp4 from the frames DIR/frame_%05d.png, by ffmpeg when it is on PATH (a note
/// otherwise). Written to a temporary name first, then renamed.
int encodeVideo(const CommandLine& cli) {
  const std::string mp4 = (fs::path(cli.framesDir) / "animation.mp4").string();
  if (findOnPath("ffmpeg").empty()) {
    std::cout << "note: ffmpeg is not installed, so no " << mp4
              << " was made (install ffmpeg, or encode the PNG frames with any tool)\n";
    return 0;
  }
  std::error_code ec;
  prepareOutputFile(mp4, cli.force);  // OutputError [io.exists]: exit 2
  const std::string tmp = (fs::path(cli.framesDir) / ".animation.tmp.mp4").string();
  char fps[32];
  std::snprintf(fps, sizeof fps, "%g", cli.fps);
  const ProcessResult r =
      runProcess("ffmpeg", {"-loglevel", "error", "-y", "-framerate", fps, "-i", cli.framesDir + "/frame_%05d.png",
                            "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", tmp});
  std::cerr << r.err;
  if (!r.succeeded()) {
    fs::remove(tmp, ec);
    std::cerr << mp4 << ": error: ffmpeg failed" << (r.started ? "" : ": " + r.error) << "\n";
    return 1;
  }
  fs::rename(tmp, mp4, ec);
  std::cout << "wrote " << mp4 << "\n";
  return 0;
}

int writeFrames(Viewer& v, const CommandLine& cli) {
  const double from = v.clock().from(), to = v.clock().to();
  const long n = std::max(1L, std::lround((to - from) * cli.fps));
  prepareOutputFolder(cli.framesDir);
  OutputSet out(cli.force);
  for (long i = 0; i < n; ++i) {
    v.clock().seek(from + double(i) / cli.fps);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05ld.png", i);
    out.add((fs::path(cli.framesDir) / name).string(), Viewer::encodePng(v.capture()));
  }
  out.commit();
  std::cout << "wrote " << n << " frames (" << from << " s to " << to << " s at " << cli.fps << " fps) to "
            << cli.framesDir << "\n";
  return encodeVideo(cli);
}

// The passes of a run, in order. A pass that ends the run returns its exit status.

/// 1. The command line; --help and --version end here.
std::optional<int> parseArguments(int argc, char** argv, CommandLine& cli) {
  try {
    cli = parseCommandLine(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "pha-view: " << e.what() << "\n" << usageText();
    return 2;
  }
  if (cli.help) {
    std::cout << usageText();
    return 0;
  }
  if (cli.version) {
    std::cout << versionLine("pha-view") << "\n";
    return 0;
  }
  return std::nullopt;
}

/// 1b. The outputs, before any work (core/output_policy.h): a picture's name ends in .png, an
/// existing one is replaced only with --force, missing folders are made.
void checkOutputs(const CommandLine& cli) {
  if (!cli.screenshot.empty()) {
    outputFormatOf(cli.screenshot, "png", {{"png", {".png"}}}, "--screenshot");
    prepareOutputFile(cli.screenshot, cli.force);
  }
  if (!cli.framesDir.empty()) prepareOutputFolder(cli.framesDir);
}

/// 2. The configuration file under the options, and the inputs it names checked.
std::optional<int> resolveSettings(const CommandLine& cli, Diagnostics& report, ViewSettings& settings) {
  std::optional<pha::Config> config;
  if (const std::string path = configFor(cli); !path.empty()) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      std::cerr << path << ": error: cannot read the configuration file [R11.4]\n";
      return 2;
    }
    config = pha::readConfig(path, report);
    if (report.hasErrors()) {
      printDiagnostics(report);
      return 1;
    }
  }
  try {
    settings = mergeSettings(cli, config ? &*config : nullptr);
  } catch (const UsageError& e) {
    printDiagnostics(report);
    std::cerr << "pha-view: " << e.what() << "\n";
    return 2;
  }
  if (!settings.program.empty() && !fs::exists(settings.program)) {
    std::cerr << settings.program << ": error: cannot read the PHA file [io]\n";
    return 2;
  }
  if (settings.models.empty() && !cli.bench) {
    std::cerr << "pha-view: no model: give --model FILE (.mesh.xml, .mesh or an X3D humanoid), or `model` in "
                 "pha.config.xml\n";
    return 2;
  }
  return std::nullopt;
}

/// 3. An X display: a private Xvfb for off-screen work when DISPLAY is unset; then the display
/// checked (it opens, it has GLX and a visual VTK can draw in) and Xlib's errors made a message.
/// Every display failure is one `[view.display]` error with exit status 2, never a signal.
std::optional<int> prepareDisplay(const CommandLine& cli) {
  const bool headless = cli.offscreen || cli.bench;
  std::string problem = headless ? ensureDisplay() : std::string();
  if (problem.empty()) problem = displayProblem();
  if (!problem.empty()) {
    std::cerr << displayFailureMessage("pha-view", problem, headless) << "\n";
    return kDisplayExitStatus;
  }
  installXErrorHandlers("pha-view", headless);
  return std::nullopt;
}

/// 4. The window (or off-screen picture) and how figures are skinned and lit.
ViewerOptions viewerOptions(const CommandLine& cli) {
  ViewerOptions vo;
  vo.offscreen = cli.offscreen || cli.bench;
  vo.width = cli.bench && !cli.sizeGiven ? 800 : cli.width;
  vo.height = cli.bench && !cli.sizeGiven ? 600 : cli.height;
  vo.skinning = cli.skinning;
  vo.shading = cli.shading;
  return vo;
}

/// The built-in ~20k-vertex mannequin as a model (its material script read from memory).
ViewerModel mannequinModel() {
  Mannequin q = makeMannequin();
  ViewerModel vm;
  vm.meshFile = "(built-in mannequin)";
  vm.mesh = q.mesh;
  vm.skeleton.skeleton = q.skeleton;
  vm.skeleton.clips = q.clips;
  Diagnostics ignore;
  vm.materials.addScript(q.materialScript, "(built-in mannequin).material", "", ignore);
  return vm;
}

/// 5. The models; --bench shows three humanoids: the given models repeated, or the mannequin.
std::vector<ViewerModel> loadModels(const ViewSettings& settings, const CommandLine& cli, Diagnostics& report) {
  std::vector<ViewerModel> models;
  for (const std::string& m : settings.models) models.push_back(loadAnyModel(m, settings.resourceDirs, report));
  if (!cli.bench) return models;
  std::vector<ViewerModel> three;
  for (size_t i = 0; i < 3; ++i) three.push_back(models.empty() ? mannequinModel() : models[i % models.size()]);
  return three;
}

/// 6. What every figure plays: --clip, else the program, else its model's first animation.
void chooseSources(Viewer& viewer, const CommandLine& cli, const ViewSettings& settings, Diagnostics& report) {
  const std::string clip = cli.clip;
  const std::string program = settings.program, root = settings.root, procedure = cli.choice.procedure;
  const pha::LinkLimits limits = cli.choice.limits;
  const auto arguments = settings.arguments;
  viewer.setSettings(settings.play);
  viewer.setSourceFactory([=](const Figure& f, const PlaySettings& s) -> std::unique_ptr<AnimationSource> {
    if (!clip.empty()) {
      auto src = std::make_unique<ClipSource>(resolveClip(clip, root, f.model()));
      src->configure(s);
      return src;
    }
    if (!program.empty()) return makePhaSource({program, root, procedure, limits, arguments}, f.skeleton(), s);
    if (!f.model().skeleton.clips.empty()) {
      const Clip& c = f.model().skeleton.clips[0];
      auto src = std::make_unique<ClipSource>(c, f.skeleton(), f.skeleton(), f.model().skeletonFile);
      src->configure(s);
      return src;
    }
    return nullptr;
  });
  if (program.empty() && clip.empty() && viewer.figure(0).source())
    report.note("", 0, 0,
                "no program or --clip given: playing the model's first animation '" +
                    viewer.figure(0).model().skeleton.clips[0].name + "'");
}

/// 7. Speed, play range, the start, and the camera on the figures.
void startClock(Viewer& viewer, const CommandLine& cli) {
  viewer.clock().setSpeed(cli.speed);
  if (cli.from || cli.to) viewer.clock().setRange(cli.from.value_or(0.0), cli.to.value_or(viewer.clock().length()));
  viewer.clock().restart();
  viewer.frameCamera();
}

/// 8. What was asked for: frame-time figures, a picture, a frame sequence, or the window.
int produceOutput(Viewer& viewer, const CommandLine& cli) {
  if (cli.bench) {
    const BenchStats st = runBench(viewer, cli.benchFrames);
    std::cout << formatBench(st, viewer);
    return 0;
  }
  if (!cli.screenshot.empty()) {
    if (cli.time) viewer.clock().seek(*cli.time);
    viewer.writeScreenshot(cli.screenshot, cli.force);
    std::cout << "wrote " << cli.screenshot << " (t = " << viewer.clock().time() << " s)\n";
    return 0;
  }
  if (!cli.framesDir.empty()) return writeFrames(viewer, cli);
  if (cli.offscreen) {
    std::cerr << "pha-view: --offscreen needs --screenshot OUT.png or --frames DIR\n";
    return 2;
  }
  viewer.run();
  return 0;
}

int run(int argc, char** argv) {
  CommandLine cli;
  if (const auto done = parseArguments(argc, argv, cli)) return *done;
  jsonDiagnostics = cli.jsonDiagnostics;
  checkOutputs(cli);
  Diagnostics report;
  ViewSettings settings;
  if (const auto done = resolveSettings(cli, report, settings)) return *done;
  if (const auto done = prepareDisplay(cli)) return *done;
  Viewer viewer(viewerOptions(cli));
  for (ViewerModel& m : loadModels(settings, cli, report))
    viewer.addFigure(std::make_unique<Figure>(std::move(m), settings.material, report));
  for (const std::string& n : viewer.notes()) report.note("", 0, 0, n);
  chooseSources(viewer, cli, settings, report);
  printDiagnostics(report);
  startClock(viewer, cli);
  return produceOutput(viewer, cli);
}

}  // namespace

int main(int argc, char** argv) {
  // VTK rebuilds its vertex and index buffers every frame the skinned points change; with glibc's
  // defaults those multi-megabyte blocks go back to the kernel and come back as page faults each
  // frame (about half of the render CPU time, measured with perf). Keep freed memory instead.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  int status = 0;
  try {
    status = run(argc, argv);
  } catch (const OutputError& e) {
    std::cerr << e.diagnostic.format() << "\n";
    status = kExitUsage;
  } catch (const InputError& e) {
    std::cerr << e.diagnostic.format() << "\n";
    status = e.diagnostic.rule == "io" ? 2 : 1;  // unreadable file: 2 (architecture.md §4)
  } catch (const SourceError& e) {
    std::cerr << e.what();
    status = 1;
  } catch (const std::exception& e) {
    std::cerr << "pha-view: error: " << e.what() << "\n";
    status = 1;
  }
  if (jsonDiagnostics) std::cout << diagnosticsJson(gathered).dump() << "\n";
  return status;
}
