// `pha analyze FILE.pha --model SKELETON.skeleton.xml|MESH.mesh.xml [--json] [--plot OUT.png]
//  [--fps N] [--from T0 --to T1] [--force] [blending options]`: per-transition quality figures.
#include "pha/analyze.h"
#include "core/atomic_file.h"
#include "pha/analyze_plot.h"
#include "pha/cli/blend_options.h"
#include "pha/cli/program.h"

#include <cstdlib>
#include <fstream>
#include <iostream>

namespace hanim::pha::cli {
namespace {

double number(const std::string& option, const std::string& v, double lo, double hi) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end || !(d >= lo) || !(d <= hi))
    throw UsageError(option + " must be a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not '" +
                     v + "'");
  return d;
}

int runAnalyze(const std::vector<std::string>& args) {
  ProgramOptions o;
  BlendSettings settings;
  PlotOptions plot;
  std::string model, png;
  bool json = false, force = false;
  double fps = 120.0;
  for (size_t i = 0; i < args.size();) {
    const std::string& a = args[i];
    auto value = [&]() {
      if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
      i += 2;
      return args[i - 1];
    };
    try {
      if (a == "--model") {
        model = value();
      } else if (a == "--json") {
        json = true;
        ++i;
      } else if (a == "--plot") {
        png = value();
      } else if (a == "--fps") {
        fps = number(a, value(), 1.0, 10000.0);
      } else if (a == "--from") {
        plot.from = number(a, value(), 0.0, 1e7);
      } else if (a == "--to") {
        plot.to = number(a, value(), 0.0, 1e7);
      } else if (a == "--force") {
        force = true;
        ++i;
      } else if (!parseBlendOption(args, i, settings) && !parseProgramOption(args, i, o)) {
        throw UsageError("unknown option '" + a + "'");
      }
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
  }
  if (model.empty()) throw UsageError("--model SKELETON.skeleton.xml (or MESH.mesh.xml) is required");
  if (!png.empty() && !force && std::ifstream(png).good()) {
    std::cerr << png << ": error: the output exists; use --force to replace it\n";
    return 2;
  }
  Model m;
  if (const int status = loadModelForCli(model, m, std::cerr)) return status;
  Linked l = loadAndLink(o, true, std::cerr);
  if (l.status != 0 || !l.timeline) return l.status ? l.status : 1;
  if (o.mode) settings.mode = BlendMode(o.mode);
  try {
    const ProgramAnalysis a = analyzeProgram(*l.timeline, m.skeleton, settings, fps);
    std::cout << (json ? analysisJson(a, *l.timeline) : analysisTable(a));
    if (!png.empty()) {
      plot.fps = fps;
      const Plot p = plotProgram(*l.timeline, m.skeleton, settings, plot);
      writeFileAtomic(png, p.png, force);
      if (!json) {
        std::cout << "plot " << png << ":";
        for (size_t i = 0; i < p.joints.size(); ++i) std::cout << " " << p.colours[i] << "=" << p.joints[i];
        std::cout << "\n";
      }
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: cannot analyse: " << e.what() << "\n";
    return 1;
  } catch (const std::runtime_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace

Subcommand analyzeSubcommand() {
  return {"analyze", "FILE.pha --model SKELETON.skeleton.xml|MESH.mesh.xml [--json] [--plot OUT.png]",
          "per-transition quality figures: length, pose gap, angular-velocity jump with/without blending", runAnalyze,
          "  --model FILE       the model: OGRE .skeleton.xml or .mesh.xml\n"
          "  --json             the figures as JSON (docs/blending.md)\n"
          "  --plot OUT.png     joint angles over time, transition windows shaded (top: blended, bottom: none)\n"
          "  --fps N            sampling rate (default 120)\n"
          "  --from T --to T    plot only this time range (seconds)\n"
          "  --force            replace an existing plot\n" +
              blendOptionsHelp() + programOptionsHelp()};
}

}  // namespace hanim::pha::cli
