// Per-vertex lighting of the figures (viewer/vertex_lighting.h, --shading vertex, the default):
// it must look like VTK's own per-fragment lighting (--shading fragment, the reference) on a
// dense skin, and it must really be in use (the pictures are not identical).
//
// Measured on Mira walking at 800 x 600 (~32,000 figure pixels): the mean difference is 0.83 of
// 255, 9 % of the figure's pixels differ by more than 1 and 1.3 % by more than 8 — at the
// fingers, toes and the neck seam, where the normal turns within a triangle; the largest is ~89.
// Checked by hand that the bounds fail for a wrong formula: lighting with only the first light
// gives a mean of 58; without the specular term a mean of 1.33 with 25 % of the pixels off by more
// than 1.
#include "tests/viewer/viewer_fixture.h"

#include "viewer/vertex_lighting.h"

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkProperty.h>
#include <vtkShaderProperty.h>

namespace hanim::viewer::test {
namespace {

using hanim::test::TempDir;

struct Comparison {
  size_t figurePixels = 0;  // pixels that change when the figure is hidden
  size_t differing = 0;     // figure pixels with a channel off by more than 1
  size_t over8 = 0;         // ... by more than 8
  int maxChannel = 0;
  double meanChannel = 0;  // mean of the largest channel difference over figure pixels
};

Comparison compareFigure(Viewer& vertex, Viewer& fragment, double t) {
  vertex.clock().seek(t);
  fragment.clock().seek(t);
  const Image a = vertex.capture();
  const Image b = fragment.capture();
  fragment.figure(0).setVisible(false);
  const Image none = fragment.capture();
  fragment.figure(0).setVisible(true);
  Comparison c;
  const PixelBox view = fragment.viewBox();
  double sum = 0;
  for (int y = view.y0; y <= view.y1; ++y)
    for (int x = view.x0; x <= view.x1; ++x) {
      int m = 0, f = 0;
      for (int k = 0; k < 3; ++k) {
        m = std::max(m, std::abs(int(a.at(x, y)[k]) - int(b.at(x, y)[k])));
        f = std::max(f, std::abs(int(b.at(x, y)[k]) - int(none.at(x, y)[k])));
      }
      if (f == 0) continue;
      ++c.figurePixels;
      sum += m;
      c.maxChannel = std::max(c.maxChannel, m);
      c.differing += m > 1;
      c.over8 += m > 8;
    }
  c.meanChannel = c.figurePixels ? sum / double(c.figurePixels) : 0.0;
  return c;
}

// Two-sided (no culling) and unlit surfaces keep VTK's per-fragment lighting: VTK turns the
// normal of a back face per fragment, which a vertex cannot know.
TEST(VertexLighting, OnlyCulledLitSurfacesAreLitPerVertex) {
  auto lit = [](bool cull, bool lighting, int lights) {
    vtkNew<vtkActor> a;
    a->GetProperty()->SetBackfaceCulling(cull);
    a->GetProperty()->SetLighting(lighting);
    const bool used = useVertexLighting(a, lights);
    EXPECT_EQ(used, a->GetShaderProperty()->GetNumberOfShaderReplacements() > 0);
    return used;
  };
  EXPECT_TRUE(lit(true, true, 2));
  EXPECT_FALSE(lit(false, true, 2));
  EXPECT_FALSE(lit(true, false, 2));
  EXPECT_FALSE(lit(true, true, 1));  // one light: VTK's headlight shader, another formula
}

TEST(VertexLighting, MiraWalkingLooksAsVtkLightsHerPerFragment) {
  TempDir dir;
  const WalkingMira mira = convertMira(dir.path());
  if (!mira.skip.empty()) GTEST_SKIP() << mira.skip;
  ASSERT_EQ(mira.error, "");
  requireDisplay();
  auto make = [&](Shading shading) {
    // the bench's window size: triangles a few pixels wide, as when playing
    auto v = smallViewer({mira.mesh}, 800, 600, SkinningMode::Gpu, shading);
    playProgram(*v, mira.program);
    v->setOverlaysVisible(false);
    v->frameCamera();
    return v;
  };
  auto vertex = make(Shading::Vertex);
  auto fragment = make(Shading::Fragment);
  for (double t : {0.0, 1.4, 3.2}) {
    const Comparison c = compareFigure(*vertex, *fragment, t);
    const std::string at = "t = " + std::to_string(t) + ": " + std::to_string(c.figurePixels) + " figure pixels, " +
                           std::to_string(c.differing) + " differ by > 1, " + std::to_string(c.over8) +
                           " by > 8, max " + std::to_string(c.maxChannel) + ", mean " + std::to_string(c.meanChannel);
    EXPECT_GT(c.figurePixels, 20000u) << at;
    EXPECT_GT(c.differing, 0u) << at << ": identical pictures; is the vertex lighting in use?";
    EXPECT_LT(c.meanChannel, 1.2) << at;
    EXPECT_LT(double(c.differing), 0.15 * double(c.figurePixels)) << at;
    EXPECT_LT(double(c.over8), 0.03 * double(c.figurePixels)) << at;
  }
}

}  // namespace
}  // namespace hanim::viewer::test
