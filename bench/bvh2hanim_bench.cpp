// bvh2hanim's speed target (issue: converting a 10,000-frame, 60-joint BVH takes at most 3x the
// time of parsing its numbers and writing the same number of output bytes, measured in the same
// run). The capture is made here: a Biovision-named figure of 60 joints (spine, arms with five
// fingers of three joints, legs with toes), every joint with three rotation channels, the root six,
// 10,000 frames of sines (183 values a frame, 1,830,000 values).
//   BM_ConvertBvh: parseBvh + bvhToHumanoid + writeX3dHumanoid, the work of one bvh2hanim input
//     short of the file system; counters: output bytes.
//   BM_ParseNumbersAndWriteBytes (baseline): every number of the text read with std::from_chars
//     (the whitespace-separated words that parse) and as many bytes as BM_ConvertBvh writes
//     appended to a std::string in 4 KiB blocks.
#include "converters/bvh/bvh_humanoid.h"
#include "converters/bvh/bvh_reader.h"
#include "core/x3d_writer.h"

#include <benchmark/benchmark.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

struct J {
  std::string name;
  int parent;
  double x, y, z;
};

std::vector<J> figure() {
  std::vector<J> j = {{"Hips", -1, 0, 0, 0}, {"Chest", 0, 0, 10, 0}, {"Neck", 1, 0, 40, 0}, {"Head", 2, 0, 12, 0}};
  for (int side = 0; side < 2; ++side) {
    const double s = side ? -1.0 : 1.0;
    const std::string n = side ? "Right" : "Left";
    const int collar = int(j.size());
    j.push_back({n + "Collar", 1, 5 * s, 35, 0});
    j.push_back({n + "Shoulder", collar, 12 * s, 0, 0});
    j.push_back({n + "Elbow", collar + 1, 28 * s, 0, 0});
    j.push_back({n + "Wrist", collar + 2, 25 * s, 0, 0});
    const int wrist = collar + 3;
    for (int f = 0; f < 5; ++f) {
      int parent = wrist;
      for (int k = 0; k < 3; ++k) {
        j.push_back(
            {n + "Finger" + std::to_string(f) + "_" + std::to_string(k), parent, (k ? 3 : 8) * s, 0, 2.0 * (f - 2)});
        parent = int(j.size()) - 1;
      }
    }
    const int hip = int(j.size());
    j.push_back({n + "Hip", 0, 9 * s, -5, 0});
    j.push_back({n + "Knee", hip, 0, -42, 0});
    j.push_back({n + "Ankle", hip + 1, 0, -40, 0});
    j.push_back({n + "Toe", hip + 2, 0, -6, 12});
  }
  return j;  // 4 + 2 x (4 + 15 + 4) = 50 joints ...
}

const std::string& capture() {
  static const std::string text = [] {
    std::vector<J> j = figure();
    // ... and 10 more: the spine split into vertebrae below the chest
    for (int k = 0; k < 10; ++k) j.push_back({"Spine" + std::to_string(k), k ? int(j.size()) - 1 : 0, 0, 1, 0});
    std::vector<std::vector<int>> children(j.size());
    for (size_t i = 1; i < j.size(); ++i) children[size_t(j[i].parent)].push_back(int(i));
    std::string t = "HIERARCHY\n";
    std::vector<int> order;
    char b[96];
    auto write = [&](auto&& self, int i, int depth) -> void {
      const std::string ind(size_t(depth), '\t');
      t += ind + (i ? "JOINT " : "ROOT ") + j[size_t(i)].name + "\n" + ind + "{\n";
      std::snprintf(b, sizeof b, "%s\tOFFSET %.5f %.5f %.5f\n", ind.c_str(), j[size_t(i)].x, j[size_t(i)].y,
                    j[size_t(i)].z);
      t += b;
      t += ind + (i ? "\tCHANNELS 3 Zrotation Xrotation Yrotation\n"
                    : "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n");
      order.push_back(i);
      if (children[size_t(i)].empty())
        t += ind + "\tEnd Site\n" + ind + "\t{\n" + ind + "\t\tOFFSET 0 2 0\n" + ind + "\t}\n";
      for (int c : children[size_t(i)]) self(self, c, depth + 1);
      t += ind + "}\n";
    };
    write(write, 0, 0);
    const int frames = 10000;
    t += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.0083333\n";
    for (int f = 0; f < frames; ++f) {
      for (size_t n = 0; n < order.size(); ++n) {
        const int channels = order[n] ? 3 : 6;
        for (int c = 0; c < channels; ++c) {
          const double v = order[n] == 0 && c < 3 ? (c == 1 ? 95.0 + 3.0 * std::sin(0.01 * f) : 0.02 * f)
                                                  : 30.0 * std::sin(0.013 * f + 0.7 * double(n) + 2.1 * c);
          std::snprintf(b, sizeof b, n + c ? " %.4f" : "%.4f", v);
          t += b;
        }
      }
      t += "\n";
    }
    return t;
  }();
  return text;
}

size_t convertedBytes() {
  static const size_t bytes = [] {
    hanim::Diagnostics d;
    hanim::bvh::HumanoidOptions o;
    o.clipName = "bench";
    const hanim::bvh::BvhFile f = hanim::bvh::parseBvh(capture(), "bench.bvh");
    return hanim::writeX3dHumanoid(hanim::bvh::bvhToHumanoid(f, o, d).scene).size();
  }();
  return bytes;
}

void BM_ConvertBvh(benchmark::State& state) {
  const std::string& text = capture();
  size_t bytes = 0;
  for (auto _ : state) {
    hanim::Diagnostics d;
    hanim::bvh::HumanoidOptions o;
    o.clipName = "bench";
    const hanim::bvh::BvhFile f = hanim::bvh::parseBvh(text, "bench.bvh");
    const std::string x3d = hanim::writeX3dHumanoid(hanim::bvh::bvhToHumanoid(f, o, d).scene);
    bytes = x3d.size();
    benchmark::DoNotOptimize(x3d.data());
  }
  state.counters["input_MB"] = double(text.size()) / 1e6;
  state.counters["output_MB"] = double(bytes) / 1e6;
}

// The parts of BM_ConvertBvh: reading, the humanoid, the X3D text.
void BM_ParseBvh(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(hanim::bvh::parseBvh(capture(), "bench.bvh").values.data());
}

void BM_HumanoidOfBvh(benchmark::State& state) {
  const hanim::bvh::BvhFile f = hanim::bvh::parseBvh(capture(), "bench.bvh");
  hanim::bvh::HumanoidOptions o;
  o.clipName = "bench";
  for (auto _ : state) {
    hanim::Diagnostics d;
    benchmark::DoNotOptimize(hanim::bvh::bvhToHumanoid(f, o, d).scene.clips.data());
  }
}

void BM_WriteX3d(benchmark::State& state) {
  const hanim::bvh::BvhFile f = hanim::bvh::parseBvh(capture(), "bench.bvh");
  hanim::bvh::HumanoidOptions o;
  o.clipName = "bench";
  hanim::Diagnostics d;
  const hanim::X3dHumanoidScene scene = hanim::bvh::bvhToHumanoid(f, o, d).scene;
  for (auto _ : state) benchmark::DoNotOptimize(hanim::writeX3dHumanoid(scene).data());
}

void BM_ParseNumbersAndWriteBytes(benchmark::State& state) {
  const std::string& text = capture();
  const size_t bytes = convertedBytes();
  const std::string block(4096, 'x');
  for (auto _ : state) {
    double sum = 0.0;
    size_t numbers = 0;
    const char* p = text.data();
    const char* end = p + text.size();
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r')) ++p;
      const char* w = p;
      while (p < end && *p != ' ' && *p != '\n' && *p != '\t' && *p != '\r') ++p;
      double v;
      if (std::from_chars(w, p, v).ec == std::errc()) {
        sum += v;
        ++numbers;
      }
    }
    std::string out;
    for (size_t n = 0; n < bytes; n += block.size()) out.append(block, 0, std::min(block.size(), bytes - n));
    benchmark::DoNotOptimize(sum);
    benchmark::DoNotOptimize(out.data());
    state.counters["numbers"] = double(numbers);
  }
  state.counters["output_MB"] = double(bytes) / 1e6;
}

}  // namespace

BENCHMARK(BM_ConvertBvh)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ParseBvh)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_HumanoidOfBvh)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_WriteX3d)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ParseNumbersAndWriteBytes)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_MAIN();
