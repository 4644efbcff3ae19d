#include "pha/cli/program.h"

#include "converters/x3d2ogre/conversion.h"

#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <ostream>

namespace hanim::pha::cli {

namespace {

uint64_t parseLimit(const std::string& option, const std::string& value) {
  uint64_t v = 0;
  if (value.empty() || value.size() > 18 || value.find_first_not_of("0123456789") != std::string::npos)
    throw UsageError(option + " needs a whole number, not '" + value + "'");
  v = std::stoull(value);
  if (v == 0) throw UsageError(option + " must be at least 1");
  return v;
}

bool fileExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::string folderOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

}  // namespace

bool parseProgramOption(const std::vector<std::string>& args, size_t& i, ProgramOptions& o) {
  const std::string& a = args[i];
  auto value = [&]() -> std::string {
    if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
    return args[++i];
  };
  if (a == "--root") {
    o.root = value();
  } else if (a == "--config") {
    o.config = value();
  } else if (a == "--procedure") {
    o.procedure = value();
    if (o.procedure.empty()) throw UsageError("--procedure needs a name");
  } else if (a == "--mode") {
    const std::string v = value();
    if (v != "1" && v != "2" && v != "3") throw UsageError("--mode must be 1, 2 or 3 (R7.4), not '" + v + "'");
    o.mode = v[0] - '0';
  } else if (a == "--max-clips") {
    o.limits.maxClipInstances = parseLimit(a, value());
  } else if (a == "--max-depth") {
    const uint64_t v = parseLimit(a, value());
    // The expansion recurses once per level (a few hundred bytes of stack each): 10,000 levels
    // stay far below the default 8 MB stack.
    if (v > 10'000) throw UsageError("--max-depth must be at most 10000");
    o.limits.maxDepth = uint32_t(v);
  } else if (a == "--format") {
    const std::string v = value();
    if (v != "text" && v != "json") throw UsageError("--format must be text or json, not '" + v + "'");
    o.jsonDiagnostics = v == "json";
  } else if (!a.empty() && a[0] != '-' && o.file.empty()) {
    o.file = a;
  } else {
    return false;
  }
  ++i;
  return true;
}

std::string programOptionsHelp() {
  return "  --root DIR         the animation root ROOT (default: rootDir of pha.config.xml, else FILE's folder)\n"
         "  --config FILE      configuration (default: pha.config.xml beside FILE, when present)\n"
         "  --procedure NAME   the entry procedure of FILE's module (default: main)\n"
         "  --mode 1|2|3       blend mode (R7.4; default: the configuration's transition, else 2)\n"
         "  --max-clips N      most clip instances the program may expand to (default 1000000)\n"
         "  --max-depth N      deepest procedure nesting (default 256, at most 10000)\n"
         "  --format text|json diagnostics as FILE:LINE:COL lines on stderr (text) or JSON on stdout\n";
}

X3dClipLoader x3dClipLoader() {
  return [](const std::string& path) {
    Diagnostics ignored;  // conversion notes are not the PHA program's business
    return x3d::convertClipsFromX3d(path, ignored);
  };
}

Linked loadAndLink(const ProgramOptions& o, bool requireEntry, std::ostream& err) {
  Linked r;
  auto finish = [&](int status) {
    r.status = status;
    if (!o.jsonDiagnostics) err << r.diagnostics.format();
    return std::move(r);
  };
  std::string configPath = o.config;
  if (configPath.empty() && !o.file.empty() && fileExists(folderOf(o.file) + "/pha.config.xml"))
    configPath = folderOf(o.file) + "/pha.config.xml";
  if (!configPath.empty()) {
    if (!fileExists(configPath)) throw UsageError("cannot read configuration '" + configPath + "'");
    r.config = readConfig(configPath, r.diagnostics);
    if (r.diagnostics.hasErrors()) return finish(1);
  }
  const std::string file = o.file.empty() ? r.config.file : o.file;
  if (file.empty()) throw UsageError("no PHA file given (and no configuration naming one)");
  LoadOptions lo;
  lo.root = o.root;
  lo.config = r.config;
  lo.x3dClips = x3dClipLoader();
  try {
    r.program = loadProgram(file, lo, r.diagnostics);
  } catch (const UnreadableInput& e) {
    r.diagnostics.error(file, 0, 0, e.what(), "io");
    return finish(2);
  }
  LinkOptions link;
  link.procedure = o.procedure;
  link.requireEntry = requireEntry;
  link.mode = o.mode ? o.mode : (r.config.transition ? r.config.transition : 2);
  link.limits = o.limits;
  r.timeline = pha::link(r.program, link, r.diagnostics);
  return finish(r.diagnostics.hasErrors() ? 1 : 0);
}

std::string diagnosticsJson(const Diagnostics& d) {
  nlohmann::ordered_json j;
  j["diagnostics"] = nlohmann::ordered_json::array();
  for (const Diagnostic& x : d.items) {
    nlohmann::ordered_json e;
    e["severity"] = severityName(x.severity);
    e["file"] = x.file;
    e["line"] = x.line;
    e["column"] = x.column;
    e["message"] = x.message;
    e["rule"] = x.rule;
    if (!x.suggestion.empty()) e["suggestion"] = x.suggestion;
    j["diagnostics"].push_back(e);
  }
  j["summary"] = {{"errors", d.count(Severity::Error)},
                  {"warnings", d.count(Severity::Warning)},
                  {"notes", d.count(Severity::Note)}};
  return j.dump() + "\n";
}

}  // namespace hanim::pha::cli
