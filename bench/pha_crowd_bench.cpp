// A crowd at 60 Hz: 1,000 figures (and a class of 30), each on its own program, and one frame of all of them —
// sampling, blending and local-to-model (Blender::modelPose into an SoA pose) — against the
// budget of one core at 60 Hz, 16.7 ms. A class of pupils doing the morning routine: every
// figure plays from one clip library of 8 clips on the H-Anim LOA 2 skeleton (71 joints, every
// joint animated at 30 keys a second, the root walking), bound once and shared (pha/clip_cache.h);
// each program is 40 clip instances drawn at random (0.6-2.0 s each) with given (0.2-0.6 s),
// automatic and no transitions, mode 2; the figures start at staggered times and loop, so at any
// moment some are inside a transition and a few jump back to their start.
//   BM_CrowdFrame                one frame of the crowd
//   BM_CrowdFrameQuantized       the same with quantised rotation keys
//   BM_CrowdFrameSkinning        the same plus every figure's skinning matrices
//   BM_CrowdFrameOwnClips        every figure binding its own copy of the clips (no cache)
//   BM_CrowdFrameReference       the same crowd through Blender::referenceModelPose (scalar),
//                                the in-run baseline
// Counters: figures, budget (frame time / 16.7 ms, CPU time), ns_per_joint. Results: bench/README.md.
#include "bench/blend_fixture.h"
#include "pha/blender.h"
#include "pha/skinning_matrices.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <random>

using namespace hanim;
using namespace hanim::pha;

namespace {

constexpr int kClips = 8;
constexpr int kInstances = 40;
constexpr double kFrame = 1.0 / 60.0;

struct Library {
  Skeleton skeleton = bench::loaSkeleton(2);
  std::shared_ptr<SkeletonFile> file = std::make_shared<SkeletonFile>();
  Library() {
    file->skeleton = skeleton;
    for (int c = 0; c < kClips; ++c) {
      const float seconds = 1.0f + 0.25f * float(c % 4);
      file->clips.push_back(
          bench::animatedClip(skeleton, "routine" + std::to_string(c), 0.9 * c, seconds, int(30 * seconds)));
    }
  }
};

const Library& library() {
  static const Library lib;
  return lib;
}

// One figure's program: kInstances clips of the library, random lengths and transitions.
Timeline program(std::mt19937& rng) {
  const Library& lib = library();
  Timeline tl;
  tl.program = "crowd.pha";
  tl.procedure = "main";
  tl.tickLength = 1.0;
  tl.mode = 2;
  tl.lanes.resize(1);
  ClipFile cf;
  cf.data = lib.file;
  tl.files = {cf};
  for (uint32_t i = 0; i < kClips; ++i) {
    ClipRef r;
    r.name = lib.file->clips[i].name;
    r.file = 0;
    r.index = i;
    r.clip = &lib.file->clips[i];
    r.length = r.clip->length;
    tl.clips.push_back(r);
  }
  std::uniform_real_distribution<double> seconds(0.6, 2.0), given(0.2, 0.6);
  double t = 0.0;
  for (uint32_t i = 0; i < kInstances; ++i) {
    ClipInstance in;
    in.clip = uint32_t(rng() % kClips);
    in.start = t;
    in.seconds = in.ticks = seconds(rng);
    in.rate = tl.clips[in.clip].length / in.seconds;
    in.next = i + 1 < kInstances ? i + 1 : kNone;
    in.hasTransition = i + 1 < kInstances;
    switch (rng() % 3) {
      case 0:
        in.transition.origin = TransitionOrigin::Given;
        in.transition.known = true;
        in.transition.ticks = in.transition.seconds = in.transition.givenTicks = given(rng);
        break;
      case 1:
        in.transition.origin = TransitionOrigin::Auto;
        break;
      default:
        in.transition.origin = TransitionOrigin::None;
        in.transition.known = true;
    }
    tl.instances.push_back(in);
    t += in.seconds;
  }
  tl.seconds = tl.ticks = t;
  return tl;
}

struct Crowd {
  std::vector<std::unique_ptr<Blender>> figures;
  std::vector<double> offset;  // each figure's program time at frame 0
  std::vector<SoaPose> poses;
  Crowd(size_t count, RotationKeys keys, bool shareClips) {
    std::mt19937 rng(2026);
    BlendSettings settings;
    settings.rotationKeys = keys;
    if (shareClips) settings.clipCache = std::make_shared<BoundClipCache>(library().skeleton, keys);
    for (size_t i = 0; i < count; ++i) {
      figures.push_back(std::make_unique<Blender>(program(rng), library().skeleton, settings));
      offset.push_back(std::uniform_real_distribution<double>(0.0, figures.back()->duration())(rng));
    }
    poses.resize(count);
  }
  // Program time of figure i at frame f: staggered, looping.
  double at(size_t i, int64_t f) const {
    const double d = figures[i]->duration();
    return std::fmod(offset[i] + double(f) * kFrame, d);
  }
};

void counters(benchmark::State& state, size_t figures) {
  state.counters["figures"] = double(figures);
  // CPU seconds per frame / the 60 Hz frame: below 1 fits one core
  state.counters["budget"] =
      benchmark::Counter(1.0 / 60.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["ns_per_joint"] =
      benchmark::Counter(double(figures) * double(library().skeleton.bones.size()),
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void crowdFrame(benchmark::State& state, RotationKeys keys, bool share) {
  const size_t kFigures = size_t(state.range(0));
  Crowd crowd(kFigures, keys, share);
  int64_t frame = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < kFigures; ++i) crowd.figures[i]->modelPose(crowd.at(i, frame), crowd.poses[i]);
    benchmark::ClobberMemory();
    ++frame;
  }
  counters(state, kFigures);
}

void BM_CrowdFrame(benchmark::State& state) { crowdFrame(state, RotationKeys::Exact, true); }
void BM_CrowdFrameQuantized(benchmark::State& state) { crowdFrame(state, RotationKeys::Quantized, true); }
void BM_CrowdFrameOwnClips(benchmark::State& state) { crowdFrame(state, RotationKeys::Exact, false); }

void BM_CrowdFrameSkinning(benchmark::State& state) {
  const size_t kFigures = size_t(state.range(0));
  Crowd crowd(kFigures, RotationKeys::Exact, true);
  const SkinningMatrices skin(crowd.figures[0]->layout(), library().skeleton);
  std::vector<std::vector<glm::mat4>> palettes(kFigures, std::vector<glm::mat4>(skin.size()));
  int64_t frame = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < kFigures; ++i) {
      crowd.figures[i]->modelPose(crowd.at(i, frame), crowd.poses[i]);
      skin.write(crowd.poses[i], palettes[i].data());
    }
    benchmark::ClobberMemory();
    ++frame;
  }
  counters(state, kFigures);
}

void BM_CrowdFrameReference(benchmark::State& state) {
  const size_t kFigures = size_t(state.range(0));
  Crowd crowd(kFigures, RotationKeys::Exact, true);
  std::vector<std::vector<Transform>> model(kFigures, std::vector<Transform>(library().skeleton.bones.size()));
  int64_t frame = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < kFigures; ++i) crowd.figures[i]->referenceModelPose(crowd.at(i, frame), model[i].data());
    benchmark::ClobberMemory();
    ++frame;
  }
  counters(state, kFigures);
}

}  // namespace

// 1,000 figures (the target), and a class of 30 (everything in the caches)
BENCHMARK(BM_CrowdFrame)->Arg(1000)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CrowdFrameQuantized)->Arg(1000)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CrowdFrameSkinning)->Arg(1000)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CrowdFrameOwnClips)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CrowdFrameReference)->Arg(1000)->Arg(30)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
