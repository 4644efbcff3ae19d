// Textures: a material's texture image is read with VTK's image readers and drawn with
// the mesh's first UV set; a missing texture is a warning and the colour is drawn instead.
#include "tests/viewer/viewer_fixture.h"

#include <cstdlib>

namespace hanim::viewer::test {
namespace {

using hanim::test::TempDir;
using hanim::test::writeText;

// A 1 m square facing the camera (+Z), 1 m above the ground, on one bone, with UVs.
void writeQuad(const TempDir& dir, const std::string& texture) {
  Skeleton sk;
  Bone b;
  b.name = "humanoid_root";
  sk.bones.push_back(b);
  Mesh m;
  m.skeletonLink = "quad.skeleton";
  SubMesh s;
  s.material = "quad/mat";
  s.geometry.positions = {{-0.5f, 0.5f, 0}, {0.5f, 0.5f, 0}, {0.5f, 1.5f, 0}, {-0.5f, 1.5f, 0}};
  s.geometry.normals.assign(4, glm::vec3(0, 0, 1));
  s.geometry.uvs = {{{0, 1}, {1, 1}, {1, 0}, {0, 0}}};
  s.indices = {0, 1, 2, 0, 2, 3};  // counter-clockwise seen from +Z
  for (uint32_t v = 0; v < 4; ++v) s.assignments.push_back({v, 0, 1.0f});
  m.submeshes.push_back(s);
  writeFileAtomic(dir.file("quad.mesh.xml"), writeMeshXml(m, 1), true);
  writeFileAtomic(dir.file("quad.skeleton.xml"), writeSkeletonXml(sk, {}), true);
  writeText(dir.file("quad.material"),
            "material quad/mat\n{\n technique\n {\n  pass\n  {\n   diffuse 1 1 1\n"
            "   texture_unit\n   {\n    texture " +
                texture + "\n   }\n  }\n }\n}\n");
}

glm::dvec3 centreColour(Viewer& v) {
  const Image img = v.capture();
  const PixelBox b = v.projectedFigureBox();
  glm::dvec3 sum(0.0);
  int n = 0;
  for (int y = (3 * b.y0 + b.y1) / 4; y <= (b.y0 + 3 * b.y1) / 4; ++y)
    for (int x = (3 * b.x0 + b.x1) / 4; x <= (b.x0 + 3 * b.x1) / 4; ++x, ++n) {
      const uint8_t* p = img.at(x, y);
      sum += glm::dvec3(p[0], p[1], p[2]);
    }
  return sum / double(std::max(n, 1));
}

TEST(Texture, ImageIsDrawnOnTheMeshAndAMissingOneIsAWarning) {
  requireDisplay();
  TempDir dir;
  // a solid green 8x8 PNG, written by the viewer's own encoder and read back by VTK's reader
  Image green;
  green.width = green.height = 8;
  for (int i = 0; i < 64; ++i) green.rgb.insert(green.rgb.end(), {20, 200, 40});
  writeFileAtomic(dir.file("green.png"), Viewer::encodePng(green), true);
  writeQuad(dir, "green.png");
  {
    Diagnostics report;
    auto v = smallViewer({});
    v->addFigure(std::make_unique<Figure>(loadModel(dir.file("quad.mesh.xml"), {}, report), "", report));
    v->setOverlaysVisible(false);
    v->frameCamera();
    EXPECT_EQ(report.items.size(), 0u) << report.format();
    const glm::dvec3 c = centreColour(*v);
    EXPECT_GT(c.g, 2.0 * c.r) << c.r << " " << c.g << " " << c.b;  // white diffuse x green texture
    EXPECT_GT(c.g, 2.0 * c.b);
  }
  writeQuad(dir, "nowhere.png");
  {
    Diagnostics report;
    auto v = smallViewer({});
    v->addFigure(std::make_unique<Figure>(loadModel(dir.file("quad.mesh.xml"), {}, report), "", report));
    v->setOverlaysVisible(false);
    v->frameCamera();
    ASSERT_EQ(report.items.size(), 1u);
    EXPECT_EQ(report.items[0].severity, Severity::Warning);
    EXPECT_NE(report.items[0].message.find("nowhere.png"), std::string::npos);
    const glm::dvec3 c = centreColour(*v);  // the white diffuse colour, lit: grey-white, not green
    EXPECT_LT(std::fabs(c.g - c.r), 20.0);
    EXPECT_GT(c.r, 120.0);
  }
}

}  // namespace
}  // namespace hanim::viewer::test
