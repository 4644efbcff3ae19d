// pha-view --bench: frame time statistics of the viewer's own loop (docs/viewer.md "Benchmark").
#pragma once

#include <string>
#include <vector>

namespace hanim::viewer {

class Viewer;

struct BenchStats {
  /// Per-frame milliseconds, one entry per measured frame.
  std::vector<double> pose, skin, render, renderCpu, total;
  size_t vertices = 0, figures = 0;
  int width = 0, height = 0;
};

/// Plays `frames` frames at 1/60 s of animation time each (after 10 warm-up frames, which also
/// absorb the first render's shader compilation) and records each phase.
BenchStats runBench(Viewer& viewer, int frames);

/// A table: median, mean, 95th percentile and max per phase, plus the setup line.
std::string formatBench(const BenchStats& stats, Viewer& viewer);

}  // namespace hanim::viewer
