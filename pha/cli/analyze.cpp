// `pha analyze FILE.pha --model MODEL [--json] [--plot OUT.png] [--fps N] [--from T0 --to T1]
//  [--force] [blending and program options]`: per-transition quality figures.
#include "pha/analyze.h"
#include "core/atomic_file.h"
#include "core/output_policy.h"
#include "pha/analyze_plot.h"
#include "pha/cli/blend_options.h"
#include "pha/cli/program.h"

#include <cstdlib>
#include <iostream>

namespace hanim::pha::cli {
namespace {

struct AnalyzeCommand {
  BlendCommandOptions blend;
  PlotOptions plot;
  std::string png;
  bool json = false;
  double fps = 120.0;
};

OptionTable analyzeOptions(AnalyzeCommand& a) {
  OptionTable t;
  addBlendCommandOptions(t, a.blend, true);
  t.group("analysis");
  t.flag("--json", "the figures as JSON (docs/blending.md)", [&a] { a.json = true; });
  t.value("--plot", "OUT.png", "joint angles over time, transition windows shaded (top: blended, bottom: none)",
          [&a](const std::string& v) { a.png = v; });
  t.value("--fps", "N", "sampling rate (default 120)",
          [&a](const std::string& v) { a.fps = hanim::cli::parseNumber("--fps", v, 1.0, 10000.0); });
  t.value("--from", "T", "plot from this time (seconds)",
          [&a](const std::string& v) { a.plot.from = hanim::cli::parseNumber("--from", v, 0.0, 1e7); });
  t.value("--to", "T", "plot up to this time (seconds)",
          [&a](const std::string& v) { a.plot.to = hanim::cli::parseNumber("--to", v, 0.0, 1e7); });
  return t;
}

int runAnalyze(const std::vector<std::string>& args) {
  AnalyzeCommand an;
  takeProgramFile(analyzeOptions(an).parse(args), an.blend.program);
  BlendCommandOptions& c = an.blend;
  PlotOptions& plot = an.plot;
  const std::string& png = an.png;
  const bool json = an.json;
  const double fps = an.fps;
  if (!png.empty()) {
    try {
      outputFormatOf(png, "png", {{"png", {".png"}}}, "--plot");
    } catch (const OutputError& e) {
      std::cerr << e.diagnostic.format() << "\n";
      return kExitUsage;
    }
  }
  requireModel(c);
  BlendInputs in;
  if (const int status = loadBlendInputs(c, png, in)) return status;
  const Timeline& tl = *in.linked.timeline;
  return runBlendWork("analyse", [&] {
    ProgramAnalysis a = analyzeProgram(tl, in.model.skeleton, c.settings, fps);
    trimAnalysis(a, plot.from, plot.to);  // --from/--to trim the table too; numbers stay the whole program's
    std::cout << (json ? analysisJson(a, tl) : analysisTable(a));
    if (png.empty()) return;
    plot.fps = fps;
    plot.model = requireModel(c);  // the plot's title names the model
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
  return {"analyze", "FILE.pha --model MODEL [--json] [--plot OUT.png] [options]",
          "per-transition quality figures: length, pose gap, angular-velocity jump with/without blending", runAnalyze,
          [] {
            static AnalyzeCommand scratch;
            return analyzeOptions(scratch);
          }};
}

}  // namespace hanim::pha::cli
