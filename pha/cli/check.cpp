// `pha check FILE.pha [--root DIR]`: parse and link; diagnostics only (architecture.md §4).
#include "pha/cli/program.h"

#include <iostream>

namespace hanim::pha::cli {
namespace {

int runCheck(const std::vector<std::string>& args) {
  ProgramOptions o;
  for (size_t i = 0; i < args.size();) {
    if (!parseProgramOption(args, i, o)) throw UsageError("unknown option '" + args[i] + "'");
  }
  // A module without `main` is a library: checked, not an error (D4.11) — unless --procedure asks.
  const bool explicitEntry = o.procedure != "main";
  Linked l = loadAndLink(o, explicitEntry, std::cerr);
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
  return {"check", "FILE.pha [--root DIR] [--procedure NAME] [--format text|json]",
          "parse and link a program; print its problems (exit 1 when there are errors)", runCheck,
          programOptionsHelp()};
}

}  // namespace hanim::pha::cli
