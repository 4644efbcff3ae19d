// Per-frame cost of blending during a transition: our Blender (clip + transition segment,
// mode 2, then local-to-model) and a raw cross-fade kernel (two clips + transition segment + two
// blends + local-to-model), against OGRE 1.12's own AnimationState blending of two animations on
// the same skeleton (libOgreMain, headless) as the baseline. Skeletons: H-Anim LOA 2 (71 joints)
// and LOA 4 (146 joints) from core/hanim_tables.h. Every joint is animated with 31 keys per clip.
// Counters: ns_per_joint. Results: bench/README.md.
#include "core/hanim_tables.h"
#include "core/quaternion.h"
#include "pha/blender.h"

#include <OGRE/Ogre.h>
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

using namespace hanim;
using namespace hanim::pha;

namespace {

Skeleton loaSkeleton(int loa) {
  Skeleton s;
  const auto joints = jointsAtLoa(loa);
  for (const JointInfo* j : joints) {
    Bone b;
    b.name = j->name;
    s.bones.push_back(b);
  }
  for (size_t i = 0; i < joints.size(); ++i) {
    const std::string parent = expectedParent(joints[i]->name, loa).value_or("");
    s.bones[i].parent = parent.empty() ? -1 : s.find(parent);
    const int p = s.bones[i].parent;
    glm::dvec3 off(0.0, 0.05, 0.0);
    if (p >= 0 && joints[i]->defaultCenter.present && joints[size_t(p)]->defaultCenter.present)
      off = joints[i]->defaultCenter.value - joints[size_t(p)]->defaultCenter.value;
    s.bones[i].bind.translation = glm::vec3(off);
  }
  return s;
}

// Every bone turns about its own axis with a phase; the root also translates. 31 keys over 1 s.
Clip animatedClip(const Skeleton& s, const char* name, double phase) {
  Clip c;
  c.name = name;
  c.length = 1.0f;
  for (size_t b = 0; b < s.bones.size(); ++b) {
    Track t;
    t.bone = s.bones[b].name;
    const glm::vec3 axis = glm::normalize(glm::vec3(std::sin(b * 1.3 + phase), std::cos(b * 0.7), 0.5f));
    for (int k = 0; k <= 30; ++k) {
      Key key;
      key.time = k / 30.0f;
      key.pose.translation = s.bones[b].bind.translation;
      if (b == 0) key.pose.translation.z += 0.02f * k;
      key.pose.rotation = quatFromAxisAngle(axis, float(0.6 * std::sin(phase + k * 0.2 + b)));
      t.keys.push_back(key);
    }
    c.tracks.push_back(t);
  }
  return c;
}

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

void BM_BlenderTransitionFrame(benchmark::State& state) {
  Fixture f(int(state.range(0)));
  Blender p(f.timeline, f.skeleton);
  std::vector<Transform> model(p.boneCount());
  int64_t frame = 0;
  for (auto _ : state) {
    p.modelPose(windowTime(frame++), model.data());
    benchmark::DoNotOptimize(model.data());
  }
  state.counters["joints"] = double(p.boneCount());
  state.counters["ns_per_joint"] = benchmark::Counter(
      double(p.boneCount()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Two clips sampled, the transition segment sampled, both blends applied, then local-to-model:
// the most work a frame can need (a cross-fade of both clips under a transition).
void BM_CrossFadeKernel(benchmark::State& state) {
  Fixture f(int(state.range(0)));
  const BoundClip a(f.file->clips[0], f.skeleton), b(f.file->clips[1], f.skeleton);
  const SkeletonLayout layout(f.skeleton);
  Pose pa = f.skeleton.bindLocal(), pb = pa, pt = pa, model = pa;
  SampleCursor ca = a.makeCursor(), cb = b.makeCursor();
  Pose last = pa, first = pa;
  a.sample(1.0f, {}, ca, last.data());
  b.sample(0.0f, {}, cb, first.data());
  const TransitionSegment seg = TransitionSegment::between(last, first, pairedBones(a, b, false));
  int64_t frame = 0;
  for (auto _ : state) {
    const float x = float(frame++ % 30) / 30.0f;
    a.sample(0.75f + 0.25f * x, {}, ca, pa.data());
    b.sample(0.25f * x, {}, cb, pb.data());
    seg.sample(x, RotationInterpolation::Nlerp, pt.data());
    const float wt = peakWeight(WeightFunction::Cosine, x), wb = risingWeight(WeightFunction::Cosine, x);
    for (size_t i = 0; i < pa.size(); ++i) {
      blendInto(pa[i], pb[i], wb, RotationInterpolation::Nlerp);
      blendInto(pa[i], pt[i], wt, RotationInterpolation::Nlerp);
    }
    layout.localToModel(pa.data(), model.data());
    benchmark::DoNotOptimize(model.data());
  }
  state.counters["ns_per_joint"] = benchmark::Counter(
      double(pa.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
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
  state.counters["ns_per_joint"] = benchmark::Counter(
      double(f.skeleton.bones.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  Ogre::SkeletonManager::getSingleton().remove(skel);
}

}  // namespace

BENCHMARK(BM_BlenderTransitionFrame)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CrossFadeKernel)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OgreTwoAnimationBlend)->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
