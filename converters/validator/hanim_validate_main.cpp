// hanim-validate FILE... [--format text|json] [--loa N] [--werror] [--fix -o OUT [--force]]
// (architecture.md §4; rules in docs/hanim-validate.md).
#include "converters/validator/fix.h"
#include "converters/validator/validator.h"
#include "converters/x3d/scene.h"

#include "core/atomic_file.h"

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

const char* kUsage =
    "usage: hanim-validate FILE... [--format text|json] [--loa N] [--werror]\n"
    "       hanim-validate FILE --fix -o OUT [--force]\n"
    "Checks H-Anim naming, hierarchy, LOA, default pose, skin and version of X3D humanoids\n"
    "(.x3d, .x3dv, .wrl: XML, ClassicVRML or VRML97, gzipped or not, told by the content) and\n"
    "OGRE skeletons (.skeleton.xml).\n"
    "  --format text|json  diagnostics as GCC-style lines on stderr (default) or JSON on stdout\n"
    "  --loa N             check completeness against LOA N (0..4) instead of the declared loa\n"
    "  --werror            exit 1 on warnings too\n"
    "  --fix -o OUT        write a corrected copy in the input's encoding (aliases -> 2.0 names, DEF\n"
    "                      prefixes); never in place\n"
    "  --force             replace an existing OUT\n"
    "Exit status: 0 clean, 1 errors (or warnings with --werror), 2 usage error or unreadable file.\n";

int usageError(const std::string& msg) {
  std::cerr << "hanim-validate: error: " << msg << "\n" << kUsage;
  return 2;
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa, sb;
  return stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hanim;
  std::vector<std::string> files;
  std::string format = "text", out;
  bool werror = false, fix = false, force = false;
  validate::Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* opt) -> const char* {
      if (i + 1 >= argc) return nullptr;
      (void)opt;
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--version") {
      std::cout << "hanim-validate 1.0\n";
      return 0;
    } else if (a == "--format") {
      const char* v = value("--format");
      if (!v || (std::string(v) != "text" && std::string(v) != "json"))
        return usageError("--format takes 'text' or 'json'");
      format = v;
    } else if (a == "--loa") {
      const char* v = value("--loa");
      const std::string s = v ? v : "";
      if (s.size() != 1 || s[0] < '0' || s[0] > '4') return usageError("--loa takes a level of articulation 0..4");
      options.loa = s[0] - '0';
    } else if (a == "--werror") {
      werror = true;
    } else if (a == "--fix") {
      fix = true;
    } else if (a == "--force") {
      force = true;
    } else if (a == "-o") {
      const char* v = value("-o");
      if (!v) return usageError("-o needs a file name");
      out = v;
    } else if (a.size() > 1 && a[0] == '-') {
      return usageError("unknown option '" + a + "'");
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) return usageError("no input file");
  if (fix) {
    if (files.size() != 1) return usageError("--fix takes exactly one input file");
    if (out.empty()) return usageError("--fix needs -o OUT.x3d (the input is never changed)");
    if (out == files[0] || sameFile(out, files[0]))
      return usageError("-o must not be the input file (--fix never writes in place)");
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
      writeFileAtomic(out, scene->gzipped ? x3d::gzip(r.text) : r.text, force);  // as it was read
      fixNotes = r.notes;
      fixNotes.note(out, 0, 0,
                    "wrote " + out + ": " + std::to_string(r.renamed) + " name(s) renamed, " +
                        std::to_string(r.redefined) + " DEF(s) changed",
                    "fix.applied");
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
