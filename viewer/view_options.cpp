#include "viewer/view_options.h"

#include "core/atomic_file.h"
#include "viewer/model_loader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace hanim::viewer {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool exists(const std::string& p) {
  std::error_code ec;
  return !p.empty() && fs::exists(p, ec);
}

std::string join(const std::string& dir, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute() || dir.empty()) return p;
  return (fs::path(dir) / p).lexically_normal().string();
}

double number(const std::string& option, const std::string& v) { return cli::parseNumber(option, v, -1e12, 1e12); }

}  // namespace

void addModelInputOptions(cli::OptionTable& t, CommandLine& c) {
  pha::addModelOption(t, c.models, true);
  t.value(
      "--resources", "DIR", "an extra model folder (repeatable; before those of resources.cfg)",
      [&c](const std::string& v) { c.resourceDirs.push_back(v); }, true);
  t.value("--material", "NAME", "draw every submesh with this material",
          [&c](const std::string& v) { c.material = v; });
}

void addDisplayOptions(cli::OptionTable& t, CommandLine& c) {
  t.value("--size", "WxH", "window size (default 1024x768)", [&c](const std::string& v) {
    const size_t x = v.find('x');
    if (x == std::string::npos) throw UsageError("--size must look like 800x600, not '" + v + "'");
    c.width = int(cli::parseInteger("--size", v.substr(0, x), 16, 8192));
    c.height = int(cli::parseInteger("--size", v.substr(x + 1), 16, 8192));
    c.sizeGiven = true;
  });
  t.value("--skinning", "cpu|gpu",
          "skin in the vertex shader (gpu, default; a model that does not fit falls back to cpu) or on the CPU",
          [&c](const std::string& v) {
            if (v != "cpu" && v != "gpu") throw UsageError("--skinning must be cpu or gpu, not '" + v + "'");
            c.skinning = v == "gpu" ? SkinningMode::Gpu : SkinningMode::Cpu;
          });
  t.value("--shading", "vertex|fragment",
          "light per vertex (default; the same look on dense skins, faster on software OpenGL) or per pixel",
          [&c](const std::string& v) {
            if (v != "vertex" && v != "fragment")
              throw UsageError("--shading must be vertex or fragment, not '" + v + "'");
            c.shading = v == "vertex" ? Shading::Vertex : Shading::Fragment;
          });
}

void addPictureOptions(cli::OptionTable& t, CommandLine& c) {
  t.flag("--offscreen", "render without a window (with --screenshot or --frames)", [&c] { c.offscreen = true; });
  t.value("--time", "T", "the time of --screenshot, seconds",
          [&c](const std::string& v) { c.time = number("--time", v); });
  t.value("--screenshot", "OUT.png", "render one picture and exit", [&c](const std::string& v) { c.screenshot = v; });
}

void addForceOption(cli::OptionTable& t, CommandLine& c) {
  t.flag("--force", "replace existing output files", [&c] { c.force = true; });
}

void addGeneralOptions(cli::OptionTable& t, CommandLine& c) {
  t.group("");
  t.add({"--help", {"-h"}, "", "this text", false, [&c](const std::string&) { c.help = true; }});
  t.flag("--version", "the suite's version", [&c] { c.version = true; });
}

cli::OptionTable viewOptions(CommandLine& c) {
  cli::OptionTable t;
  addModelInputOptions(t, c);
  pha::addProgramOptions(t, c.choice);
  t.value("--clip", "NAME",
          "play one low-level clip: NAME in the model's skeleton, or dotted.module.clip from a clip file under ROOT",
          [&c](const std::string& v) { c.clip = v; });
  pha::addBlendOptions(t, c.blend);
  pha::addDiagnosticsOption(t, c.jsonDiagnostics, false);
  t.group("playing");
  t.value("--from", "T0", "play (and loop) from this time, seconds",
          [&c](const std::string& v) { c.from = number("--from", v); });
  t.value("--to", "T1", "play (and loop) up to this time, seconds",
          [&c](const std::string& v) { c.to = number("--to", v); });
  t.value("--speed", "F", "initial speed factor (default 1)",
          [&c](const std::string& v) { c.speed = cli::parseNumber("--speed", v, 1e-6, 1e6); });
  addDisplayOptions(t, c);
  t.group("pictures");
  addPictureOptions(t, c);
  t.value("--frames", "DIR",
          "render the play range as DIR/frame_00000.png ... (and DIR/animation.mp4 when ffmpeg is installed)",
          [&c](const std::string& v) { c.framesDir = v; });
  t.value("--fps", "N", "frames per second of --frames (default 30)",
          [&c](const std::string& v) { c.fps = cli::parseNumber("--fps", v, 1e-3, 1000.0); });
  addForceOption(t, c);
  t.flag("--bench", "frame time statistics (three figures, 800x600, MSAA off)", [&c] { c.bench = true; });
  t.value("--bench-frames", "N", "frames the bench renders (default 300)",
          [&c](const std::string& v) { c.benchFrames = int(cli::parseInteger("--bench-frames", v, 1, 1'000'000)); });
  addGeneralOptions(t, c);
  return t;
}

void takePositionalArguments(const std::vector<std::string>& positional, CommandLine& c) {
  if (!c.choice.config.empty()) c.config = c.choice.config;
  for (const std::string& a : positional) {
    if (endsWith(a, ".mesh.xml") || endsWith(a, ".mesh")) {
      c.models.push_back(a);
    } else if (endsWith(a, ".xml") && c.config.empty()) {
      c.config = a;
    } else if (!c.program && !endsWith(a, ".xml")) {
      c.program = a;
    } else {
      throw UsageError("unexpected argument '" + a + "'");
    }
  }
}

CommandLine parseCommandLine(int argc, const char* const* argv) {
  CommandLine c;
  takePositionalArguments(viewOptions(c).parse(std::vector<std::string>(argv + 1, argv + argc)), c);
  if (c.help || c.version) return c;
  if (c.from && c.to && *c.to <= *c.from) throw UsageError("--to must be greater than --from");
  if ((c.from && *c.from < 0) || (c.to && *c.to < 0)) throw UsageError("--from/--to must be >= 0");
  if (!c.screenshot.empty() && !c.framesDir.empty()) throw UsageError("--screenshot and --frames exclude each other");
  if (!c.screenshot.empty() || !c.framesDir.empty()) c.offscreen = true;
  if (c.time && c.screenshot.empty()) throw UsageError("--time needs --screenshot");
  return c;
}

std::string configFor(const CommandLine& cli) {
  if (!cli.config.empty()) return cli.config;
  return cli.program ? pha::findConfig(*cli.program) : std::string();
}

ViewSettings mergeSettings(const CommandLine& cli, const pha::Config* config) {
  ViewSettings s;
  const std::string cfgDir = config ? fs::path(config->path).parent_path().string() : std::string();
  s.resourceDirs = cli.resourceDirs;
  if (config) s.resourceDirs.insert(s.resourceDirs.end(), config->resourceDirs.begin(), config->resourceDirs.end());
  if (config && !cfgDir.empty()) s.resourceDirs.push_back(cfgDir);

  s.arguments = pha::entryArguments(config ? *config : pha::Config{}, cli.choice);
  std::string root = !cli.choice.root.empty() ? cli.choice.root : (config ? config->rootDir : std::string());
  if (cli.program) {
    // as given when it exists, else in the root directory (R11.4)
    s.program = *cli.program;
    if (!exists(s.program) && !root.empty() && exists(join(root, s.program))) s.program = join(root, s.program);
  } else if (config && !config->file.empty()) {
    s.program = config->file;  // resolved against rootDir by pha::readConfig
  }
  if (root.empty() && !s.program.empty()) root = fs::path(s.program).parent_path().string();
  s.root = root.empty() ? "." : root;

  std::vector<std::string> models = cli.models;
  if (models.empty() && config && !config->model.empty()) models.push_back(config->model);
  for (const std::string& m : models) {
    // As given when it exists; else by name in the resource folders. A "Jin.mesh" that is not there
    // (R11.4 names the OGRE mesh) is taken as Jin.mesh.xml, then the binary Jin.mesh, then the X3D
    // humanoid Jin.x3d it is converted from (a source tree holds only that).
    std::vector<std::string> candidates{m};
    if (endsWith(m, ".mesh") && !exists(m)) candidates = {m + ".xml", m, m.substr(0, m.size() - 5) + ".x3d"};
    std::string found;
    for (const std::string& c : candidates) {
      if (exists(c)) found = c;
      if (found.empty() && !fs::path(c).has_parent_path()) found = findInDirs(c, s.resourceDirs);
      if (!found.empty()) break;
    }
    if (found.empty())
      throw UsageError("model '" + m + "' not found (looked in the resource folders of resources.cfg)");
    s.models.push_back(found);
  }
  s.material = cli.material ? *cli.material : (config ? config->material : std::string());
  s.play.blendMode = cli.choice.mode ? cli.choice.mode : (config && config->transition ? config->transition : 2);
  s.play.transitions = cli.blend.transitions;
  s.play.interpolation.slerp = cli.blend.interpolation.rotation == pha::RotationInterpolation::Slerp;
  s.play.interpolation.spline = cli.blend.interpolation.translation == pha::TranslationInterpolation::Spline;
  s.play.blend = cli.blend;
  return s;
}

std::string usageText() {
  CommandLine scratch;
  return "usage: pha-view [CONFIG.xml] [FILE.pha] [--model MODEL]... [--root DIR] [options]\n\n"
         "Plays a PHA program (or one clip) on humanoids: OGRE .mesh.xml or binary .mesh, or X3D H-Anim files\n"
         "converted on the fly. CONFIG.xml is pha.config.xml (rootDir, model, material, transition, file;\n"
         "R11.4), by default the nearest one beside FILE.pha or above it; resources.cfg beside it lists the\n"
         "model folders. Options win over it.\n\n" +
         viewOptions(scratch).help() +
         "\nKeys: B faster, V slower, P pause, Space restart, R backwards, T transitions on/off,\n"
         "  I interpolation, M blend mode, , . step a frame (paused), arrows PageUp PageDown camera,\n"
         "  J L K O turn the model, S screenshot, H help, Esc/Q quit.  See docs/viewer.md.\n"
         "Exit status: 0 ok, 1 the input has problems, 2 usage error, unreadable input or unwritable output.\n";
}

}  // namespace hanim::viewer
