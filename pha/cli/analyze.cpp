// `pha analyze FILE.pha --model SKELETON.skeleton.xml|MESH.mesh.xml [--json] [--plot OUT.png]
//  [--fps N] [--from T0 --to T1] [--force] [blending options]`: per-transition quality figures.
#include "pha/analyze.h"
#include "core/atomic_file.h"
#include "pha/analyze_plot.h"
#include "pha/cli/blend_options.h"
#include "pha/cli/program.h"

#include <cstdlib>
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
  BlendCommandOptions c;
  PlotOptions plot;
  std::string png;
  bool json = false;
  double fps = 120.0;
  for (size_t i = 0; i < args.size();) {
    const std::string& a = args[i];
    if (a == "--json") {
      json = true;
      ++i;
    } else if (a == "--plot") {
      png = optionValue(args, i);
    } else if (a == "--fps") {
      fps = number(a, optionValue(args, i), 1.0, 10000.0);
    } else if (a == "--from") {
      plot.from = number(a, optionValue(args, i), 0.0, 1e7);
    } else if (a == "--to") {
      plot.to = number(a, optionValue(args, i), 0.0, 1e7);
    } else if (!parseBlendCommandOption(args, i, c)) {
      throw UsageError("unknown option '" + a + "'");
    }
  }
  requireModel(c);
  BlendInputs in;
  if (const int status = loadBlendInputs(c, png, in)) return status;
  const Timeline& tl = *in.linked.timeline;
  return runBlendWork("analyse", [&] {
    const ProgramAnalysis a = analyzeProgram(tl, in.model.skeleton, c.settings, fps);
    std::cout << (json ? analysisJson(a, tl) : analysisTable(a));
    if (png.empty()) return;
    plot.fps = fps;
    const Plot p = plotProgram(tl, in.model.skeleton, c.settings, plot);
    writeFileAtomic(png, p.png, c.force);
    if (!json) {
      std::cout << "plot " << png << ":";
      for (size_t i = 0; i < p.joints.size(); ++i) std::cout << " " << p.colours[i] << "=" << p.joints[i];
      std::cout << "\n";
    }
  });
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
