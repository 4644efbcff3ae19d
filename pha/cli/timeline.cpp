// `pha timeline FILE.pha [--root DIR] [--procedure NAME] [--mode 1|2|3] [--json]`: the flat
// timeline as a table or as the JSON of architecture.md §5.
#include "pha/blender.h"
#include "pha/cli/program.h"
#include "pha/timeline_format.h"

#include <iostream>

namespace hanim::pha::cli {
namespace {

OptionTable timelineOptions(ProgramOptions& o, bool& json) {
  OptionTable t;
  addProgramCommandOptions(t, o, true);
  t.group("output");
  t.flag("--json", "the timeline as JSON (architecture.md §5)", [&json] { json = true; });
  return t;
}

int runTimeline(const std::vector<std::string>& args) {
  ProgramOptions o;
  bool json = false;
  takeProgramFile(timelineOptions(o, json).parse(args), o);
  Linked l = loadAndLink(o, true, std::cerr);
  if (o.jsonDiagnostics && (l.status != 0 || !json)) std::cout << diagnosticsJson(l.diagnostics);
  if (l.status != 0 || !l.timeline) return l.status ? l.status : 1;
  // The automatic transition lengths (R7.3), R7.5 clamping and mode-3 starts need clip data: the
  // blending stage computes them on the skeleton of the first clip file (clips attach by bone
  // name, R11.1), so "seconds" is filled in for every transition.
  const Diagnostics blend = fillTransitionLengths(*l.timeline);  // mode: the timeline's (--mode)
  std::cerr << blend.format();
  std::cout << (json ? timelineJson(*l.timeline) : timelineTable(*l.timeline));
  return 0;
}

}  // namespace

Subcommand timelineSubcommand() {
  return {"timeline", "FILE.pha [--json] [options]",
          "link a program and print its flat timeline (a table, or JSON with --json)", runTimeline, [] {
            static ProgramOptions scratch;
            static bool json = false;
            return timelineOptions(scratch, json);
          }};
}

}  // namespace hanim::pha::cli
