// `pha check FILE.pha [program options]`: parse and link; diagnostics only (architecture.md §4).
#include "pha/blender.h"
#include "pha/cli/program.h"

#include <iostream>

namespace hanim::pha::cli {
namespace {

OptionTable checkOptions(ProgramOptions& o) {
  OptionTable t;
  addProgramCommandOptions(t, o, true);
  return t;
}

int runCheck(const std::vector<std::string>& args) {
  ProgramOptions o;
  takeProgramFile(checkOptions(o).parse(args), o);
  // Every module read is checked whole (D4.11); the entry procedure is required, so the exit
  // status is 0 exactly when `pha timeline` with the same options succeeds.
  Linked l = loadAndLink(o, true, std::cerr);
  if (l.status == 0 && l.timeline) {
    // What `pha timeline` adds: the automatic transition lengths and their R7.5 warnings.
    const Diagnostics blend = fillTransitionLengths(*l.timeline);
    if (!o.jsonDiagnostics) std::cerr << blend.format();
    l.diagnostics.items.insert(l.diagnostics.items.end(), blend.items.begin(), blend.items.end());
  }
  if (o.jsonDiagnostics) std::cout << diagnosticsJson(l.diagnostics);
  if (l.status == 0 && !o.jsonDiagnostics) {
    std::cout << l.program.entryFile << ": ok: " << l.program.modules.size() << " module(s), "
              << l.program.clipFiles.size() << " clip file(s)";
    if (l.timeline)
      std::cout << ", " << l.timeline->module << "." << l.timeline->procedure << " plays "
                << l.timeline->instances.size() << " clip(s) in " << l.timeline->seconds << " s";
    std::cout << "\n";
  }
  return l.status;
}

}  // namespace

Subcommand checkSubcommand() {
  return {"check", "FILE.pha [options]", "parse and link a program; print every problem (exit 1 when there are errors)",
          runCheck, [] {
            static ProgramOptions scratch;
            return checkOptions(scratch);
          }};
}

}  // namespace hanim::pha::cli
