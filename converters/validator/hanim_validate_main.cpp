// hanim-validate FILE... [--diagnostics text|json] [--loa N] [--werror] [--fix -o OUT.x3d [--force]]
// (architecture.md §4; rules in docs/hanim-validate.md).
#include "converters/validator/fix.h"
#include "converters/validator/validator.h"
#include "converters/x3d/scene.h"

#include "core/atomic_file.h"
#include "core/cli_options.h"
#include "core/output_policy.h"

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char* kIntro =
    "usage: hanim-validate FILE... [--diagnostics text|json] [--loa N] [--werror]\n"
    "       hanim-validate FILE.x3d --fix -o OUT.x3d [--force]\n"
    "Checks H-Anim naming, hierarchy, LOA, default pose, skin and version of X3D humanoids\n"
    "(.x3d, XML encoding) and OGRE skeletons (.skeleton.xml).\n\n";
const char* kOutro =
    "\nExit status: 0 clean, 1 errors (or warnings with --werror), 2 usage error, unreadable input or\n"
    "unwritable output.\n";

struct Settings {
  bool json = false, werror = false, fix = false, force = false, help = false, version = false;
  std::string out;
  hanim::validate::Options options;
};

/// The command line's one table (core/cli_options.h): --help prints its help().
hanim::cli::OptionTable optionTable(Settings& s) {
  using hanim::cli::UsageError;
  hanim::cli::OptionTable t;
  t.add({"--diagnostics",
         {"--format"},
         "text|json",
         "diagnostics as FILE:LINE:COL lines on stderr (text, default) or JSON on stdout",
         false,
         [&s](const std::string& v) {
           if (v != "text" && v != "json") throw UsageError("--diagnostics must be text or json, not '" + v + "'");
           s.json = v == "json";
         }});
  t.value("--loa", "N", "check completeness against LOA N (0..4) instead of the declared loa",
          [&s](const std::string& v) { s.options.loa = int(hanim::cli::parseInteger("--loa", v, 0, 4)); });
  t.flag("--werror", "exit 1 on warnings too", [&s] { s.werror = true; });
  t.flag("--fix", "write a corrected copy to -o (aliases -> 2.0 names, DEF prefixes); never in place",
         [&s] { s.fix = true; });
  t.value("-o", "OUT.x3d", "the corrected copy of --fix", [&s](const std::string& v) { s.out = v; });
  t.flag("--force", "replace an existing OUT", [&s] { s.force = true; });
  t.add({"--help", {"-h"}, "", "this text", false, [&s](const std::string&) { s.help = true; }});
  t.flag("--version", "the suite's version", [&s] { s.version = true; });
  return t;
}

std::string usageText() {
  Settings scratch;
  return kIntro + optionTable(scratch).help() + kOutro;
}

int usageError(const std::string& msg) {
  std::cerr << "hanim-validate: error: " << msg << "\n" << usageText();
  return 2;
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa, sb;
  return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hanim;
  Settings settings;
  std::vector<std::string> files;
  try {
    files = optionTable(settings).parse(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const cli::UsageError& e) {
    return usageError(e.what());
  }
  if (settings.help) {
    std::cout << usageText();
    return 0;
  }
  if (settings.version) {
    std::cout << versionLine("hanim-validate") << "\n";
    return 0;
  }
  const bool werror = settings.werror, fix = settings.fix, force = settings.force;
  const std::string& out = settings.out;
  const std::string format = settings.json ? "json" : "text";
  const validate::Options& options = settings.options;
  if (files.empty()) return usageError("no input file");
  if (fix) {
    if (files.size() != 1) return usageError("--fix takes exactly one input file");
    if (out.empty()) return usageError("--fix needs -o OUT.x3d (the input is never changed)");
    if (out == files[0] || sameFile(out, files[0]))
      return usageError("-o must not be the input file (--fix never writes in place)");
    try {
      prepareOutputFile(out, force);
    } catch (const OutputError& e) {
      std::cerr << e.diagnostic.format() << "\n";
      return kExitUsage;
    }
  } else if (!out.empty()) {
    return usageError("-o is only used with --fix");
  }

  std::vector<validate::FileReport> reports;
  for (const std::string& f : files) reports.push_back(validate::validateFile(f, options));

  int status = validate::exitStatus(reports, werror);
  Diagnostics fixNotes;
  if (fix && !reports[0].unreadable) {
    try {
      std::unique_ptr<x3d::Scene> scene = x3d::Scene::load(files[0]);
      validate::FixResult r = validate::fixScene(*scene);
      writeFileAtomic(out, r.text, force);
      fixNotes = r.notes;
      fixNotes.note(out, 0, 0,
                    "wrote " + out + ": " + std::to_string(r.renamed) + " name(s) renamed, " +
                        std::to_string(r.redefined) + " DEF(s) changed",
                    "fix.applied");
    } catch (const OutputError& e) {
      std::cerr << e.diagnostic.format() << "\n";
      return kExitUsage;
    } catch (const InputError& e) {
      fixNotes.items.push_back(e.diagnostic);
      status = std::max(status, 1);
    } catch (const std::exception& e) {
      std::cerr << "hanim-validate: error: " << e.what() << "\n";
      return 2;
    }
  }

  if (format == "json") {
    std::cout << validate::formatJson(reports);
    std::cerr << fixNotes.format();
  } else {
    std::cerr << validate::formatText(reports) << fixNotes.format();
    std::cout << validate::formatSummary(reports);
  }
  return status;
}
