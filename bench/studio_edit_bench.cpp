// pha-studio following an edit (target: an edit of a 1,000-call program updates timeline and
// preview in under 50 ms of CPU, link included). The program is the document of a StudioWindow:
// `main` plays 1,000 calls of five sample clips, held as unsaved text over the sample ROOT, with
// Mira in the preview. Each iteration is one edit made as the form or a drag makes it
// (StudioWindow::apply: one call's duration): the session relinks, the timeline lays the procedure
// out again and repaints, the form is rebuilt and the preview loads, links, binds and draws one
// frame. Measured as the process's CPU time (llvmpipe draws in threads of its own), with
// baselines in the same run:
//   BM_EditInTheWindow        the whole edit
//   BM_SessionEdit            the session's part alone (the document edit and its link)
//   BM_LayoutAndPaint         laying the procedure out and painting the timeline alone
#include "bench/studio_bench_setup.h"
#include "pha/edit/edit_session.h"
#include "pha/edit/program_edits.h"
#include "pha/edit/program_layout.h"
#include "viewer/headless_display.h"
#include "viewer/studio/preview_panel.h"
#include "viewer/studio/studio_window.h"
#include "viewer/studio/timeline_widget.h"
#include "viewer/x3d_clip_tool.h"

#include <QVTKOpenGLNativeWidget.h>
#include <benchmark/benchmark.h>
#include <QApplication>
#include <QMessageBox>
#include <QPixmap>
#include <QSurfaceFormat>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

using namespace hanim;
namespace fs = std::filesystem;

namespace {

constexpr int kCalls = bench::kStudioCalls;
const std::string& kRoot = bench::kStudioRoot;
const std::string& kProgram = bench::kStudioProgram;

pha::edit::SessionOptions sessionOptions() {
  pha::edit::SessionOptions o;
  o.choice.root = kRoot;
  o.x3dClips = viewer::x3dClipTool(std::cerr);
  return o;
}

struct Studio {
  std::unique_ptr<studio::StudioWindow> window;
  std::string problem;
};

Studio& studioStorage() {
  static Studio s;
  return s;
}

Studio& studio() {
  bench::StudioEnvironment& env = bench::studioEnvironment();
  Studio& s = studioStorage();
  if (s.window || !s.problem.empty()) return s;
  if (!env.problem.empty()) {
    s.problem = env.problem;
    return s;
  }
  studio::PreviewOptions o;
  o.models = {env.mira()};
  auto session = std::make_unique<pha::edit::EditSession>(pha::edit::ProgramDocument(kProgram, bench::studioProgram()),
                                                          sessionOptions());
  if (!session->timeline()) {
    s.problem = session->diagnostics().format();
    return s;
  }
  s.window = std::make_unique<studio::StudioWindow>(std::move(session), std::make_unique<studio::PreviewPanel>(o));
  s.window->setCloseQuestion([] { return int(QMessageBox::Discard); });
  s.window->resize(1280, 800);
  s.window->show();
  QApplication::processEvents();
  s.window->preview()->setPlaying(false);
  s.window->seek(10.0);
  return s;
}

bool ready(benchmark::State& state) {
  Studio& s = studio();
  if (s.problem.empty()) return true;
  state.SkipWithError(s.problem.c_str());
  return false;
}

/// One call's duration changed, as the form's field or a drag changes it.
void edit(pha::edit::ProgramDocument& d, int n) {
  pha::edit::setDuration(d, {3, uint32_t(n % kCalls)}, 1.0 + 0.25 * (n % 4));
}

void BM_EditInTheWindow(benchmark::State& state) {
  if (!ready(state)) return;
  Studio& s = studio();
  int n = 0;
  for (auto _ : state) {
    ++n;
    if (!s.window->apply([n](pha::edit::ProgramDocument& d) { edit(d, n); })) {
      state.SkipWithError(s.window->lastMessage().toStdString().c_str());
      break;
    }
    s.window->timeline()->grab();  // the timeline painted as the event loop would paint it
  }
  state.counters["calls"] = kCalls;
  state.counters["undo steps"] = double(s.window->session().document().canUndo());
}
BENCHMARK(BM_EditInTheWindow)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_SessionEdit(benchmark::State& state) {
  if (!ready(state)) return;
  pha::edit::EditSession session(pha::edit::ProgramDocument(kProgram, bench::studioProgram()), sessionOptions());
  int n = 0;
  for (auto _ : state) {
    ++n;
    benchmark::DoNotOptimize(session.apply([n](pha::edit::ProgramDocument& d) { edit(d, n); }));
  }
}
BENCHMARK(BM_SessionEdit)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_LayoutAndPaint(benchmark::State& state) {
  if (!ready(state)) return;
  Studio& s = studio();
  const pha::edit::ProgramDocument& d = s.window->session().document();
  for (auto _ : state) {
    const auto layouts = pha::edit::layoutProcedures(d);
    s.window->timeline()->setProcedure(layouts.front(), 0.5, true);
    s.window->timeline()->grab();
  }
}
BENCHMARK(BM_LayoutAndPaint)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

// The widgets go before main returns: destroyed among the static objects at exit, after Qt's own,
// they would release their OpenGL resources through a Qt that is gone.
int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  studioStorage().window.reset();
  bench::studioEnvironmentStorage().app.reset();
  return 0;
}
