// pha-studio's preview following an edit (target: an edit of a 1,000-call program updates the
// preview in under 50 ms of CPU, link included). The program is generated as unsaved text (a
// pha::OverlayFiles over the sample ROOT, as the studio holds its document): `main` plays 1,000
// calls of five sample clips (the steps of feet_movements1.Steps and feet_movements2.Cool_Steps,
// and arm_movements.Arms.wave). Every iteration is one edit: one call's duration changes, and
// PreviewPanel::setProgram loads, links and binds the program and draws one frame on Mira.
// Measured as the process's CPU time (llvmpipe draws in threads of its own), with the baselines
// in the same run:
//   BM_SetProgramEdit         setProgram after an edit (clip files kept, PhaSourceCache)
//   BM_SetProgramNoCache      makePhaSource with no cache: every clip file converted (by x3d2ogre
//                             child processes, whose CPU time is a counter of its own) and bound again
//   BM_MakeSourceCached       makePhaSource with a warm cache: load, link, blender and bindings
//   BM_LoadAndLink            loading and linking alone (no viewer)
//   BM_DrawFrame              one frame of the panel alone (pose, skin, render)
#include "bench/studio_bench_setup.h"
#include "core/tool_process.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "viewer/figure.h"
#include "viewer/headless_display.h"
#include "viewer/pha_source.h"
#include "viewer/studio/preview_panel.h"
#include "viewer/viewer.h"
#include "viewer/x3d_clip_tool.h"

#include <QVTKOpenGLNativeWidget.h>
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <QApplication>
#include <QSurfaceFormat>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

using namespace hanim;
namespace fs = std::filesystem;

namespace {

using bench::kStudioCalls;
const std::string& kRoot = bench::kStudioRoot;
const std::string& kProgram = bench::kStudioProgram;
constexpr int kCalls = kStudioCalls;
std::string program(int edited, double duration) { return bench::studioProgram(edited, duration); }

struct Studio {
  std::unique_ptr<studio::PreviewPanel> panel;
  pha::OverlayFiles files;
  viewer::PhaProgramSpec spec{kProgram, kRoot, "main"};
  std::string problem;
};

Studio& studioStorage() {
  static Studio s;
  return s;
}

// The panel with Mira playing the generated program.
Studio& studio() {
  bench::StudioEnvironment& env = bench::studioEnvironment();
  Studio& s = studioStorage();
  if (s.panel || !s.problem.empty()) return s;
  if (!env.problem.empty()) {
    s.problem = env.problem;
    return s;
  }
  studio::PreviewOptions o;
  o.models = {env.mira()};
  o.size = QSize(800, 600);
  s.panel = std::make_unique<studio::PreviewPanel>(o);
  s.panel->show();
  QApplication::processEvents();
  s.files.set(kProgram, program(-1, 0.0));
  if (!s.panel->setProgram(s.spec, &s.files)) s.problem = s.panel->diagnostics().format();
  s.panel->seek(10.0);
  return s;
}

// CPU time of the child processes that have ended, milliseconds.
double childrenCpuMs() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return 1e3 * double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-3 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

bool ready(benchmark::State& state) {
  Studio& s = studio();
  if (s.problem.empty()) return true;
  state.SkipWithError(s.problem.c_str());
  return false;
}

void BM_SetProgramEdit(benchmark::State& state) {
  if (!ready(state)) return;
  Studio& s = studio();
  int n = 0;
  for (auto _ : state) {
    ++n;
    s.files.set(kProgram, program(n % kCalls, 1.0 + 0.5 * (n % 4)));  // the edit
    if (!s.panel->setProgram(s.spec, &s.files)) {
      state.SkipWithError(s.panel->diagnostics().format().c_str());
      break;
    }
  }
  state.counters["calls"] = kCalls;
  state.counters["clip files read"] = double(s.panel->cache().clipFiles.misses());
}
BENCHMARK(BM_SetProgramEdit)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_SetProgramNoCache(benchmark::State& state) {
  if (!ready(state)) return;
  Studio& s = studio();
  viewer::PhaProgramSpec spec = s.spec;
  spec.files = &s.files;
  const Skeleton& skeleton = s.panel->viewer().figure(0).skeleton();
  const double children0 = childrenCpuMs();
  for (auto _ : state) {
    auto source = viewer::makePhaSource(spec, skeleton, s.panel->viewer().settings());
    benchmark::DoNotOptimize(source->length());
  }
  // the x3d2ogre runs that convert the clip files: CPU time of child processes, not in the column
  state.counters["x3d2ogre CPU ms"] = (childrenCpuMs() - children0) / double(state.iterations());
}
BENCHMARK(BM_SetProgramNoCache)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(3);

void BM_MakeSourceCached(benchmark::State& state) {
  if (!ready(state)) return;
  Studio& s = studio();
  viewer::PhaProgramSpec spec = s.spec;
  spec.files = &s.files;
  spec.cache = std::make_shared<viewer::PhaSourceCache>();
  const Skeleton& skeleton = s.panel->viewer().figure(0).skeleton();
  viewer::makePhaSource(spec, skeleton, s.panel->viewer().settings());  // the clip files read once
  for (auto _ : state) {
    auto source = viewer::makePhaSource(spec, skeleton, s.panel->viewer().settings());
    benchmark::DoNotOptimize(source->length());
  }
}
BENCHMARK(BM_MakeSourceCached)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_LoadAndLink(benchmark::State& state) {
  if (!ready(state)) return;
  Studio& s = studio();
  pha::ClipFileCache cache;
  pha::LoadOptions lo;
  lo.root = kRoot;
  lo.files = &s.files;
  lo.clipCache = &cache;
  lo.x3dClips = viewer::x3dClipTool(std::cerr);
  for (auto _ : state) {
    Diagnostics d;
    const pha::Program p = pha::loadProgram(kProgram, lo, d);
    auto tl = pha::link(p, {}, d);
    if (!tl) state.SkipWithError(d.format().c_str());
    benchmark::DoNotOptimize(tl->seconds);
  }
}
BENCHMARK(BM_LoadAndLink)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_DrawFrame(benchmark::State& state) {
  if (!ready(state)) return;
  Studio& s = studio();
  int n = 0;
  for (auto _ : state) s.panel->seek(10.0 + 0.01 * double(++n % 100));
}
BENCHMARK(BM_DrawFrame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

// The widgets go before main returns: destroyed among the static objects at exit, after Qt's own,
// they would release their OpenGL resources through a Qt that is gone.
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  studioStorage().panel.reset();
  bench::studioEnvironmentStorage().app.reset();
  return 0;
}
