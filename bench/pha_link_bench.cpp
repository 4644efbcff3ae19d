// Linking and flattening a large PHA program (target: 100,000 calls over 1,000 modules in
// under 1 s, memory proportional to the timeline). The program is generated once into a temporary
// ROOT: Entry.pha includes M0..M999; each module has 10 procedures of 9 calls (clips of one shared
// clip file, and p_j calls p_{j-1} once), and main calls all 10,000 procedures:
// 10,000 + 1,000 x 10 x 9 = 100,000 calls, expanding to 1,000 x sum_j (9 + 8j) = 450,000 clips.
// The language-2 program of the same size (pha-spec §10; target: link in no more than 1.5x the
// version-1 time) has the same modules, each with one procedure p(j) whose loop plays 9 + 8j
// clips with names and durations from expressions; main calls m.Mi.p with j = 0..9: 10,000 calls
// with an arg, evaluated into 10,000 bodies, flattening to the same 450,000 clips.
#include "core/ogre_xml.h"
#include "pha/linker.h"
#include "pha/loader.h"

#include <benchmark/benchmark.h>
#include <malloc.h>
#include <glm/gtc/quaternion.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace hanim;
using namespace hanim::pha;
namespace fs = std::filesystem;

namespace {

constexpr int kModules = 1000, kProcedures = 10, kCallsPerProcedure = 9;

// The generated ROOT, removed when the program ends.
struct GeneratedRoot {
  std::string path;
  ~GeneratedRoot() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

// The clip file of both programs.
void writeClips(const std::string& root) {
  fs::create_directories(root + "/lib");
  Skeleton sk;
  sk.bones.push_back(Bone{"humanoid_root", -1, {}});
  std::vector<Clip> clips;
  for (int c = 0; c < 4; ++c) {
    Clip clip;
    clip.name = "c" + std::to_string(c);
    clip.length = 1.0f + float(c);
    Track t;
    t.bone = "humanoid_root";
    t.keys = {Key{0.0f, {}}, Key{clip.length, {}}};
    clip.tracks.push_back(t);
    clips.push_back(clip);
  }
  std::ofstream(root + "/lib/Clips.skeleton.xml") << writeSkeletonXml(sk, clips);
}

// A fresh ROOT (mkdtemp) with the module folder and the clip file.
void makeRoot(std::string& root) {
  char tmpl[] = "/tmp/pha-link-bench-XXXXXX";
  root = mkdtemp(tmpl);
  fs::create_directories(root + "/m");
  writeClips(root);
}

std::string writeProgram() {
  static GeneratedRoot generated;
  std::string& root = generated.path;
  if (!root.empty()) return root;
  makeRoot(root);
  std::string entry = "<pha tickLength=\"0.5\">\n";
  std::string mainBody = "<procedure name=\"main\">\n";
  for (int i = 0; i < kModules; ++i) {
    const std::string name = "M" + std::to_string(i);
    entry += "<include src=\"m." + name + "\"/>\n";
    std::string m = "<pha tickLength=\"1\">\n<load src=\"lib.Clips\"/>\n";
    for (int j = 0; j < kProcedures; ++j) {
      m += "<procedure name=\"p" + std::to_string(j) + "\">\n";
      for (int k = 0; k < kCallsPerProcedure; ++k) {
        const bool sub = j > 0 && k == 4;
        m += "  <call name=\"" + (sub ? "p" + std::to_string(j - 1) : "c" + std::to_string((i + j + k) % 4)) +
             "\" duration=\"" + std::to_string(1 + (k % 3)) + "\"" + (k % 2 ? " transition=\"0.25\"" : "") + "/>\n";
      }
      m += "</procedure>\n";
      mainBody += "  <call name=\"m." + name + ".p" + std::to_string(j) + "\" duration=\"2\"/>\n";
    }
    std::ofstream(root + "/m/" + name + ".pha") << m << "</pha>\n";
  }
  std::ofstream(root + "/Entry.pha") << entry << mainBody << "</procedure>\n</pha>\n";
  return root;
}

std::string writeLanguage2Program(bool expressions) {
  static GeneratedRoot generated[2];
  std::string& root = generated[expressions].path;
  if (!root.empty()) return root;
  makeRoot(root);
  std::string entry = "<pha tickLength=\"0.5\">\n";
  std::string mainBody = "<procedure name=\"main\">\n";
  for (int i = 0; i < kModules; ++i) {
    const std::string name = "M" + std::to_string(i);
    entry += "<include src=\"m." + name + "\"/>\n";
    // With expressions: clip c((i + j + k) mod 4) for loop index k = 1..9+8j, durations 1, 2, 3,
    // 1, ... (three expressions per clip call). Without: the loop plays the module's clip with a
    // literal duration (a loop of plain calls).
    const std::string body =
        expressions ? "    <let name=\"n\" value=\"{" + std::to_string(i) +
                          " + j + k}\"/>\n"
                          "    <call name=\"c{n - 4 * floor(n / 4)}\" duration=\"{1 + k - 3 * floor(k / 3)}\" "
                          "transition=\"0.25\"/>\n"
                    : "    <call name=\"c" + std::to_string(i % 4) + "\" duration=\"1\" transition=\"0.25\"/>\n";
    const std::string m =
        "<pha tickLength=\"1\">\n<load src=\"lib.Clips\"/>\n<procedure name=\"p\"><param name=\"j\"/>\n"
        "  <repeat count=\"{9 + 8 * j}\" var=\"k\">\n" +
        body + "  </repeat>\n</procedure>\n</pha>\n";
    std::ofstream(root + "/m/" + name + ".pha") << m;
    for (int j = 0; j < kProcedures; ++j)
      mainBody += "  <call name=\"m." + name + ".p\" duration=\"2\"><arg name=\"j\" value=\"" + std::to_string(j) +
                  "\"/></call>\n";
  }
  std::ofstream(root + "/Entry.pha") << entry << mainBody << "</procedure>\n</pha>\n";
  return root;
}

// The program of ROOT/Entry.pha, loaded once; a diagnostic aborts the benchmark.
Program loadOrAbort(const std::string& root) {
  Diagnostics d;
  LoadOptions lo;
  Program r = loadProgram(root + "/Entry.pha", lo, d);
  if (d.hasErrors()) {
    std::fprintf(stderr, "%s", d.format().c_str());
    std::abort();
  }
  return r;
}

const Program& loaded() {
  static const Program p = loadOrAbort(writeProgram());
  return p;
}

const Program& loadedLanguage2(bool expressions) {
  static const Program plain = loadOrAbort(writeLanguage2Program(false));
  static const Program withExpressions = loadOrAbort(writeLanguage2Program(true));
  return expressions ? withExpressions : plain;
}

// link() on `p`, with the size of what the Timeline keeps (heap + mmap-ed blocks; the linker's
// scratch is freed before it returns).
void linkAndFlatten(benchmark::State& state, const Program& p) {
  size_t instances = 0, heap = 0;
  for (auto _ : state) {
    Diagnostics d;
    const size_t before = mallinfo2().uordblks + mallinfo2().hblkhd;
    std::optional<Timeline> tl = link(p, {}, d);
    heap = mallinfo2().uordblks + mallinfo2().hblkhd - before;
    if (!tl) state.SkipWithError(d.format().c_str());
    instances = tl ? tl->instances.size() : 0;
    benchmark::DoNotOptimize(tl);
  }
  state.counters["clips"] = double(instances);
  state.counters["timeline_MB"] = double(heap) / 1e6;
  state.counters["bytes_per_clip"] = instances ? double(heap) / double(instances) : 0;
}

void BM_LinkAndFlatten(benchmark::State& state) { linkAndFlatten(state, loaded()); }
BENCHMARK(BM_LinkAndFlatten)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The language-2 program of the same size: 10,000 evaluated bodies, 450,000 clips; argument 1 =
// three expressions per clip call, 0 = loops of plain calls.
void BM_LinkAndFlattenLanguage2(benchmark::State& state) {
  linkAndFlatten(state, loadedLanguage2(state.range(0) != 0));
}
BENCHMARK(BM_LinkAndFlattenLanguage2)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_LoadParseAndLink(benchmark::State& state) {
  const std::string root = writeProgram();
  for (auto _ : state) {
    Diagnostics d;
    LoadOptions lo;
    Program p = loadProgram(root + "/Entry.pha", lo, d);
    std::optional<Timeline> tl = link(p, {}, d);
    benchmark::DoNotOptimize(tl);
  }
  state.counters["modules"] = double(kModules + 1);
}
BENCHMARK(BM_LoadParseAndLink)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
