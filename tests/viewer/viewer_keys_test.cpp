// Keys (R11.3 and the keys docs/viewer.md adds), sent as VTK key events into the viewer's interactor
// the way a user's key press arrives, and clicks on the timeline strip.
#include "tests/viewer/viewer_fixture.h"

#include "viewer/clip_source.h"

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

namespace hanim::viewer::test {
namespace {

using hanim::test::TempDir;

void press(Viewer& v, const char* keysym, char code = 0) {
  vtkRenderWindowInteractor* iren = v.interactor();
  iren->SetKeyEventInformation(0, 0, code, 1, keysym);
  iren->InvokeEvent(vtkCommand::KeyPressEvent);
}

class ViewerKeys : public ::testing::Test {
 protected:
  void SetUp() override {
    requireDisplay();
    v = smallViewer({writeMannequin(dir.path())});
    v->setSourceFactory([](const Figure& f, const PlaySettings& s) -> std::unique_ptr<AnimationSource> {
      auto src = std::make_unique<ClipSource>(loadClipSource(f.model().skeletonFile, "walk", f.skeleton()));
      src->configure(s);
      return src;
    });
    v->frameCamera();
  }
  TempDir dir;
  std::unique_ptr<Viewer> v;
};

TEST_F(ViewerKeys, PStopsTimeAndResumes) {
  v->tick(0.2);
  EXPECT_NEAR(v->clock().time(), 0.2, 1e-12);
  press(*v, "p", 'p');
  EXPECT_TRUE(v->clock().paused());
  v->tick(0.3);
  v->tick(0.3);
  EXPECT_NEAR(v->clock().time(), 0.2, 1e-12);
  EXPECT_NE(v->hudText().find("PAUSED"), std::string::npos);
  press(*v, "p", 'p');
  v->tick(0.1);
  EXPECT_NEAR(v->clock().time(), 0.3, 1e-12);
}

TEST_F(ViewerKeys, BAndVChangeSpeedByTheDocumentedFactor) {
  press(*v, "b", 'b');
  EXPECT_DOUBLE_EQ(v->clock().speed(), 1.25);
  v->tick(0.4);  // 0.4 s of wall time at x1.25 = 0.5 s of animation
  EXPECT_NEAR(v->clock().time(), 0.5, 1e-12);
  press(*v, "V", 'V');  // shifted letters work too
  press(*v, "v", 'v');
  EXPECT_DOUBLE_EQ(v->clock().speed(), 0.8);  // 1.25 / 1.25 / 1.25
  EXPECT_NE(v->hudText().find("Speed x0.8"), std::string::npos);
}

TEST_F(ViewerKeys, SpaceReturnsToZero) {
  v->tick(0.6);
  press(*v, "space", ' ');
  EXPECT_DOUBLE_EQ(v->clock().time(), 0.0);
}

TEST_F(ViewerKeys, ICyclesAllFourInterpolationCombinations) {
  std::vector<std::string> seen{v->settings().interpolation.label()};
  for (int i = 0; i < 4; ++i) {
    press(*v, "i", 'i');
    seen.push_back(v->settings().interpolation.label());
  }
  EXPECT_EQ(seen,
            (std::vector<std::string>{"LERP/linear", "SLERP/linear", "LERP/spline", "SLERP/spline", "LERP/linear"}));
}

TEST_F(ViewerKeys, RRunsTimeBackwards) {
  v->clock().seek(0.5);
  press(*v, "r", 'r');
  v->tick(0.2);
  EXPECT_NEAR(v->clock().time(), 0.3, 1e-12);
  press(*v, "r", 'r');
  v->tick(0.1);
  EXPECT_NEAR(v->clock().time(), 0.4, 1e-12);
}

TEST_F(ViewerKeys, CommaAndPeriodStepOneFrameWhenPaused) {
  press(*v, "period", '.');  // playing: ignored
  EXPECT_DOUBLE_EQ(v->clock().time(), 0.0);
  press(*v, "p", 'p');
  press(*v, "period", '.');
  press(*v, "period", '.');
  press(*v, "comma", ',');
  EXPECT_NEAR(v->clock().time(), 1.0 / 30, 1e-12);  // one 1/30 s frame net
}

TEST_F(ViewerKeys, MCyclesBlendModesTTogglesTransitionsHShowsHelp) {
  press(*v, "m", 'm');
  EXPECT_EQ(v->settings().blendMode, 3);
  press(*v, "m", 'm');
  EXPECT_EQ(v->settings().blendMode, 1);
  press(*v, "m", 'm');
  EXPECT_EQ(v->settings().blendMode, 2);
  press(*v, "t", 't');
  EXPECT_FALSE(v->settings().transitions);
  EXPECT_NE(v->hudText().find("Transitions off"), std::string::npos);
  EXPECT_FALSE(v->helpVisible());
  press(*v, "h", 'h');
  EXPECT_TRUE(v->helpVisible());
}

TEST_F(ViewerKeys, CameraKeysMoveTheCameraAndTurnKeysTurnTheModel) {
  vtkCamera* cam = v->renderer()->GetActiveCamera();
  double p0[3], p1[3];
  cam->GetPosition(p0);
  const double d0 = cam->GetDistance();
  press(*v, "Up");
  EXPECT_NEAR(cam->GetDistance(), d0 / 1.1, 1e-9);  // Dolly(1.1) divides the distance
  press(*v, "Down");
  EXPECT_NEAR(cam->GetDistance(), d0, 1e-9);
  press(*v, "Prior");
  cam->GetPosition(p1);
  EXPECT_GT(p1[1], p0[1]);
  press(*v, "Next");
  press(*v, "Right");
  cam->GetPosition(p1);
  EXPECT_GT(std::fabs(p1[0] - p0[0]), 0.1);  // orbited 10 degrees around the figure
  press(*v, "l", 'l');
  EXPECT_DOUBLE_EQ(v->modelYaw(), -15.0);
  press(*v, "k", 'k');
  press(*v, "k", 'k');
  press(*v, "o", 'o');
  EXPECT_DOUBLE_EQ(v->modelPitch(), 15.0);
  EXPECT_FALSE(v->handleKey("F12"));  // unused keys are not swallowed
}

TEST_F(ViewerKeys, SWritesAScreenshot) {
  v->setScreenshotPrefix(dir.file("shot"));
  press(*v, "s", 's');
  EXPECT_EQ(v->lastScreenshot(), dir.file("shot-001.png"));
  EXPECT_TRUE(hanim::test::fileExists(dir.file("shot-001.png")));
  press(*v, "s", 's');
  EXPECT_EQ(v->lastScreenshot(), dir.file("shot-002.png"));
}

TEST_F(ViewerKeys, ClickingTheTimelineSeeks) {
  vtkRenderWindowInteractor* iren = v->interactor();
  // 320 x 240 window; the strip is the bottom 12 % (29 rows). x = 240 is 75 % of the width; the
  // strip maps [1 %, 99 %] of its width to [0, length]: t = (0.75 - 0.01) / 0.98 * 1 s = 0.7551 s
  iren->SetEventInformation(240, 10, 0, 0, 0, 0);
  iren->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  iren->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  EXPECT_NEAR(v->clock().time(), 0.74 / 0.98, 1e-9);
  // a click in the 3D view is camera interaction, not a seek
  iren->SetEventInformation(40, 200, 0, 0, 0, 0);
  iren->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  iren->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  EXPECT_NEAR(v->clock().time(), 0.74 / 0.98, 1e-9);
}

}  // namespace
}  // namespace hanim::viewer::test
