#include "viewer/view_options.h"

#include "core/atomic_file.h"
#include "core/xml_document.h"
#include "viewer/model_loader.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace hanim::viewer {

namespace {

double parseNumber(const std::string& opt, const std::string& v) {
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size() || errno != 0 || !std::isfinite(d))
    throw UsageError(opt + ": '" + v + "' is not a number");
  return d;
}

int parseInt(const std::string& opt, const std::string& v) {
  const double d = parseNumber(opt, v);
  if (d != std::floor(d) || std::fabs(d) > 1e9) throw UsageError(opt + ": '" + v + "' is not an integer");
  return int(d);
}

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

}  // namespace

CommandLine parseCommandLine(int argc, const char* const* argv) {
  CommandLine c;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      c.help = true;
    } else if (a == "--version") {
      c.version = true;
    } else if (a == "--model" || a == "-m") {
      c.models.push_back(value());
    } else if (a == "--root") {
      c.root = value();
    } else if (a == "--material") {
      c.material = value();
    } else if (a == "--transition" || a == "--mode") {
      const int m = parseInt(a, value());
      if (m < 1 || m > 3) throw UsageError(a + " must be 1, 2 or 3 (pha-spec R7.4)");
      c.blendMode = m;
    } else if (a == "--resources") {
      c.resourceDirs.push_back(value());
    } else if (a == "--clip") {
      c.clip = value();
    } else if (a == "--procedure") {
      c.procedure = value();
    } else if (a == "--from") {
      c.from = parseNumber(a, value());
    } else if (a == "--to") {
      c.to = parseNumber(a, value());
    } else if (a == "--speed") {
      c.speed = parseNumber(a, value());
      if (!(c.speed > 0.0)) throw UsageError("--speed must be > 0");
    } else if (a == "--no-transitions") {
      c.noTransitions = true;
    } else if (a == "--rotation") {
      const std::string v = value();
      if (v != "lerp" && v != "slerp") throw UsageError("--rotation must be lerp or slerp");
      c.interpolation.slerp = v == "slerp";
    } else if (a == "--translation") {
      const std::string v = value();
      if (v != "linear" && v != "spline") throw UsageError("--translation must be linear or spline");
      c.interpolation.spline = v == "spline";
    } else if (a == "--offscreen") {
      c.offscreen = true;
    } else if (a == "--time") {
      c.time = parseNumber(a, value());
    } else if (a == "--screenshot") {
      c.screenshot = value();
    } else if (a == "--frames") {
      c.framesDir = value();
    } else if (a == "--fps") {
      c.fps = parseNumber(a, value());
      if (!(c.fps > 0.0) || c.fps > 1000.0) throw UsageError("--fps must be in (0, 1000]");
    } else if (a == "--force") {
      c.force = true;
    } else if (a == "--bench") {
      c.bench = true;
    } else if (a == "--bench-frames") {
      c.benchFrames = parseInt(a, value());
      if (c.benchFrames < 1) throw UsageError("--bench-frames must be >= 1");
    } else if (a == "--skinning") {
      const std::string v = value();
      if (v != "cpu" && v != "gpu") throw UsageError("--skinning must be cpu or gpu");
      c.skinning = v == "gpu" ? SkinningMode::Gpu : SkinningMode::Cpu;
    } else if (a == "--shading") {
      const std::string v = value();
      if (v != "vertex" && v != "fragment") throw UsageError("--shading must be vertex or fragment");
      c.shading = v == "vertex" ? Shading::Vertex : Shading::Fragment;
    } else if (a == "--size") {
      const std::string v = value();
      const size_t x = v.find('x');
      if (x == std::string::npos) throw UsageError("--size must look like 800x600");
      c.width = parseInt(a, v.substr(0, x));
      c.height = parseInt(a, v.substr(x + 1));
      if (c.width < 16 || c.height < 16 || c.width > 8192 || c.height > 8192)
        throw UsageError("--size: each side must be in 16..8192");
      c.sizeGiven = true;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError("unknown option '" + a + "' (see --help)");
    } else if (endsWith(a, ".xml") && c.config.empty() && !endsWith(a, ".mesh.xml")) {
      c.config = a;
    } else if (endsWith(a, ".mesh.xml")) {
      c.models.push_back(a);
    } else if (!c.program) {
      c.program = a;
    } else {
      throw UsageError("unexpected argument '" + a + "'");
    }
  }
  if (c.from && c.to && *c.to <= *c.from) throw UsageError("--to must be greater than --from");
  if ((c.from && *c.from < 0) || (c.to && *c.to < 0)) throw UsageError("--from/--to must be >= 0");
  if (!c.screenshot.empty() && !c.framesDir.empty()) throw UsageError("--screenshot and --frames exclude each other");
  if (!c.screenshot.empty() || !c.framesDir.empty()) c.offscreen = true;
  if (c.time && c.screenshot.empty()) throw UsageError("--time needs --screenshot");
  return c;
}

std::vector<std::string> readResourcesCfg(const std::string& path, Diagnostics& report) {
  std::vector<std::string> dirs;
  const std::string text = readFile(path);
  const std::string base = fs::path(path).parent_path().string();
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
    size_t s = line.find_first_not_of(" \t");
    if (s == std::string::npos || line[s] == '#' || line[s] == '[') continue;
    line = line.substr(s);
    const size_t eq = line.find('=');
    if (eq == std::string::npos) {
      report.warning(path, n, 1, "expected TYPE=LOCATION (e.g. FileSystem=models)", "R11.4");
      continue;
    }
    const std::string kind = line.substr(0, eq), loc = line.substr(eq + 1);
    if (kind != "FileSystem") {
      report.warning(path, n, 1, "resource kind '" + kind + "' is not supported (only FileSystem)", "R11.4");
      continue;
    }
    dirs.push_back(join(base, loc));
  }
  return dirs;
}

ConfigFile readConfigFile(const std::string& path, Diagnostics& report) {
  ConfigFile cfg;
  cfg.path = path;
  XmlDocument doc = XmlDocument::parseFile(path);
  const std::string base = fs::path(path).parent_path().string();
  for (xmlNode* n = doc.root()->children; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    const std::string name(nodeName(n));
    std::optional<std::string> v = attribute(n, "value");
    if (!v) {
      int count = 0;
      for (xmlAttr* a = n->properties; a; a = a->next) ++count;
      if (count == 1) {
        v = attribute(n, reinterpret_cast<const char*>(n->properties->name));
      } else if (count == 0) {
        xmlChar* t = xmlNodeGetContent(n);
        std::string s = t ? reinterpret_cast<const char*>(t) : "";
        xmlFree(t);
        const size_t b = s.find_first_not_of(" \t\r\n"), e = s.find_last_not_of(" \t\r\n");
        if (b != std::string::npos) v = s.substr(b, e - b + 1);
      }
    }
    if (name != "rootDir" && name != "model" && name != "material" && name != "transition" && name != "file") {
      report.warning(path, lineOf(n), doc.columnOf(n),
                     "unknown setting <" + name + "> ignored (known: rootDir, model, material, transition, file)",
                     "R11.4");
      continue;
    }
    if (!v) throw InputError(path, lineOf(n), doc.columnOf(n), "<" + name + "> has no value attribute", "R11.4");
    if (name == "rootDir") cfg.rootDir = join(base, *v);
    if (name == "model") cfg.model = *v;
    if (name == "material") cfg.material = *v;
    if (name == "file") cfg.file = *v;
    if (name == "transition") {
      if (*v != "1" && *v != "2" && *v != "3")
        throw InputError(path, lineOf(n), doc.columnOf(n),
                         "transition must be 1 or 2 (or 3, insertion), not '" + *v + "'", "R11.4");
      cfg.transition = std::stoi(*v);
    }
  }
  const std::string res = join(base.empty() ? "." : base, "resources.cfg");
  if (exists(res)) cfg.resourceDirs = readResourcesCfg(res, report);
  return cfg;
}

ViewSettings mergeSettings(const CommandLine& cli, const ConfigFile* config) {
  ViewSettings s;
  const std::string cfgDir = config ? fs::path(config->path).parent_path().string() : std::string();
  s.resourceDirs = cli.resourceDirs;
  if (config) s.resourceDirs.insert(s.resourceDirs.end(), config->resourceDirs.begin(), config->resourceDirs.end());
  if (config && !cfgDir.empty()) s.resourceDirs.push_back(cfgDir);

  std::string root = cli.root ? *cli.root : (config && config->rootDir ? *config->rootDir : std::string());
  if (cli.program) {
    // as given when it exists, else in the root directory (R11.4)
    s.program = *cli.program;
    if (!exists(s.program) && !root.empty() && exists(join(root, s.program))) s.program = join(root, s.program);
  } else if (config && config->file) {
    s.program = join(root.empty() ? cfgDir : root, *config->file);
  }
  if (root.empty() && !s.program.empty()) root = fs::path(s.program).parent_path().string();
  s.root = root.empty() ? "." : root;

  std::vector<std::string> models = cli.models;
  if (models.empty() && config && config->model) models.push_back(*config->model);
  for (const std::string& m : models) {
    if (exists(m) && !endsWith(m, ".mesh")) {
      s.models.push_back(m);
      continue;
    }
    std::string found = fs::path(m).has_parent_path() ? std::string() : findInDirs(m, s.resourceDirs);
    // "Jin.mesh" (R11.4 names the OGRE mesh) is read in its XML form, Jin.mesh.xml
    if (endsWith(m, ".mesh")) {
      if (exists(m + ".xml"))
        found = m + ".xml";
      else if (found.empty() && !fs::path(m).has_parent_path())
        found = findInDirs(m + ".xml", s.resourceDirs);
    }
    if (found.empty())
      throw UsageError("model '" + m + "' not found (looked in the resource folders of resources.cfg)");
    s.models.push_back(found);
  }
  s.material = cli.material ? *cli.material : (config && config->material ? *config->material : std::string());
  s.play.blendMode = cli.blendMode ? *cli.blendMode : (config && config->transition ? *config->transition : 2);
  s.play.transitions = !cli.noTransitions;
  s.play.interpolation = cli.interpolation;
  return s;
}

std::string usageText() {
  return R"(usage: pha-view [CONFIG.xml] [FILE.pha] [--model M.mesh.xml]... [--root DIR] [options]

Plays a PHA program (or one clip) on converted humanoids (OGRE .mesh.xml + .skeleton.xml).
  CONFIG.xml            pha.config.xml (rootDir, model, material, transition, file; R11.4);
                        resources.cfg beside it lists the model folders. Options win over it.
  FILE.pha              the program (as given, else looked up in the root directory)
  --model M.mesh.xml    a model; repeat for several side by side
  --root DIR            animation root (default: rootDir, else the PHA file's folder)
  --resources DIR       an extra model folder (repeatable)
  --material NAME       draw every submesh with this material
  --procedure NAME      entry procedure (default main)
  --clip NAME           play one low-level clip: NAME in the model's skeleton, or
                        dotted.module.clip from a clip file under the root
  --transition 1|2|3    blend mode (R7.4; default 2)   --no-transitions  join clips directly
  --rotation lerp|slerp --translation linear|spline    interpolation (R7.7; key I cycles)
  --from T0 --to T1     play (and loop) only this fragment, seconds
  --speed F             initial speed factor (default 1)
  --size WxH            window size (default 1024x768)
  --offscreen --time T --screenshot OUT.png    render one picture and exit
  --frames DIR --fps N  render a PNG sequence of the play range (DIR/frame_00000.png ...),
                        plus DIR/animation.mp4 when ffmpeg is installed
  --force               replace existing output files
  --skinning cpu|gpu    skin in the vertex shader (gpu, default; a model that does not fit
                        falls back to cpu with a note) or on the CPU every frame
  --shading vertex|fragment   light the figures per vertex (default; same look on dense
                        skins, much faster on software OpenGL) or per pixel (VTK's own)
  --bench [--bench-frames N]   frame time statistics (three figures, 800x600, MSAA off)
  --help, --version
Keys: B faster, V slower, P pause, Space restart, R backwards, T transitions on/off,
  I interpolation, M blend mode, , . step a frame (paused), arrows PageUp PageDown camera,
  J L K O turn the model, S screenshot, H help, Esc/Q quit.  See docs/viewer.md.
Exit status: 0 ok, 1 the input has problems, 2 usage error or unreadable file.
)";
}

}  // namespace hanim::viewer
