// GPU skinning (viewer/gpu_skinning.h): the shader draws what CPU skinning draws, the geometry
// buffers are built once, the bounds follow the animation, and a model that does not fit stays
// on the CPU.
//
// Picture comparison: the same frame is captured from two viewers, one per skinning mode. Both
// compute v' = sum w_i M_i v in float with the same matrices in the same order, so the only
// differences are the GPU's rounding (fused multiply-adds): a few silhouette pixels that flip
// between figure and background. Measured here: 0 to 2 pixels differ at all, by at most 8 in a
// channel; one frame of motion changes ~3,000. The tolerance (kMaxDiffering pixels differing by more than
// kChannelSlack in some channel, in the 3D view's 320 x 211 = 67,520) is far below what one frame of
// motion (1/60 s) changes, which a test checks, so the comparison can fail. Checked by hand
// too: uploading the matrices transposed (m[r][c] instead of m[c][r] in uploadPalette) makes the
// three comparisons fail with 5,000-6,000 differing pixels, and leaving the normals unskinned
// (no normalMatrix replacement) with 2,700-4,200.
#include "tests/viewer/viewer_fixture.h"

#include "core/mesh.h"
#include "viewer/clip_source.h"
#include "viewer/gpu_skinning.h"

namespace hanim::viewer::test {
namespace {

using hanim::test::TempDir;

constexpr int kChannelSlack = 2;
constexpr size_t kMaxDiffering = 20;  // 0.03 % of the 3D view

struct Difference {
  size_t differing = 0;  // pixels with some channel off by more than kChannelSlack
  int maxChannel = 0;    // largest channel difference anywhere
};

// Over the 3D view (the hidden timeline strip's rows hold whatever the buffer had).
Difference compare(const Image& a, const Image& b, const PixelBox& view) {
  Difference d;
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  if (a.width != b.width || a.height != b.height) return {size_t(a.width) * size_t(a.height), 255};
  for (int y = view.y0; y <= view.y1; ++y)
    for (int x = view.x0; x <= view.x1; ++x) {
      int m = 0;
      for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])));
      d.maxChannel = std::max(d.maxChannel, m);
      d.differing += m > kChannelSlack;
    }
  return d;
}

// A viewer of one model playing its skeleton's clip `clip`, overlays hidden (the HUD is the same
// text in both modes anyway, but the comparison is about the figure).
std::unique_ptr<Viewer> clipViewer(const std::string& mesh, const std::string& clip, SkinningMode mode) {
  auto v = smallViewer({mesh}, 320, 240, mode);
  v->setSourceFactory([clip](const Figure& f, const PlaySettings& s) -> std::unique_ptr<AnimationSource> {
    auto src = std::make_unique<ClipSource>(loadClipSource(f.model().skeletonFile, clip, f.skeleton()));
    src->configure(s);
    return src;
  });
  v->setOverlaysVisible(false);
  v->frameCamera();
  return v;
}

Image at(Viewer& v, double t) {
  v.clock().seek(t);
  return v.capture();
}

TEST(GpuSkinning, GpuDrawsWhatCpuDrawsForTheMannequinMidWalk) {
  requireDisplay();
  TempDir dir;
  const std::string mesh = writeMannequin(dir.path());
  auto cpu = clipViewer(mesh, "walk", SkinningMode::Cpu);
  auto gpu = clipViewer(mesh, "walk", SkinningMode::Gpu);
  ASSERT_EQ(cpu->figure(0).skinning(), SkinningMode::Cpu);
  ASSERT_EQ(gpu->figure(0).skinning(), SkinningMode::Gpu) << (gpu->notes().empty() ? "" : gpu->notes()[0]);
  for (double t : {0.25, 0.6}) {  // legs apart, mid-stride
    const Difference d = compare(at(*cpu, t), at(*gpu, t), cpu->viewBox());
    EXPECT_LE(d.differing, kMaxDiffering) << "t = " << t << ", max channel difference " << d.maxChannel;
  }
  // the comparison sees one frame of motion: CPU at t against GPU at t + 1/60 s
  const Difference moved = compare(at(*cpu, 0.25), at(*gpu, 0.25 + 1.0 / 60), cpu->viewBox());
  EXPECT_GT(moved.differing, 10 * kMaxDiffering);
}

TEST(GpuSkinning, GpuDrawsWhatCpuDrawsForMiraWalking) {
  TempDir dir;
  const WalkingMira mira = convertMira(dir.path());
  if (!mira.skip.empty()) GTEST_SKIP() << mira.skip;
  ASSERT_EQ(mira.error, "");
  requireDisplay();
  auto make = [&](SkinningMode mode) {
    auto v = smallViewer({mira.mesh}, 320, 240, mode);
    playProgram(*v, mira.program);
    v->setOverlaysVisible(false);
    v->frameCamera();
    return v;
  };
  auto cpu = make(SkinningMode::Cpu);
  auto gpu = make(SkinningMode::Gpu);
  ASSERT_EQ(gpu->figure(0).skinning(), SkinningMode::Gpu) << (gpu->notes().empty() ? "" : gpu->notes()[0]);
  EXPECT_GT(gpu->figure(0).vertexCount(), 19000u);  // the 20,009-vertex skin
  const Difference d = compare(at(*cpu, 1.4), at(*gpu, 1.4), cpu->viewBox());
  EXPECT_LE(d.differing, kMaxDiffering) << "max channel difference " << d.maxChannel;
  const Difference moved = compare(at(*cpu, 1.4), at(*gpu, 1.4 + 1.0 / 60), cpu->viewBox());
  EXPECT_GT(moved.differing, 10 * kMaxDiffering);
}

// A mesh file with more than 4 influences on a vertex (core's writer limits to 4, so the extra
// lines are added to its text, as a third-party exporter might write them): two extra influences
// of weight 0.05 for every assignment, so a vertex with 2 or more original influences has 6 or
// more. Both paths keep the 4 largest and renormalise (OGRE's rule), and then agree.
TEST(GpuSkinning, MoreThanFourInfluencesAreLimitedTheSameWayInBothModes) {
  requireDisplay();
  TempDir dir;
  const std::string plain = writeMannequin(dir.path());
  const size_t bones = readSkeletonXmlFile(dir.file("mannequin.skeleton.xml")).skeleton.bones.size();
  std::string xml = hanim::test::readText(plain), out;
  const std::string tag = "<vertexboneassignment vertexindex=\"";
  size_t pos = 0, added = 0;
  while (true) {
    const size_t at = xml.find(tag, pos);
    if (at == std::string::npos) break;
    const size_t end = xml.find("/>", at) + 2;
    out += xml.substr(pos, end - pos);
    const std::string line = xml.substr(at, end - at);
    const unsigned vertex = unsigned(std::stoul(line.substr(tag.size())));
    const size_t bi = line.find("boneindex=\"") + 11;
    const unsigned bone = unsigned(std::stoul(line.substr(bi)));
    for (unsigned k : {3u, 7u}) {
      out += "\n<vertexboneassignment vertexindex=\"" + std::to_string(vertex) + "\" boneindex=\"" +
             std::to_string((bone + k) % bones) + "\" weight=\"0.05\"/>";
      ++added;
    }
    pos = end;
  }
  out += xml.substr(pos);
  ASSERT_GT(added, 1000u);
  hanim::test::writeText(plain, out);
  const std::string mesh = dir.file("mannequin.mesh.xml");
  auto cpu = clipViewer(mesh, "walk", SkinningMode::Cpu);
  auto gpu = clipViewer(mesh, "walk", SkinningMode::Gpu);
  ASSERT_EQ(gpu->figure(0).skinning(), SkinningMode::Gpu) << (gpu->notes().empty() ? "" : gpu->notes()[0]);
  EXPECT_GT(gpu->figure(0).verticesOverFourInfluences(), 0u);
  EXPECT_EQ(cpu->figure(0).verticesOverFourInfluences(), gpu->figure(0).verticesOverFourInfluences());
  const Difference d = compare(at(*cpu, 0.6), at(*gpu, 0.6), cpu->viewBox());
  EXPECT_LE(d.differing, kMaxDiffering) << "max channel difference " << d.maxChannel;
}

// The point of GPU skinning: playing changes no geometry buffer and compiles no shader. The same
// check on the CPU path shows it can fail (there the buffers are rebuilt every frame).
TEST(GpuSkinning, PlayingRebuildsNoBufferAndNoShader) {
  requireDisplay();
  TempDir dir;
  const std::string mesh = writeMannequin(dir.path());
  auto gpu = clipViewer(mesh, "walk", SkinningMode::Gpu);
  auto cpu = clipViewer(mesh, "walk", SkinningMode::Cpu);
  at(*gpu, 0.1);
  at(*cpu, 0.1);
  auto stamps = [](Viewer& v) {
    std::vector<vtkMTimeType> s;
    for (SkinnedMapper* m : v.figure(0).mappers()) s.push_back(m->bufferBuildTime()), s.push_back(m->shaderBuildTime());
    return s;
  };
  const auto g0 = stamps(*gpu), c0 = stamps(*cpu);
  ASSERT_FALSE(g0.empty());
  for (vtkMTimeType t : g0) EXPECT_GT(t, 0u) << "never built: nothing drawn";
  for (double t : {0.3, 0.5, 0.7}) {
    at(*gpu, t);
    at(*cpu, t);
  }
  EXPECT_EQ(stamps(*gpu), g0);
  const auto c1 = stamps(*cpu);
  ASSERT_EQ(c1.size(), c0.size());
  EXPECT_NE(c1[0], c0[0]) << "CPU skinning rebuilds the buffers";
}

// With GPU skinning the polydata stays in the bind pose; the bounds the renderer culls and clips
// with must still hold every skinned vertex.
TEST(GpuSkinning, DrawnBoundsHoldTheSkinnedMesh) {
  requireDisplay();
  TempDir dir;
  auto v = clipViewer(writeMannequin(dir.path()), "walk", SkinningMode::Gpu);
  for (double t : {0.0, 0.25, 0.6}) {
    at(*v, t);
    Figure& f = v->figure(0);
    glm::vec3 lo, hi;
    f.drawnBounds(lo, hi);
    const glm::mat4 toModel = glm::inverse(f.placement());
    glm::vec3 slo(1e9f), shi(-1e9f);
    for (const glm::vec3& w : f.worldVertices()) {
      const glm::vec3 p(toModel * glm::vec4(w, 1.0f));
      slo = glm::min(slo, p);
      shi = glm::max(shi, p);
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(lo[k], slo[k] + 1e-4f) << "t = " << t << " axis " << k;
      EXPECT_GE(hi[k], shi[k] - 1e-4f) << "t = " << t << " axis " << k;
      // conservative but not absurd: within 0.5 m of the mesh's own box (bone boxes of a limb
      // swinging)
      EXPECT_GT(lo[k], slo[k] - 0.5f);
      EXPECT_LT(hi[k], shi[k] + 0.5f);
    }
  }
}

TEST(GpuSkinning, AModelWithTooManyBonesForTheUniformsStaysOnTheCpu) {
  requireDisplay();
  TempDir dir;
  ViewerOptions o;
  o.width = 160;
  o.height = 120;
  o.offscreen = true;
  o.skinning = SkinningMode::Cpu;
  Viewer v(o);
  Diagnostics report;
  auto f = std::make_unique<Figure>(loadModel(writeMannequin(dir.path()), {}, report), "", report);
  const size_t bones = f->skeleton().bones.size();
  // gpuBoneLimit: (components - 1024) / 16 - 1 bones, so bones + 1 entries need exactly
  // 1024 + 16 * (bones + 1) components
  const int enough = 1024 + 16 * int(bones + 1);
  EXPECT_EQ(gpuBoneLimit(enough), int(bones));
  const std::string why = f->useGpuSkinning(enough - 16);
  EXPECT_NE(why.find(std::to_string(bones) + " bones"), std::string::npos) << why;
  EXPECT_EQ(f->skinning(), SkinningMode::Cpu);
  EXPECT_EQ(f->useGpuSkinning(enough), "");
  EXPECT_EQ(f->skinning(), SkinningMode::Gpu);
  // this machine's OpenGL: llvmpipe allows far more than JinLOA4's 146 bones
  const int here = maxVertexUniformComponents(v.window());
  EXPECT_GE(gpuBoneLimit(here), 146) << here << " components";
}

}  // namespace
}  // namespace hanim::viewer::test
