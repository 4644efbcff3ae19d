// Rendering: the picture is not blank, the figure lands where the camera framing
// puts it, its colours come from the material, the walk moves the legs, J turns the figure.
//
// The figure's pixels are found independently of the renderer's bookkeeping: the same frame is
// drawn once with and once without the figure, and every pixel that differs belongs to it.
// Every test runs with CPU and with GPU skinning (--skinning cpu|gpu).
#include "tests/viewer/viewer_fixture.h"

#include "viewer/clip_source.h"

#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

#include <cstdlib>

namespace hanim::viewer::test {
namespace {

using hanim::test::TempDir;

class ViewerRender : public ::testing::TestWithParam<SkinningMode> {};

std::unique_ptr<Viewer> walkingViewer(const TempDir& dir, SkinningMode mode, glm::vec3 suit = {0.25f, 0.35f, 0.75f}) {
  const std::string mesh = writeMannequin(dir.path(), suit);
  auto v = smallViewer({mesh}, 320, 240, mode);
  EXPECT_EQ(v->figure(0).skinning(), mode);
  v->setSourceFactory([](const Figure& f, const PlaySettings& s) -> std::unique_ptr<AnimationSource> {
    auto src = std::make_unique<ClipSource>(loadClipSource(f.model().skeletonFile, "walk", f.skeleton()));
    src->configure(s);
    return src;
  });
  v->setOverlaysVisible(false);
  v->frameCamera();
  return v;
}

/// 1 where the figure is: pixels that change by more than 24 in some channel when it is hidden.
std::vector<uint8_t> figureMask(Viewer& v, Image* withFigure = nullptr) {
  const Image a = v.capture();
  v.figure(0).setVisible(false);
  const Image b = v.capture();
  v.figure(0).setVisible(true);
  std::vector<uint8_t> mask(size_t(a.width) * size_t(a.height), 0);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const uint8_t *p = a.at(x, y), *q = b.at(x, y);
      for (int c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(q[c])) > 24) mask[size_t(y) * size_t(a.width) + size_t(x)] = 1;
    }
  if (withFigure) *withFigure = a;
  return mask;
}

PixelBox maskBox(const std::vector<uint8_t>& mask, int w, const PixelBox& within) {
  PixelBox b{within.x1 + 1, within.y1 + 1, within.x0 - 1, within.y0 - 1};
  for (int y = within.y0; y <= within.y1; ++y)
    for (int x = within.x0; x <= within.x1; ++x)
      if (mask[size_t(y) * size_t(w) + size_t(x)]) {
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
      }
  return b;
}

TEST_P(ViewerRender, ScreenshotIsNotBlankAndTheFigureIsWhereTheFramingPutsIt) {
  requireDisplay();
  TempDir dir;
  auto v = walkingViewer(dir, GetParam());
  Image img;
  const std::vector<uint8_t> mask = figureMask(*v, &img);
  const PixelBox view = v->viewBox();
  // not blank: many distinct colours in the 3D view (gradient, ground, shaded figure)
  std::vector<uint32_t> colours;
  for (int y = view.y0; y <= view.y1; y += 2)
    for (int x = view.x0; x <= view.x1; x += 2) {
      const uint8_t* p = img.at(x, y);
      colours.push_back(uint32_t(p[0]) << 16 | uint32_t(p[1]) << 8 | p[2]);
    }
  std::sort(colours.begin(), colours.end());
  EXPECT_GT(std::unique(colours.begin(), colours.end()) - colours.begin(), 100);

  const PixelBox seen = maskBox(mask, img.width, view);
  ASSERT_FALSE(seen.empty()) << "no figure pixels";
  // the projection of every skinned vertex through the camera (an independent path)
  const PixelBox want = v->projectedFigureBox();
  EXPECT_NEAR(seen.x0, want.x0, 2);
  EXPECT_NEAR(seen.x1, want.x1, 2);
  EXPECT_NEAR(seen.y0, want.y0, 2);
  EXPECT_NEAR(seen.y1, want.y1, 2);
  // frameCamera: centred horizontally; the figure's height is 1/1.15 = 87 % of the view at its
  // middle depth, so 75..95 % of the view's 211 rows (240 - 12 % strip) after perspective
  const double viewH = view.y1 - view.y0 + 1;
  EXPECT_NEAR(0.5 * (seen.x0 + seen.x1), 0.5 * (view.x0 + view.x1), 3.0);
  EXPECT_GT((seen.y1 - seen.y0 + 1) / viewH, 0.75);
  EXPECT_LT((seen.y1 - seen.y0 + 1) / viewH, 0.95);
  EXPECT_NEAR(0.5 * (seen.y0 + seen.y1), 0.5 * (view.y0 + view.y1), 0.1 * viewH);
}

// Mean colour of the figure's pixels in the lower half of its box (legs: the suit material).
glm::dvec3 legColour(Viewer& v) {
  Image img;
  const std::vector<uint8_t> mask = figureMask(v, &img);
  const PixelBox b = maskBox(mask, img.width, v.viewBox());
  glm::dvec3 sum(0.0);
  double n = 0;
  for (int y = (b.y0 + b.y1) / 2; y <= b.y1; ++y)
    for (int x = b.x0; x <= b.x1; ++x)
      if (mask[size_t(y) * size_t(img.width) + size_t(x)]) {
        const uint8_t* p = img.at(x, y);
        sum += glm::dvec3(p[0], p[1], p[2]);
        n += 1;
      }
  return n > 0 ? sum / n : sum;
}

TEST_P(ViewerRender, ColoursComeFromTheMaterial) {
  requireDisplay();
  TempDir red, green;
  auto r = walkingViewer(red, GetParam(), {0.8f, 0.1f, 0.1f});
  auto g = walkingViewer(green, GetParam(), {0.1f, 0.7f, 0.1f});
  const glm::dvec3 cr = legColour(*r), cg = legColour(*g);
  // lighting scales the diffuse colour; the channel ratios of the material survive
  EXPECT_GT(cr.r, 2.0 * cr.g) << cr.r << " " << cr.g << " " << cr.b;
  EXPECT_GT(cr.r, 2.0 * cr.b);
  EXPECT_GT(cg.g, 2.0 * cg.r) << cg.r << " " << cg.g << " " << cg.b;
  EXPECT_GT(cg.g, 2.0 * cg.b);
}

size_t differing(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int w, const PixelBox& box) {
  size_t n = 0;
  for (int y = box.y0; y <= box.y1; ++y)
    for (int x = box.x0; x <= box.x1; ++x)
      n += a[size_t(y) * size_t(w) + size_t(x)] != b[size_t(y) * size_t(w) + size_t(x)];
  return n;
}

TEST_P(ViewerRender, TwoTimesOfTheWalkDifferInTheLegs) {
  requireDisplay();
  TempDir dir;
  auto v = walkingViewer(dir, GetParam());
  v->clock().seek(0.0);
  const std::vector<uint8_t> a = figureMask(*v);
  v->clock().seek(0.25);  // left hip 25 deg forward, right 10 deg back: legs apart
  const std::vector<uint8_t> b = figureMask(*v);
  v->clock().seek(0.0);
  const std::vector<uint8_t> a2 = figureMask(*v);
  const int w = v->window()->GetSize()[0];
  PixelBox box = maskBox(a, w, v->viewBox());
  PixelBox legs = box;
  legs.y0 = box.y0 + (box.y1 - box.y0) * 55 / 100;  // below the hips (0.9 of 1.75 m from the top)
  const size_t area = size_t(legs.x1 - legs.x0 + 1) * size_t(legs.y1 - legs.y0 + 1);
  EXPECT_GT(differing(a, b, w, legs), area / 50) << "legs did not move";
  EXPECT_EQ(differing(a, a2, w, box), 0u) << "the same time must give the same picture";
}

TEST_P(ViewerRender, TurningWithJChangesTheSilhouette) {
  requireDisplay();
  TempDir dir;
  auto v = walkingViewer(dir, GetParam());
  const std::vector<uint8_t> before = figureMask(*v);
  vtkRenderWindowInteractor* iren = v->interactor();
  for (int i = 0; i < 6; ++i) {  // 6 x 15 = 90 degrees: the figure shows its side
    iren->SetKeyEventInformation(0, 0, 'j', 1, "j");
    iren->InvokeEvent(vtkCommand::KeyPressEvent);
  }
  EXPECT_DOUBLE_EQ(v->modelYaw(), 90.0);
  const std::vector<uint8_t> after = figureMask(*v);
  const int w = v->window()->GetSize()[0];
  const PixelBox b0 = maskBox(before, w, v->viewBox()), b1 = maskBox(after, w, v->viewBox());
  EXPECT_NE(b1.x1 - b1.x0, b0.x1 - b0.x0);
  EXPECT_GT(differing(before, after, w, v->viewBox()), size_t((b0.x1 - b0.x0) * (b0.y1 - b0.y0)) / 10);
}

TEST_P(ViewerRender, TurnedSideOnTheBindPoseIsNarrower) {
  requireDisplay();
  TempDir dir;
  auto v = smallViewer({writeMannequin(dir.path())}, 320, 240, GetParam());  // no animation: the bind pose
  v->setOverlaysVisible(false);
  v->frameCamera();
  const int w = v->window()->GetSize()[0];
  const PixelBox b0 = maskBox(figureMask(*v), w, v->viewBox());
  for (int i = 0; i < 6; ++i) v->handleKey("J");
  const PixelBox b1 = maskBox(figureMask(*v), w, v->viewBox());
  // front: hands at x = +-0.28 m (0.56 m); side: feet from z = -0.075 to 0.195 m (0.27 m)
  EXPECT_LT(b1.x1 - b1.x0, (b0.x1 - b0.x0) * 3 / 4);
  EXPECT_NEAR(b1.y1 - b1.y0, b0.y1 - b0.y0, 3);  // same height
}

INSTANTIATE_TEST_SUITE_P(Skinning, ViewerRender, ::testing::Values(SkinningMode::Cpu, SkinningMode::Gpu),
                         [](const ::testing::TestParamInfo<SkinningMode>& i) { return skinningName(i.param); });

}  // namespace
}  // namespace hanim::viewer::test
