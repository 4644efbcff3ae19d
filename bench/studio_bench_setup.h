// What pha-studio's benchmarks share: the generated 1,000-call program (held as an unsaved
// document over the sample ROOT), and the process's X display, QApplication and the sample
// humanoid Mira converted by this build's x3d2ogre.
#pragma once

#include "core/tool_process.h"
#include "viewer/headless_display.h"
#include "viewer/x3d_clip_tool.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace hanim::bench {

constexpr int kStudioCalls = 1000;
inline const std::string kStudioRoot = HANIM_SOURCE_DIR "/samples/programs";
inline const std::string kStudioProgram = kStudioRoot + "/Bench1000.pha";  // never written: an unsaved document

/// `main` with kStudioCalls calls of five sample clips (the steps of feet_movements1.Steps and
/// feet_movements2.Cool_Steps, and arm_movements.Arms.wave), call `edited`'s duration set to
/// `duration` ticks (edited -1: none).
inline std::string studioProgram(int edited = -1, double duration = 0.0) {
  static const char* clips[] = {"feet_movements1.Steps.left_step", "feet_movements1.Steps.right_step",
                                "feet_movements2.Cool_Steps.left_step", "feet_movements2.Cool_Steps.right_step",
                                "arm_movements.Arms.wave"};
  std::string s =
      "<?xml version=\"1.0\"?>\n<pha tickLength=\"0.5\">\n  <load src=\"feet_movements1.Steps\"/>\n"
      "  <load src=\"feet_movements2.Cool_Steps\"/>\n  <load src=\"arm_movements.Arms\"/>\n"
      "  <procedure name=\"main\">\n";
  char buf[160];
  for (int i = 0; i < kStudioCalls; ++i) {
    std::snprintf(buf, sizeof buf, "    <call name=\"%s\" duration=\"%g\"/>\n", clips[i % 5],
                  i == edited ? duration : 1.0 + 0.25 * (i % 3));
    s += buf;
  }
  return s + "  </procedure>\n</pha>\n";
}

/// The display, the QApplication and Mira, made on first use; `problem` says why not. A bench's
/// main destroys its widgets, then `app`, before it returns.
struct StudioEnvironment {
  std::unique_ptr<QApplication> app;
  std::string modelDir, problem;
  std::string mira() const { return modelDir + "/Mira.mesh.xml"; }
  ~StudioEnvironment() {
    std::error_code ec;
    if (!modelDir.empty()) std::filesystem::remove_all(modelDir, ec);
  }
};

/// The environment as it is, not made when it was not yet.
inline StudioEnvironment& studioEnvironmentStorage() {
  static StudioEnvironment e;
  return e;
}

inline StudioEnvironment& studioEnvironment() {
  StudioEnvironment& e = studioEnvironmentStorage();
  if (e.app || !e.problem.empty()) return e;
  if (const std::string why = viewer::ensureDisplay(); !why.empty()) {
    e.problem = why;
    return e;
  }
  ::setenv("HANIM_X3D2OGRE", HANIM_BINARY_DIR "/converters/x3d2ogre", 0);
  static int argc = 1;
  static char name[] = "studio_bench";
  static char* argv[] = {name, nullptr};
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  e.app = std::make_unique<QApplication>(argc, argv);
  char tmpl[] = "/tmp/studio-bench-XXXXXX";
  e.modelDir = mkdtemp(tmpl);
  const ProcessResult r =
      runProcess(viewer::findX3d2ogre(), {HANIM_SOURCE_DIR "/samples/humanoids/Mira.x3d", "-o", e.modelDir, "--force"});
  if (!r.succeeded()) e.problem = "x3d2ogre failed: " + r.err + r.error;
  return e;
}

}  // namespace hanim::bench
