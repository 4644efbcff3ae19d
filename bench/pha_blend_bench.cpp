// Per-frame cost of blending during a transition (clip + transition segment, mode 2, then
// local-to-model), LOA 2 (71 joints) and LOA 4 (146 joints) skeletons from core/hanim_tables.h,
// every joint animated with 31 keys per clip:
//   BM_BlenderTransitionFrame     Blender::modelPose (SoA, SIMD), Transforms out
//   BM_BlenderTransitionFrameSoa  the same into an SoA pose (no conversion at the end)
//   BM_BlenderQuantizedFrame      modelPose with quantised rotation keys
//   BM_ReferenceTransitionFrame   Blender::referenceModelPose: the same frame in scalar code (the
//                                 in-run baseline the SoA path is measured against)
//   BM_CrossFadeKernel[Reference] two clips + transition segment + two blends + local-to-model
//   BM_SkinningMatrices           modelPose (SoA) + the skinning matrices (pha/skinning_matrices.h)
//   BM_OgreTwoAnimationBlend      OGRE 1.12 blending two AnimationStates (libOgreMain, headless)
// Counters: ns_per_joint. Results: bench/README.md.
#include "bench/blend_fixture.h"
#include "core/quaternion.h"
#include "pha/blender.h"
#include "pha/skinning_matrices.h"
#include "pha/soa_blend.h"

#include <OGRE/Ogre.h>
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

using namespace hanim;
using namespace hanim::pha;
using hanim::bench::animatedClip;
using hanim::bench::loaSkeleton;

namespace {

struct Fixture {
  Skeleton skeleton;
  std::shared_ptr<SkeletonFile> file = std::make_shared<SkeletonFile>();
  Timeline timeline;
  explicit Fixture(int loa) : skeleton(loaSkeleton(loa)) {
    file->skeleton = skeleton;
    file->clips = {animatedClip(skeleton, "a", 0.0), animatedClip(skeleton, "b", 1.7)};
    timeline.program = "bench.pha";
    timeline.procedure = "main";
    timeline.tickLength = 1.0;
    timeline.ticks = timeline.seconds = 2.0;
    timeline.lanes.resize(1);
    ClipFile cf;
    cf.data = file;
    timeline.files = {cf};
    for (uint32_t i = 0; i < 2; ++i) {
      ClipRef r;
      r.name = file->clips[i].name;
      r.file = 0;
      r.index = i;
      r.clip = &file->clips[i];
      r.length = 1.0;
      timeline.clips.push_back(r);
      ClipInstance in;
      in.start = i;
      in.seconds = in.ticks = 1.0;
      in.clip = i;
      in.next = i == 0 ? 1 : kNone;
      in.hasTransition = i == 0;
      in.transition.origin = TransitionOrigin::Given;
      in.transition.known = true;
      in.transition.ticks = in.transition.seconds = in.transition.givenTicks = 0.5;
      timeline.instances.push_back(in);
    }
  }
};

// Times inside the mode-2 window [0.75, 1.25], stepping at 60 fps and wrapping.
double windowTime(int64_t frame) { return 0.75 + 0.5 * double(frame % 30) / 30.0; }

void perJoint(benchmark::State& state, size_t joints) {
  state.counters["joints"] = double(joints);
  state.counters["ns_per_joint"] =
      benchmark::Counter(double(joints), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_BlenderTransitionFrame(benchmark::State& state) {
  Fixture f(int(state.range(0)));
  Blender p(f.timeline, f.skeleton);
  std::vector<Transform> model(p.boneCount());
  int64_t frame = 0;
  for (auto _ : state) {
    p.modelPose(windowTime(frame++), model.data());
    benchmark::DoNotOptimize(model.data());
  }
  perJoint(state, p.boneCount());
}

void BM_BlenderTransitionFrameSoa(benchmark::State& state) {
  Fixture f(int(state.range(0)));
  Blender p(f.timeline, f.skeleton);
  SoaPose model;
  int64_t frame = 0;
  for (auto _ : state) {
    p.modelPose(windowTime(frame++), model);
    benchmark::DoNotOptimize(model.data());
  }
  perJoint(state, p.boneCount());
}

void BM_BlenderQuantizedFrame(benchmark::State& state) {
  Fixture f(int(state.range(0)));
  BlendSettings settings;
  settings.rotationKeys = RotationKeys::Quantized;
  Blender p(f.timeline, f.skeleton, settings);
  std::vector<Transform> model(p.boneCount());
  int64_t frame = 0;
  for (auto _ : state) {
    p.modelPose(windowTime(frame++), model.data());
    benchmark::DoNotOptimize(model.data());
  }
  perJoint(state, p.boneCount());
}

void BM_ReferenceTransitionFrame(benchmark::State& state) {
  Fixture f(int(state.range(0)));
  Blender p(f.timeline, f.skeleton);
  std::vector<Transform> model(p.boneCount());
  int64_t frame = 0;
  for (auto _ : state) {
    p.referenceModelPose(windowTime(frame++), model.data());
    benchmark::DoNotOptimize(model.data());
  }
  perJoint(state, p.boneCount());
}

void BM_SkinningMatrices(benchmark::State& state) {
  Fixture f(int(state.range(0)));
  Blender p(f.timeline, f.skeleton);
  const SkinningMatrices skin(p.layout(), f.skeleton);
  SoaPose model;
  std::vector<glm::mat4> palette(p.boneCount());
  int64_t frame = 0;
  for (auto _ : state) {
    p.modelPose(windowTime(frame++), model);
    skin.write(model, palette.data());
    benchmark::DoNotOptimize(palette.data());
  }
  perJoint(state, p.boneCount());
}

// Two clips sampled, the transition segment sampled, both blends applied, then local-to-model:
// the most work a frame can need (a cross-fade of both clips under a transition). SoA.
void BM_CrossFadeKernel(benchmark::State& state) {
  Fixture f(int(state.range(0)));
  const SkeletonLayout layout(f.skeleton);
  const BoundClip a(f.file->clips[0], f.skeleton, layout), b(f.file->clips[1], f.skeleton, layout);
  SoaPose pa, pb, model;
  const Pose bind = f.skeleton.bindLocal();
  layout.toSoa(bind.data(), pa);
  pb = model = pa;
  SoaCursor ca, cb;
  Pose last = bind, first = bind;
  SampleCursor ra = a.makeCursor(), rb = b.makeCursor();
  a.referenceSample(1.0f, {}, ra, last.data());
  b.referenceSample(0.0f, {}, rb, first.data());
  const TransitionSegment seg = TransitionSegment::between(last, first, pairedBones(a, b, false));
  SoaPose from, to;
  Pose segFrom = bind, segTo = bind;
  for (size_t i = 0; i < seg.bones.size(); ++i) {
    segFrom[size_t(seg.bones[i])] = seg.from[i];
    segTo[size_t(seg.bones[i])] = seg.to[i];
  }
  layout.toSoa(segFrom.data(), from);
  layout.toSoa(segTo.data(), to);
  int64_t frame = 0;
  for (auto _ : state) {
    const float x = float(frame++ % 30) / 30.0f;
    a.sample(0.75f + 0.25f * x, {}, ca, pa);
    b.sample(0.25f * x, {}, cb, pb);
    const float wt = peakWeight(WeightFunction::Cosine, x), wb = risingWeight(WeightFunction::Cosine, x);
    for (size_t g = 0; g < pa.size(); ++g) {
      blendGroup(pa[g], pb[g], wb, 15, RotationInterpolation::Nlerp);
      blendTransitionGroup(pa[g], from[g], to[g], x, wt, 15, RotationInterpolation::Nlerp);
    }
    layout.localToModel(pa, model);
    benchmark::DoNotOptimize(model.data());
  }
  perJoint(state, f.skeleton.bones.size());
}

// The same kernel in the scalar reference code (one bone at a time on Transforms).
void BM_CrossFadeKernelReference(benchmark::State& state) {
  Fixture f(int(state.range(0)));
  const BoundClip a(f.file->clips[0], f.skeleton), b(f.file->clips[1], f.skeleton);
  const SkeletonLayout layout(f.skeleton);
  Pose pa = f.skeleton.bindLocal(), pb = pa, pt = pa, model = pa;
  SampleCursor ca = a.makeCursor(), cb = b.makeCursor();
  Pose last = pa, first = pa;
  a.referenceSample(1.0f, {}, ca, last.data());
  b.referenceSample(0.0f, {}, cb, first.data());
  const TransitionSegment seg = TransitionSegment::between(last, first, pairedBones(a, b, false));
  int64_t frame = 0;
  for (auto _ : state) {
    const float x = float(frame++ % 30) / 30.0f;
    a.referenceSample(0.75f + 0.25f * x, {}, ca, pa.data());
    b.referenceSample(0.25f * x, {}, cb, pb.data());
    seg.sample(x, RotationInterpolation::Nlerp, pt.data());
    const float wt = peakWeight(WeightFunction::Cosine, x), wb = risingWeight(WeightFunction::Cosine, x);
    for (size_t i = 0; i < pa.size(); ++i) {
      blendInto(pa[i], pb[i], wb, RotationInterpolation::Nlerp);
      blendInto(pa[i], pt[i], wt, RotationInterpolation::Nlerp);
    }
    layout.localToModel(pa.data(), model.data());
    benchmark::DoNotOptimize(model.data());
  }
  perJoint(state, pa.size());
}

// OGRE 1.12: the same skeleton and two animations (keys as deltas from the bind pose, as OGRE
// stores them), both AnimationStates enabled with weights w and 1-w, setAnimationState (reset +
// apply both) and _updateTransforms (derived transforms: local-to-model).
struct OgreRuntime {
  std::unique_ptr<Ogre::LogManager> logs;
  std::unique_ptr<Ogre::Root> root;
  OgreRuntime() {
    logs = std::make_unique<Ogre::LogManager>();
    logs->createLog("bench-ogre.log", true, false, true);
    logs->setLogDetail(Ogre::LL_LOW);
    root = std::make_unique<Ogre::Root>("", "", "");
  }
};
OgreRuntime& ogre() {
  static OgreRuntime rt;
  return rt;
}

void BM_OgreTwoAnimationBlend(benchmark::State& state) {
  ogre();
  Fixture f(int(state.range(0)));
  static int serial = 0;
  Ogre::SkeletonPtr skel = Ogre::SkeletonManager::getSingleton().create(
      "bench" + std::to_string(++serial), Ogre::ResourceGroupManager::DEFAULT_RESOURCE_GROUP_NAME, true);
  for (size_t i = 0; i < f.skeleton.bones.size(); ++i) skel->createBone(f.skeleton.bones[i].name, Ogre::ushort(i));
  for (size_t i = 0; i < f.skeleton.bones.size(); ++i) {
    Ogre::Bone* b = skel->getBone(Ogre::ushort(i));
    const glm::vec3 t = f.skeleton.bones[i].bind.translation;
    b->setPosition(t.x, t.y, t.z);
    if (f.skeleton.bones[i].parent >= 0) skel->getBone(Ogre::ushort(f.skeleton.bones[i].parent))->addChild(b);
  }
  skel->setBindingPose();
  for (const Clip& c : f.file->clips) {
    Ogre::Animation* anim = skel->createAnimation(c.name, c.length);
    for (const Track& tr : c.tracks) {
      const int bone = f.skeleton.find(tr.bone);
      Ogre::NodeAnimationTrack* nt = anim->createNodeTrack(Ogre::ushort(bone), skel->getBone(Ogre::ushort(bone)));
      const glm::vec3 bind = f.skeleton.bones[size_t(bone)].bind.translation;
      for (const Key& k : tr.keys) {
        Ogre::TransformKeyFrame* kf = nt->createNodeKeyFrame(k.time);
        const glm::vec3 d = k.pose.translation - bind;
        kf->setTranslate(Ogre::Vector3(d.x, d.y, d.z));
        kf->setRotation(Ogre::Quaternion(k.pose.rotation.w, k.pose.rotation.x, k.pose.rotation.y, k.pose.rotation.z));
      }
    }
  }
  Ogre::AnimationStateSet set;
  skel->_initAnimationState(&set);
  Ogre::AnimationState* sa = set.getAnimationState("a");
  Ogre::AnimationState* sb = set.getAnimationState("b");
  sa->setEnabled(true);
  sb->setEnabled(true);
  sa->setLoop(false);
  sb->setLoop(false);
  int64_t frame = 0;
  for (auto _ : state) {
    const float x = float(frame++ % 30) / 30.0f;
    const float w = risingWeight(WeightFunction::Cosine, x);
    sa->setTimePosition(0.75f + 0.25f * x);
    sb->setTimePosition(0.25f * x);
    sa->setWeight(1.0f - w);
    sb->setWeight(w);
    skel->setAnimationState(set);
    skel->_updateTransforms();
    benchmark::DoNotOptimize(skel->getBone(Ogre::ushort(f.skeleton.bones.size() - 1))->_getDerivedPosition());
  }
  perJoint(state, f.skeleton.bones.size());
  Ogre::SkeletonManager::getSingleton().remove(skel);
}

}  // namespace

BENCHMARK(BM_BlenderTransitionFrame)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BlenderTransitionFrameSoa)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BlenderQuantizedFrame)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReferenceTransitionFrame)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SkinningMatrices)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CrossFadeKernel)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CrossFadeKernelReference)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OgreTwoAnimationBlend)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
