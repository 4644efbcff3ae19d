#include "viewer/frame_bench.h"

#include "viewer/gpu_skinning.h"
#include "viewer/viewer.h"

#include <vtkRenderWindow.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>

namespace hanim::viewer {

BenchStats runBench(Viewer& viewer, int frames) {
  BenchStats s;
  s.figures = viewer.figureCount();
  for (size_t i = 0; i < viewer.figureCount(); ++i) s.vertices += viewer.figure(i).vertexCount();
  const int* ws = viewer.window()->GetSize();
  s.width = ws[0];
  s.height = ws[1];
  for (int i = 0; i < 10; ++i) viewer.tick(1.0 / 60);
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    viewer.tick(1.0 / 60);
    const double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const FrameTimes& t = viewer.frameTimes();
    s.pose.push_back(t.pose);
    s.skin.push_back(t.skin);
    s.render.push_back(t.render);
    s.renderCpu.push_back(t.renderCpu);
    s.total.push_back(total);
  }
  return s;
}

namespace {
std::string row(const char* name, std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const double mean = v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  auto pct = [&](double p) {
    return v.empty() ? 0.0 : v[std::min(v.size() - 1, size_t(p * double(v.size() - 1) + 0.5))];
  };
  char buf[160];
  std::snprintf(buf, sizeof buf, "| %-28s | %8.3f | %8.3f | %8.3f | %8.3f |\n", name, pct(0.5), mean, pct(0.95),
                v.empty() ? 0.0 : v.back());
  return buf;
}
}  // namespace

std::string formatBench(const BenchStats& s, Viewer& viewer) {
  size_t gpu = 0;
  for (size_t i = 0; i < viewer.figureCount(); ++i) gpu += viewer.figure(i).skinning() == SkinningMode::Gpu;
  char head[240];
  std::snprintf(head, sizeof head,
                "pha-view --bench: %zu figures, %zu vertices in all, %dx%d, MSAA off, %zu frames, skinning: %zu on "
                "the GPU, %zu on the CPU; figures lit per %s\n\n",
                s.figures, s.vertices, s.width, s.height, s.total.size(), gpu, s.figures - gpu,
                viewer.options().shading == Shading::Vertex ? "vertex" : "fragment");
  std::string out = head;
  if (viewer.maxVertexUniforms() >= 0) {
    char gl[120];
    std::snprintf(gl, sizeof gl, "GL_MAX_VERTEX_UNIFORM_COMPONENTS %d (GPU skinning room for %d bones)\n\n",
                  viewer.maxVertexUniforms(), gpuBoneLimit(viewer.maxVertexUniforms()));
    out += gl;
  }
  out += "| phase (ms per frame)         |   median |     mean |      p95 |      max |\n";
  out += "|------------------------------|---------:|---------:|---------:|---------:|\n";
  out += row("sampling + blending + FK", s.pose);
  out += row(gpu == s.figures ? "bone uniforms + bounds" : "CPU skinning", s.skin);
  out += row("render (until GPU done)", s.render);
  out += row("render, process CPU time", s.renderCpu);
  out += row("whole frame", s.total);
  std::vector<double> t = s.total;
  std::sort(t.begin(), t.end());
  const double median = t.empty() ? 0.0 : t[t.size() / 2];
  char tail[120];
  std::snprintf(tail, sizeof tail, "\nmedian frame %.2f ms (%.0f fps): %s the 16 ms target\n", median,
                median > 0 ? 1000.0 / median : 0.0, median < 16.0 ? "meets" : "misses");
  out += tail;
  return out;
}

}  // namespace hanim::viewer
