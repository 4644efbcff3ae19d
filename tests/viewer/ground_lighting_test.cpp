// The ground plane is drawn unlit with the colour the viewer computes from the camera and lights
// (Viewer::lightGround); it must look as VTK's own per-fragment lighting draws it
// (setGroundShaderLit(true), the reference), from the default camera, orbited, raised and from
// below the ground.
#include "tests/viewer/viewer_fixture.h"

#include <vtkCamera.h>

namespace hanim::viewer::test {
namespace {

struct Diff {
  size_t differing = 0;  // pixels with a channel off by more than 1 (float vs double rounding)
  int maxChannel = 0;
  size_t groundPixels = 0;  // pixels that changed when the ground was hidden
};

Diff compareGround(Viewer& v) {
  v.setGroundShaderLit(false);
  const Image ours = v.capture();
  v.setGroundShaderLit(true);
  const Image vtk = v.capture();
  v.ground()->SetVisibility(0);
  const Image none = v.capture();
  v.ground()->SetVisibility(1);
  v.setGroundShaderLit(false);
  Diff d;
  const PixelBox view = v.viewBox();
  for (int y = view.y0; y <= view.y1; ++y)
    for (int x = view.x0; x <= view.x1; ++x) {
      int m = 0, g = 0;
      for (int c = 0; c < 3; ++c) {
        m = std::max(m, std::abs(int(ours.at(x, y)[c]) - int(vtk.at(x, y)[c])));
        g = std::max(g, std::abs(int(vtk.at(x, y)[c]) - int(none.at(x, y)[c])));
      }
      d.maxChannel = std::max(d.maxChannel, m);
      d.differing += m > 1;
      d.groundPixels += g > 0;
    }
  return d;
}

TEST(GroundLighting, UnlitGroundLooksAsVtkLightsIt) {
  requireDisplay();
  hanim::test::TempDir dir;
  auto v = smallViewer({writeMannequin(dir.path())});
  v->setOverlaysVisible(false);
  v->frameCamera();
  vtkCamera* cam = v->renderer()->GetActiveCamera();
  struct Step {
    const char* what;
    double azimuth, elevation;
  };
  for (const Step& s :
       {Step{"default", 0, 0}, Step{"orbited 40", 40, 0}, Step{"raised 35", 0, 35}, Step{"from below", 0, -50}}) {
    cam->Azimuth(s.azimuth);
    cam->Elevation(s.elevation);
    cam->OrthogonalizeViewUp();
    const Diff d = compareGround(*v);
    EXPECT_GT(d.groundPixels, 2000u) << s.what << ": the ground is not in the picture";
    EXPECT_EQ(d.differing, 0u) << s.what << ", max channel difference " << d.maxChannel;
  }
}

}  // namespace
}  // namespace hanim::viewer::test
