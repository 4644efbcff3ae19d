// bvh2hanim: BVH motion captures -> H-Anim 2.0 humanoids with their motion as one clip
// (architecture.md §4, docs/bvh2hanim.md).
#include "converters/bvh2hanim/conversion.h"
#include "core/atomic_file.h"
#include "core/cli_options.h"
#include "core/diagnostics_json.h"
#include "core/output_policy.h"

#include <nlohmann/json.hpp>

#include <atomic>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

using namespace hanim;
using namespace hanim::bvh;

namespace {

const char* kIntro = R"(Usage: bvh2hanim IN.bvh... -o DIR [options]

Converts BVH motion captures to H-Anim 2.0 humanoids: for IN.bvh it writes DIR/IN.x3d, an X3D
humanoid (joints named by the name map, x_ names for the joints it does not know, metres, +Y up,
standing on Y = 0 in the first frame) with the motion as one clip named IN.

)";

const char* kOutro = R"(
Diagnostics go to stderr as FILE:LINE:COL: severity: message [rule].
Exit status: 0 success, 1 an input has problems (nothing written for it), 2 usage error, unreadable
input or unwritable output.
)";

struct Options {
  std::vector<std::string> inputs;
  std::string outDir;
  std::string map = "auto";
  Units units = Units::Auto;
  std::string name;
  std::string model;
  bool clipsOnly = false;
  bool json = false, force = false, help = false, version = false;
  int jobs = 1;
};

[[noreturn]] void usage(const std::string& msg) {
  std::fprintf(stderr, "bvh2hanim: %s\nTry 'bvh2hanim --help'.\n", msg.c_str());
  std::exit(kExitUsage);
}

cli::OptionTable optionTable(Options& o) {
  cli::OptionTable t;
  t.group("outputs");
  t.value("-o", "DIR", "output folder (required; created if missing)", [&o](const std::string& v) { o.outDir = v; });
  t.value("--name", "NAME", "output stem, humanoid and clip name instead of the input's (one input only)",
          [&o](const std::string& v) {
            if (v.empty() || v.find('/') != std::string::npos)
              throw cli::UsageError("--name must be a non-empty file name without '/'");
            o.name = v;
          });
  t.flag("--clips-only", "write only the skeleton and the motion (no mannequin shapes): a clip file for PHA",
         [&o] { o.clipsOnly = true; });
  t.flag("--force", "replace existing outputs", [&o] { o.force = true; });
  t.group("conversion");
  t.value("--map", "cmu|mixamo|biovision|auto|FILE.tsv",
          "joint names: a built-in family, detected from the names (auto, default), or a TSV file of "
          "bvh_name<TAB>hanim_name lines",
          [&o](const std::string& v) {
            if (v.empty()) throw cli::UsageError("--map needs a family or a file");
            o.map = v;
          });
  t.value("--units", "auto|cm|m|in",
          "the capture's unit (auto, default: the family's, else inferred from the figure's height)",
          [&o](const std::string& v) {
            if (v == "auto")
              o.units = Units::Auto;
            else if (v == "cm")
              o.units = Units::Centimetres;
            else if (v == "m")
              o.units = Units::Metres;
            else if (v == "in")
              o.units = Units::Inches;
            else
              throw cli::UsageError("--units must be auto, cm, m or in, not '" + v + "'");
          });
  t.value("--model", "MODEL.x3d|MODEL.skeleton.xml",
          "retarget onto this humanoid: its skeleton with the capture's motion re-expressed for its default "
          "pose, the root's translation scaled by the legs' lengths",
          [&o](const std::string& v) {
            if (v.empty()) throw cli::UsageError("--model needs a file");
            o.model = v;
          });
  t.value("-j", "N", "convert N files in parallel (default 1)",
          [&o](const std::string& v) { o.jobs = int(cli::parseInteger("-j", v, 1, 256)); });
  t.group("reports");
  t.value("--report", "json",
          "print a JSON report on stdout: per file its output, scale, frames, frame time, every joint's "
          "H-Anim name, the unmapped joints and the diagnostics",
          [&o](const std::string& v) {
            if (v != "json") throw cli::UsageError("--report accepts only 'json', not '" + v + "'");
            o.json = true;
          });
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
      args.push_back("-j");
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
    std::printf("%s\n", versionLine("bvh2hanim").c_str());
    std::exit(0);
  }
  if (o.inputs.empty()) usage("no input file");
  if (o.outDir.empty()) usage("no output folder (-o DIR)");
  if (!o.name.empty() && o.inputs.size() > 1) usage("--name needs exactly one input");
  return o;
}

struct Result {
  std::string input, output, model;
  int exit = 0;
  Diagnostics diags;
  BvhConversion conversion;
  bool converted = false;
};

Result convertOne(const std::string& input, const Options& o, const NameMap* map, const Skeleton* model) {
  Result r;
  r.input = input;
  r.model = o.model;
  try {
    BvhConvertOptions co;
    co.humanoid.map = map;
    co.humanoid.units = o.units;
    co.humanoid.clipName = o.name.empty() ? bvhStem(input) : o.name;
    co.model = model;
    co.modelName = o.model;
    co.clipsOnly = o.clipsOnly;
    r.output = o.outDir + "/" + co.humanoid.clipName + ".x3d";
    r.conversion = convertBvhFile(input, co, r.diags);
    char inReal[PATH_MAX], outReal[PATH_MAX];
    if (realpath(input.c_str(), inReal) && realpath(r.output.c_str(), outReal) && std::strcmp(inReal, outReal) == 0)
      throw OutputError(r.output, 0, 0, "the output would overwrite the input", "io");
    prepareOutputFile(r.output, o.force);
    writeFileAtomic(r.output, r.conversion.x3d, o.force);
    r.converted = true;
  } catch (const InputError& e) {
    r.diags.items.push_back(e.diagnostic);
    r.exit = e.diagnostic.rule.rfind("io", 0) == 0 ? kExitUsage : 1;
  } catch (const std::exception& e) {
    r.diags.error(input, 0, 0, e.what(), "internal");
    r.exit = 1;
  }
  r.diags.sortByPlace(input);
  return r;
}

nlohmann::ordered_json toJson(const Result& r) {
  nlohmann::ordered_json f;
  f["file"] = r.input;
  f["status"] = r.converted ? "converted" : "failed";
  if (r.converted) {
    const HumanoidConversion& h = r.conversion.humanoid;
    f["output"] = r.output;
    f["map"] = h.family;
    f["scale"] = h.scale;
    f["height"] = h.height;
    f["turned"] = h.turned;
    f["facedBack"] = h.facedBack;
    f["frames"] = r.conversion.frames;
    f["frameTime"] = r.conversion.frameTime;
    nlohmann::ordered_json joints = nlohmann::ordered_json::array();
    for (const JointName& j : h.joints) {
      nlohmann::ordered_json e{{"bvh", j.bvh}, {"hanim", j.hanim}};
      if (j.folded) e["folded"] = true;
      joints.push_back(std::move(e));
    }
    f["joints"] = joints;
    f["unmapped"] = h.unmapped;
    if (r.conversion.retarget) {
      f["model"] = r.model;
      f["translationScale"] = r.conversion.retarget->translationScale;
      f["dropped"] = r.conversion.retarget->dropped;
      f["untouched"] = r.conversion.retarget->untouched;
    }
  }
  nlohmann::ordered_json ds = nlohmann::ordered_json::array();
  for (const Diagnostic& d : r.diags.items) ds.push_back(diagnosticJson(d));
  f["diagnostics"] = ds;
  f["summary"] = diagnosticsSummaryJson(r.diags);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  {
    std::set<std::string> stems;
    for (const std::string& in : o.inputs)
      if (!stems.insert(o.name.empty() ? bvhStem(in) : o.name).second)
        usage("two inputs would write the same output ('" + bvhStem(in) + ".x3d')");
  }
  std::unique_ptr<NameMap> userMap;
  const NameMap* map = nullptr;
  std::optional<Skeleton> model;
  try {
    if (!o.model.empty()) {
      Diagnostics modelNotes;  // the model converter's notes are not about the captures
      model = readModelSkeleton(o.model, modelNotes);
      if (model->bones.empty()) throw InputError(o.model, 0, 0, "the model has no joints", "model.form");
    }
    if (o.map == "cmu" || o.map == "mixamo" || o.map == "biovision")
      map = &builtinNameMap(o.map);
    else if (o.map != "auto") {
      userMap = std::make_unique<NameMap>(readNameMapFile(o.map));
      map = userMap.get();
    }
    prepareOutputFolder(o.outDir);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.diagnostic.format().c_str());
    return e.diagnostic.rule == "io" || e.diagnostic.rule.rfind("io.", 0) == 0 ? kExitUsage : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s [model.form]\n", o.model.c_str(), e.what());
    return 1;
  }
  std::vector<Result> results(o.inputs.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i; (i = next++) < o.inputs.size();)
      results[i] = convertOne(o.inputs[i], o, map, model ? &*model : nullptr);
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < std::min<int>(o.jobs, int(o.inputs.size())); ++k) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  int status = 0;
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const Result& r : results) {
    for (const Diagnostic& d : r.diags.items) std::fprintf(stderr, "%s\n", d.format().c_str());
    status = std::max(status, r.exit);
    if (o.json) files.push_back(toJson(r));
  }
  if (o.json) std::printf("%s\n", nlohmann::ordered_json{{"files", files}}.dump(2).c_str());
  return status;
}
