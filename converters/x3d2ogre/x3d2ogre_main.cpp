// x3d2ogre: X3D H-Anim humanoids and their animations -> OGRE XML (architecture.md §4).
#include "converters/x3d2ogre/conversion.h"
#include "converters/x3d2ogre/gltf_export.h"
#include "core/atomic_file.h"
#include "core/cli_options.h"
#include "core/diagnostics_json.h"
#include "core/output_policy.h"

#include <nlohmann/json.hpp>

#include <dirent.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

using namespace hanim;
using namespace hanim::x3d;

namespace {

const char* kIntro = R"(Usage: x3d2ogre INPUT... [options]

Converts X3D (XML encoding) H-Anim humanoids and their animations to OGRE 1.12 XML.
For Foo.x3d it writes DIR/Foo.mesh.xml, DIR/Foo.skeleton.xml and DIR/Foo.material (--gltf: and Foo.glb).
INPUT may be a folder: every *.x3d file in it is converted.

)";

const char* kOutro = R"(
Diagnostics go to stderr as FILE:LINE:COL: severity: message [rule].
Exit status: 0 success, 1 an input has problems (conversion failed), 2 usage error, unreadable input
or unwritable output.
)";

struct Options {
  std::vector<std::string> inputs;
  std::string outDir = ".";
  std::string name;
  bool clipsOnly = false, binary = false, gltf = false, keepNames = false, json = false, force = false;
  bool normalized = false, help = false, version = false;
  int jobs = 1;
  std::string xsltDir;
};

[[noreturn]] void usage(const std::string& msg) {
  std::fprintf(stderr, "x3d2ogre: %s\nTry 'x3d2ogre --help'.\n", msg.c_str());
  std::exit(2);
}

bool exists(const std::string& p) {
  struct stat st {};
  return stat(p.c_str(), &st) == 0;
}

bool isDir(const std::string& p) {
  struct stat st {};
  return stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

/// The command line's one table (core/cli_options.h): --help prints its help().
cli::OptionTable optionTable(Options& o) {
  cli::OptionTable t;
  t.group("outputs");
  t.value("-o", "DIR", "output folder (default: the current folder; created if missing)",
          [&o](const std::string& v) { o.outDir = v; });
  t.value("--name", "NAME", "output base name instead of the input's (one input only)", [&o](const std::string& v) {
    if (v.empty() || v.find('/') != std::string::npos)
      throw cli::UsageError("--name must be a non-empty file name without '/'");
    o.name = v;
  });
  t.flag("--clips-only", "write only NAME.skeleton.xml (skeleton and animations): clip libraries for PHA",
         [&o] { o.clipsOnly = true; });
  t.flag("--binary", "also write .mesh/.skeleton with `OgreXMLConverter -q -o`", [&o] { o.binary = true; });
  t.flag("--gltf", "also write NAME.glb (glTF 2.0 binary: skinned mesh, materials, every clip)",
         [&o] { o.gltf = true; });
  t.flag("--force", "replace existing outputs", [&o] { o.force = true; });
  t.group("conversion");
  t.flag("--keep-names", "keep H-Anim 1.x joint names (default: mapped to 2.0 names, with a note)",
         [&o] { o.keepNames = true; });
  t.value("-j", "N", "convert N files in parallel (default 1)",
          [&o](const std::string& v) { o.jobs = int(cli::parseInteger("-j", v, 1, 256)); });
  t.value("--xslt-dir", "DIR", "use the stylesheets skeleton.xsl and mesh.xsl from DIR", [&o](const std::string& v) {
    if (!isDir(v)) throw cli::UsageError("--xslt-dir '" + v + "' is not a folder");
    o.xsltDir = v;
  });
  t.flag("--normalized", "print the normalised H-Anim document the stylesheets read (one input), write nothing",
         [&o] { o.normalized = true; });
  t.group("reports");
  t.value("--report", "json", "print a JSON report (joints, bones, vertices, clips, every diagnostic) on stdout",
          [&o](const std::string& v) {
            if (v != "json") throw cli::UsageError("--report accepts only 'json', not '" + v + "'");
            o.json = true;
          });
  t.add({"--diagnostics",
         {"--format"},
         "text|json",
         "diagnostics as FILE:LINE:COL lines on stderr (text, default), or json: the JSON report",
         false,
         [&o](const std::string& v) {
           if (v != "text" && v != "json") throw cli::UsageError("--diagnostics must be text or json, not '" + v + "'");
           o.json = o.json || v == "json";
         }});
  t.group("");
  t.add({"--help", {"-h"}, "", "this text", false, [&o](const std::string&) { o.help = true; }});
  t.flag("--version", "the suite's version", [&o] { o.version = true; });
  return t;
}

Options parse(int argc, char** argv) {
  Options o;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() > 2 && a.rfind("-j", 0) == 0 && a.find_first_not_of("0123456789", 2) == std::string::npos) {
      args.push_back("-j");  // -j4, as make takes it
      args.push_back(a.substr(2));
    } else {
      args.push_back(a);
    }
  }
  const cli::OptionTable table = optionTable(o);
  try {
    o.inputs = table.parse(args);
  } catch (const cli::UsageError& e) {
    usage(e.what());
  }
  if (o.help) {
    std::fputs((kIntro + table.help() + kOutro).c_str(), stdout);
    std::exit(0);
  }
  if (o.version) {
    std::printf("%s\n", versionLine("x3d2ogre").c_str());
    std::exit(0);
  }
  if (o.inputs.empty()) usage("no input file");
  return o;
}

/// Expands folders into their *.x3d files (sorted, not recursive).
std::vector<std::string> expandInputs(const std::vector<std::string>& in) {
  std::vector<std::string> out;
  for (const std::string& p : in) {
    if (!isDir(p)) {
      out.push_back(p);
      continue;
    }
    std::vector<std::string> files;
    if (DIR* d = opendir(p.c_str())) {
      while (dirent* e = readdir(d)) {
        std::string n = e->d_name;
        if (n.size() > 4 && n.compare(n.size() - 4, 4, ".x3d") == 0)
          files.push_back(p + (p.back() == '/' ? "" : "/") + n);
      }
      closedir(d);
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) usage("folder '" + p + "' holds no .x3d file");
    out.insert(out.end(), files.begin(), files.end());
  }
  return out;
}

std::string stem(const std::string& path) {
  std::string b = path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  if (b.size() > 4 && b.compare(b.size() - 4, 4, ".x3d") == 0) b = b.substr(0, b.size() - 4);
  return b;
}

/// Runs a program without a shell; returns its exit status (127 when it cannot be started).
int runProgram(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return 127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

struct Result {
  std::string input;
  int exit = 0;  // 0, 1, 2
  Diagnostics diags;
  ConversionSummary summary;
  std::vector<std::string> outputs;
  bool converted = false;
};

/// Converts OGRE XML to binary in a private temporary folder; returns the binary bytes.
std::string toBinary(const std::string& xmlText, const std::string& fileName, const std::string& binaryName,
                     Diagnostics& d, const std::string& input) {
  char tmpl[] = "/tmp/x3d2ogre.XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("cannot create a temporary folder");
  const std::string dir = tmpl;
  const std::string in = dir + "/" + fileName, out = dir + "/" + binaryName, log = dir + "/OgreXMLConverter.log";
  std::string bytes;
  int rc = 0;
  try {
    writeFileAtomic(in, xmlText, true);
    rc = runProgram({"OgreXMLConverter", "-q", "-o", "-log", log, in, out});
    if (rc == 0) bytes = readFile(out);
  } catch (...) {
    rc = -1;
  }
  std::string logText;
  if (rc != 0 && exists(log)) {
    try {
      logText = readFile(log);
    } catch (...) {
    }
  }
  for (const std::string& f : {in, out, log}) std::remove(f.c_str());
  rmdir(dir.c_str());
  if (rc == 127) throw std::runtime_error("--binary: OgreXMLConverter is not installed (package ogre-1.12-tools)");
  if (rc != 0) {
    std::string last;
    for (size_t p = logText.rfind('\n', logText.size() >= 2 ? logText.size() - 2 : 0);
         p != std::string::npos && last.empty();) {
      last = logText.substr(p + 1);
      break;
    }
    d.error(input, 0, 0,
            "OgreXMLConverter rejected " + fileName + " (exit " + std::to_string(rc) + ")" +
                (last.empty() ? "" : ": " + last),
            "ogre.convert");
    return {};
  }
  return bytes;
}

Result convertOne(const std::string& input, const Options& o) {
  Result r;
  r.input = input;
  ConvertOptions co;
  co.name = o.name;
  co.clipsOnly = o.clipsOnly;
  co.keepNames = o.keepNames;
  co.xsltDir = o.xsltDir;
  try {
    Conversion c = convertX3d(input, co, r.diags);
    r.summary = c.summary;
    if (r.diags.hasErrors()) {
      r.exit = 1;  // broken references: nothing is written
      return r;
    }
    std::vector<std::pair<std::string, std::string>> files;  // name, content
    files.push_back({c.baseName + ".skeleton.xml", c.skeletonXml});
    if (!o.clipsOnly && !c.meshXml.empty()) {
      files.push_back({c.baseName + ".mesh.xml", c.meshXml});
      files.push_back({c.baseName + ".material", c.materialScript});
    }
    if (o.gltf) {
      // Written with the others (one OutputSet): a failure anywhere leaves none of them.
      std::string glb = conversionGlb(c, r.diags);
      files.push_back({c.baseName + ".glb", std::move(glb)});
    }
    if (o.binary) {
      std::string sk = toBinary(c.skeletonXml, c.baseName + ".skeleton.xml", c.baseName + ".skeleton", r.diags, input);
      if (r.diags.hasErrors()) throw 1;
      files.push_back({c.baseName + ".skeleton", sk});
      if (!c.meshXml.empty()) {
        std::string me = toBinary(c.meshXml, c.baseName + ".mesh.xml", c.baseName + ".mesh", r.diags, input);
        if (r.diags.hasErrors()) throw 1;
        files.push_back({c.baseName + ".mesh", me});
      }
    }
    OutputSet out(o.force);
    char inReal[PATH_MAX];
    const bool haveIn = realpath(input.c_str(), inReal) != nullptr;
    for (auto& [name, content] : files) {
      const std::string path = o.outDir + "/" + name;
      char outReal[PATH_MAX];
      if (haveIn && realpath(path.c_str(), outReal) && std::strcmp(inReal, outReal) == 0)
        throw std::runtime_error("output " + path + " would overwrite the input");
      if (!o.force && exists(path)) {
        r.diags.error(path, 0, 0, kOutputExists, "io.exists");
        r.exit = 2;
        return r;
      }
      out.add(path, content);
    }
    out.commit();
    for (auto& f : files) r.outputs.push_back(o.outDir + "/" + f.first);
    r.converted = true;
    r.exit = r.diags.hasErrors() ? 1 : 0;
  } catch (const InputError& e) {
    r.diags.items.push_back(e.diagnostic);
    r.exit = (e.diagnostic.rule == "io") ? 2 : 1;
  } catch (int) {
    r.exit = 1;
  } catch (const std::exception& e) {
    r.diags.error(input, 0, 0, e.what(), "internal");
    r.exit = 1;
  }
  return r;
}

nlohmann::json toJson(const Result& r) {
  nlohmann::json f;
  f["file"] = r.input;
  f["status"] = r.converted ? "converted" : "failed";
  if (r.converted) {
    f["humanoid"] = r.summary.humanoid;
    f["joints"] = r.summary.joints;
    f["bones"] = r.summary.bones;
    f["vertices"] = r.summary.vertices;
    f["triangles"] = r.summary.triangles;
    f["submeshes"] = r.summary.submeshes;
    f["height"] = r.summary.height;
    f["outputs"] = r.outputs;
    nlohmann::json clips = nlohmann::json::array();
    for (const ClipSummary& c : r.summary.clips)
      clips.push_back(
          {{"name", c.name}, {"length", c.length}, {"tracks", c.tracks}, {"keys", c.keys}, {"source", c.source}});
    f["clips"] = clips;
    nlohmann::json nodes = nlohmann::json::array();
    std::map<std::string, size_t> counts;
    for (const CoverageEntry& e : r.summary.coverage) {
      nlohmann::json j{
          {"type", e.type}, {"node", e.node}, {"line", e.place.line}, {"column", e.place.column}, {"in", e.in}};
      if (!e.name.empty()) j[e.in == "diagnostic" ? "rule" : "name"] = e.name;
      if (e.place.file != r.input) j["file"] = e.place.file;
      nodes.push_back(std::move(j));
      ++counts[e.in == "diagnostic" ? "diagnosed" : e.in == "empty" || e.in == "skipped" ? e.in : "converted"];
    }
    f["coverage"] = {{"nodes", r.summary.coverage.size()}, {"converted", counts["converted"]},
                     {"diagnosed", counts["diagnosed"]},   {"empty", counts["empty"]},
                     {"skipped", counts["skipped"]},       {"entries", nodes}};
  }
  nlohmann::json ds = nlohmann::json::array();
  for (const Diagnostic& d : r.diags.items) ds.push_back(nlohmann::json::parse(diagnosticJson(d).dump()));
  f["diagnostics"] = ds;
  f["summary"] = nlohmann::json::parse(diagnosticsSummaryJson(r.diags).dump());
  return f;
}

}  // namespace

/// `--normalized`: the document the stylesheets read, on stdout.
int printNormalized(const std::string& input, const Options& o) {
  ConvertOptions co;
  co.clipsOnly = o.clipsOnly;
  Diagnostics diags;
  int status = 0;
  try {
    std::fputs(normalizedDocument(input, co, diags).c_str(), stdout);
  } catch (const InputError& e) {
    diags.items.push_back(e.diagnostic);
    status = e.diagnostic.rule == "io" ? 2 : 1;
  }
  diags.sortByPlace(input);
  for (const Diagnostic& d : diags.items) std::fprintf(stderr, "%s\n", d.format().c_str());
  return status;
}

int main(int argc, char** argv) {
  Options o = parse(argc, argv);
  if (o.normalized) {
    if (o.inputs.size() != 1 || isDir(o.inputs[0])) usage("--normalized takes exactly one input file");
    return printNormalized(o.inputs[0], o);
  }
  const std::vector<std::string> inputs = expandInputs(o.inputs);
  if (!o.name.empty() && inputs.size() > 1) usage("--name needs exactly one input");
  {
    std::set<std::string> stems;
    for (const std::string& in : inputs)
      if (!stems.insert(o.name.empty() ? stem(in) : o.name).second)
        usage("two inputs would write the same outputs ('" + stem(in) + "')");
  }
  try {
    prepareOutputFolder(o.outDir);
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s\n", e.diagnostic.format().c_str());
    return kExitUsage;
  }
  std::vector<Result> results(inputs.size());
  std::atomic<size_t> next{0}, done{0};
  std::mutex progressMutex;
  const bool progress = inputs.size() > 1 && isatty(2);
  auto worker = [&] {
    for (size_t i; (i = next++) < inputs.size();) {
      results[i] = convertOne(inputs[i], o);
      const size_t n = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progressMutex);
        const int width = 30, filled = int(width * n / inputs.size());
        std::fprintf(stderr, "\r[%s%s] %zu/%zu", std::string(size_t(filled), '#').c_str(),
                     std::string(size_t(width - filled), ' ').c_str(), n, inputs.size());
        std::fflush(stderr);
      }
    }
  };
  std::vector<std::thread> pool;
  const int threads = std::min<int>(o.jobs, int(inputs.size()));
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (progress) std::fprintf(stderr, "\r%*s\r", 60, "");
  int exitCode = 0;
  nlohmann::json report{{"files", nlohmann::json::array()}};
  for (const Result& r : results) {
    for (const Diagnostic& d : r.diags.items) std::fprintf(stderr, "%s\n", d.format().c_str());
    exitCode = std::max(exitCode, r.exit);
    if (o.json) report["files"].push_back(toJson(r));
  }
  if (o.json) std::printf("%s\n", report.dump(2).c_str());
  return exitCode;
}
