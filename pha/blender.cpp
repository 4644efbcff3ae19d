#include "pha/blender.h"

#include "pha/parallel.h"
#include "pha/soa_blend.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <stdexcept>

namespace hanim::pha {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// A frame's working poses. One set per thread, shared by every Blender the thread runs (a frame
// leaves nothing in them): a crowd of players then keeps one set hot in the cache instead of a
// set per figure.
struct FrameScratch {
  SoaPose local, model, branch;
  BlendScratch blend;
};
FrameScratch& frameScratch(size_t groups) {
  static thread_local FrameScratch s;
  s.local.resize(groups);
  s.model.resize(groups);
  s.branch.resize(groups);
  return s;
}
const BoundClip& holdClip() {
  static const BoundClip empty;  // no tracks: the bind pose (a parallel seen from its parent lane)
  return empty;
}
std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}
}  // namespace

struct Blender::Segment {
  const BoundClip* clip = &holdClip();
  uint32_t instance = kNone;  // kNone: the hold of parallel `parallel`
  uint32_t parallel = kNone;
  double start = 0.0;    // program seconds at which the clip's time 0 plays
  double seconds = 0.0;  // how long the clip plays (its end pose holds after that)
  double rate = 1.0;     // clip seconds per program second (R6.3)
  RootFrame root;
  SampleCursor cursor;  // referencePose() only (sized on first use)
};

// A transition segment in SoA form: the groups holding paired bones, with `from` and `to` in the
// paired lanes (`lanes`, bit per lane).
struct Blender::SoaTransition {
  std::vector<uint32_t> groups;
  std::vector<int> lanes;
  SoaPose from, to;
};

struct Blender::Boundary {
  double begin = 0.0, end = 0.0, joint = 0.0, seconds = 0.0;
  BlendMode mode = BlendMode::AcrossJoint;
  WeightFunction weight = WeightFunction::Cosine;
  TransitionSegment segment;
  SoaTransition soa;
};

struct Blender::Chain {
  uint32_t lane = 0;
  std::vector<uint8_t> mask;  // bones it drives (all for lane 0)
  double weight = -1.0;       // R9 branch weight, < 0 = later branch wins
  double activeBegin = -kInf, activeEnd = kInf;
  bool hasPred = false, hasSucc = false;
  std::vector<Segment> segs;
  std::vector<Boundary> bounds;  // bounds[i] joins segs[i] and segs[i+1]
  size_t cursor = 0;
  std::vector<int> laneMask;  // `mask` per SoA group (bit per lane)
  // The player's sampling cursors: the segments sampled last (one, or two inside a window whose
  // base switches from the first segment to the second), least recently used rebound.
  struct CursorSlot {
    size_t segment = size_t(-1);
    uint64_t used = 0;
    SoaCursor cursor;
  };
  CursorSlot cursors[2];
  uint64_t clock = 0;
};

Blender::~Blender() = default;
Blender::Blender(Blender&&) noexcept = default;
Blender& Blender::operator=(Blender&&) noexcept = default;

Blender::Blender(const Timeline& timeline, const Skeleton& skeleton, BlendSettings settings)
    : timeline_(timeline), skeleton_(skeleton), layout_(skeleton), settings_(std::move(settings)) {
  const int m = settings_.mode ? int(*settings_.mode) : timeline_.mode;
  if (m < 1 || m > 3) throw std::invalid_argument("blend mode must be 1, 2 or 3, not " + std::to_string(m));
  mode_ = BlendMode(m);
  duration_ = timeline_.seconds;
  bind_ = skeleton_.bindLocal();
  rootBone_ = skeleton_.find("humanoid_root");
  if (rootBone_ < 0)
    for (size_t i = 0; i < skeleton_.bones.size(); ++i)
      if (skeleton_.bones[i].parent < 0) {
        rootBone_ = int(i);
        break;
      }
  BoundClipCache* cache = settings_.clipCache.get();
  if (cache && (!sameSkeleton(cache->skeleton(), skeleton_) || cache->rotationKeys() != settings_.rotationKeys))
    throw std::invalid_argument("the clip cache is for another skeleton or rotation key format");
  clips_.reserve(timeline_.clips.size());
  for (const ClipRef& ref : timeline_.clips) {
    if (!ref.clip) throw std::invalid_argument("timeline is not linked: clip '" + ref.name + "' has no data");
    BoundClip::BindReport report;
    if (cache) {
      const BoundClipCache::Entry& e =
          cache->bind(*ref.clip, ref.file < timeline_.files.size() ? timeline_.files[ref.file].data : nullptr);
      clips_.push_back(e.clip);
      report = e.report;
    } else {
      clips_.push_back(
          std::make_shared<const BoundClip>(*ref.clip, skeleton_, layout_, &report, settings_.rotationKeys));
    }
    if (!report.unknownBones.empty()) {
      std::string names;
      for (const std::string& n : report.unknownBones) names += (names.empty() ? "" : ", ") + n;
      diagnostics_.note("", 0, 0, "clip '" + ref.name + "' animates bones the model lacks (ignored): " + names,
                        "R11.1");
    }
  }
  for (size_t i = 0; i < timeline_.instances.size(); ++i) {
    const ClipInstance& in = timeline_.instances[i];
    if (in.clip >= clips_.size() || in.lane >= std::max<size_t>(1, timeline_.lanes.size()) || !(in.seconds > 0.0))
      throw std::invalid_argument("timeline is not linked: instance " + std::to_string(i) + " is malformed");
  }
  starts_.resize(timeline_.instances.size());
  lengths_.resize(timeline_.instances.size());
  for (size_t i = 0; i < timeline_.instances.size(); ++i) {
    starts_[i] = timeline_.instances[i].start;
    lengths_[i] = timeline_.instances[i].seconds;
  }
  frames_.resize(timeline_.instances.size());
  infoOfInstance_.assign(timeline_.instances.size(), -1);
  scratchBranch_ = bind_;
  scratchTransition_ = bind_;
  scratchModelLocal_ = bind_;
  layout_.toSoa(bind_.data(), bindSoa_);
  rootSlot_ = rootBone_ >= 0 ? layout_.slotOf(rootBone_) : -1;
  buildChains();
  layRootMotion();
  buildBoundaries();
  size_t tracks = 0, groups = 0;
  for (const auto& c : clips_) {
    tracks = std::max(tracks, c->trackCount());
    groups = std::max(groups, c->animatedGroups());
  }
  for (Chain& c : chains_) {
    c.laneMask.assign(layout_.groupCount(), 0);
    for (size_t b = 0; b < c.mask.size(); ++b)
      if (c.mask[b]) c.laneMask[size_t(layout_.slotOf(int(b))) / 4] |= 1 << (layout_.slotOf(int(b)) % 4);
    for (Chain::CursorSlot& k : c.cursors) k.cursor.reserve(groups, tracks);
  }
}

Blender::SoaTransition Blender::soaTransition(const TransitionSegment& seg) const {
  std::vector<int> at(layout_.groupCount(), -1);  // group -> index in the result
  for (int bone : seg.bones) at[size_t(layout_.slotOf(bone)) / 4] = 0;
  SoaTransition x;
  for (size_t g = 0; g < at.size(); ++g)
    if (at[g] >= 0) {
      at[g] = int(x.groups.size());
      x.groups.push_back(uint32_t(g));
    }
  x.lanes.assign(x.groups.size(), 0);
  x.from.assign(x.groups.size(), SoaTransform::identity());
  x.to = x.from;
  for (size_t i = 0; i < seg.bones.size(); ++i) {
    const int slot = layout_.slotOf(seg.bones[i]);
    const size_t k = size_t(at[size_t(slot) / 4]);
    x.lanes[k] |= 1 << (slot % 4);
    x.from[k].set(slot % 4, seg.from[i]);
    x.to[k].set(slot % 4, seg.to[i]);
  }
  return x;
}

// Lane 0 holds the main sequence; a parallel appears in its parent lane as one "hold" segment
// (bind pose) spanning it, so joints no branch drives ease to and from the bind pose (R7.2
// decision) instead of snapping. Each branch lane is played with the clip before the parallel and
// the clip after it as its first and last segments, so its edges get their own transitions (R9).
void Blender::buildChains() {
  const auto& inst = timeline_.instances;
  const size_t laneCount = std::max<size_t>(1, timeline_.lanes.size());
  std::vector<uint32_t> pred(inst.size(), kNone);
  for (uint32_t i = 0; i < inst.size(); ++i)
    if (inst[i].next != kNone && inst[i].next < inst.size()) pred[inst[i].next] = i;

  auto instanceSegment = [&](uint32_t i) {
    Segment s;
    s.clip = clips_[inst[i].clip].get();
    s.instance = i;
    s.start = inst[i].start;
    s.seconds = inst[i].seconds;
    s.rate = double(s.clip->length()) / s.seconds;
    return s;
  };
  chains_.clear();
  chains_.resize(laneCount);
  for (uint32_t l = 0; l < laneCount; ++l) {
    Chain& c = chains_[l];
    c.lane = l;
    c.mask = std::vector<uint8_t>(bind_.size(), 1);
    for (uint32_t i = 0; i < inst.size(); ++i)
      if (inst[i].lane == l) c.segs.push_back(instanceSegment(i));
    for (uint32_t p = 0; p < timeline_.parallels.size(); ++p) {
      const Parallel& par = timeline_.parallels[p];
      if (par.lanes.empty() || par.lanes[0] >= timeline_.lanes.size()) continue;
      if (timeline_.lanes[par.lanes[0]].parent != l) continue;
      Segment h;
      h.parallel = p;
      h.start = par.start;
      h.seconds = par.seconds;
      c.segs.push_back(h);
    }
    std::stable_sort(c.segs.begin(), c.segs.end(),
                     [](const Segment& a, const Segment& b) { return a.start < b.start; });
    if (l == 0 || l >= timeline_.lanes.size()) continue;
    const Lane& lane = timeline_.lanes[l];
    std::vector<std::string> missing;
    c.mask = jointMask(skeleton_, layout_, lane.joints, &missing);
    for (const std::string& j : missing)
      diagnostics_.warning(
          "", 0, 0, "branch " + std::to_string(lane.branch) + " names joint '" + j + "' which the model lacks", "R9");
    c.weight = lane.weight;
    if (lane.parallel < timeline_.parallels.size()) {
      const Parallel& par = timeline_.parallels[lane.parallel];
      c.activeBegin = par.start;
      c.activeEnd = par.start + par.seconds;
      const uint32_t firstOfBranch0 = par.lanes.empty() ? kNone : timeline_.lanes[par.lanes[0]].first;
      const uint32_t before = firstOfBranch0 < inst.size() ? pred[firstOfBranch0] : kNone;
      if (before != kNone && inst[before].lane != l) {
        c.segs.insert(c.segs.begin(), instanceSegment(before));
        c.hasPred = true;
      }
      const uint32_t after = lane.last < inst.size() ? inst[lane.last].next : kNone;
      if (after != kNone && after < inst.size() && inst[after].lane != l) {
        c.segs.push_back(instanceSegment(after));
        c.hasSucc = true;
      }
    }
  }
}

// §8 along lane 0; a parallel's branches start from the state reached before it, and the state
// after it is the one of the last branch that drives the root (else the root stays where it was).
void Blender::layRootMotion() {
  const RootMotion rm = settings_.rootMotion;
  auto endsOf = [&](const BoundClip& clip) {
    RootEnds e;
    e.first = e.last = rootBone_ >= 0 ? bind_[size_t(rootBone_)] : Transform{};
    const int tr = clip.trackOf(rootBone_);
    if (tr >= 0) {
      e.first = clip.firstPose(size_t(tr));
      e.last = clip.lastPose(size_t(tr));
    }
    return e;
  };
  std::vector<RootFrame> holdFrames(timeline_.parallels.size());
  std::vector<char> done(chains_.size(), 0);
  std::function<RootState(uint32_t, RootState)> run = [&](uint32_t l, RootState state) -> RootState {
    Chain& c = chains_[l];
    done[l] = 1;
    const size_t b = c.hasPred ? 1 : 0, e = c.segs.size() - (c.hasSucc ? 1 : 0);
    for (size_t i = b; i < e; ++i) {
      Segment& s = c.segs[i];
      if (s.instance != kNone) {
        frames_[s.instance] = nextRootFrame(endsOf(*s.clip), state, rm);
        continue;
      }
      RootState before = state;
      holdFrames[s.parallel] = nextRootFrame(endsOf(holdClip()), before, rm);  // root stays put
      RootState after = before;
      for (uint32_t bl : timeline_.parallels[s.parallel].lanes) {
        if (bl >= chains_.size()) continue;
        RootState out = run(bl, state);
        if (rootBone_ >= 0 && chains_[bl].mask[size_t(rootBone_)]) after = out;
      }
      state = after;
    }
    return state;
  };
  if (!chains_.empty()) run(0, RootState{});
  for (uint32_t l = 0; l < chains_.size(); ++l)
    if (!done[l]) run(l, RootState{});  // lanes not reached from lane 0 (malformed nesting): own start
  for (Chain& c : chains_)
    for (Segment& s : c.segs) s.root = s.instance != kNone ? frames_[s.instance] : holdFrames[s.parallel];
}

void Blender::buildBoundaries() {
  const auto& inst = timeline_.instances;
  infos_.clear();
  for (Chain& c : chains_) {
    c.bounds.assign(c.segs.size() > 0 ? c.segs.size() - 1 : 0, Boundary{});
    bool hasHold = false;
    for (const Segment& s : c.segs) hasHold |= s.instance == kNone;
    // Mode 3 moves segments; it is applied to chains that are plain sequences (Decision: at the
    // edges of a parallel the branches and their parent cannot all move, so mode 2 is used there).
    const bool insertion = mode_ == BlendMode::Insertion && !hasHold && c.lane == 0;
    const BlendMode mode = mode_ == BlendMode::Insertion && !insertion ? BlendMode::AcrossJoint : mode_;
    auto span = [&](size_t i) {
      return i + 1 < c.segs.size() ? c.segs[i + 1].start - c.segs[i].start : c.segs[i].seconds;
    };
    std::vector<int> infoIndex(c.bounds.size(), -1);
    for (size_t i = 0; i < c.bounds.size(); ++i) {
      Segment& a = c.segs[i];
      Segment& b = c.segs[i + 1];
      Boundary& bd = c.bounds[i];
      Pose A = bind_, B = bind_;
      for (size_t k = 0; k < a.clip->trackCount(); ++k) A[size_t(a.clip->trackBone(k))] = a.clip->lastPose(k);
      for (size_t k = 0; k < b.clip->trackCount(); ++k) B[size_t(b.clip->trackBone(k))] = b.clip->firstPose(k);
      if (rootBone_ >= 0) {  // D7.1: the poses as shown, after root motion
        A[size_t(rootBone_)] = a.root.apply(A[size_t(rootBone_)]);
        B[size_t(rootBone_)] = b.root.apply(B[size_t(rootBone_)]);
      }
      bd.segment = TransitionSegment::between(A, B, pairedBones(*a.clip, *b.clip, settings_.transition.pairOnly));
      bd.soa = soaTransition(bd.segment);
      TransitionInfo info;
      info.from = a.instance;
      info.to = b.instance;
      info.lane = c.lane;
      info.mode = mode;
      info.bones = bd.segment.bones;
      info.autoLength = automaticLength(bd.segment, *a.clip, a.rate, *b.clip, b.rate, settings_.transition);
      // Who decides this boundary (D6.3): the clip before it; after a hold, automatic.
      const Transition* decided = nullptr;
      if (a.instance != kNone && inst[a.instance].hasTransition) decided = &inst[a.instance].transition;
      double requested = info.autoLength.seconds;
      info.origin = TransitionOrigin::Auto;
      if (a.instance != kNone && !inst[a.instance].hasTransition) {
        requested = 0.0;
        info.origin = TransitionOrigin::None;
      } else if (decided && decided->origin != TransitionOrigin::Auto) {
        const double given = decided->givenTicks > 0.0 ? decided->givenTicks * timeline_.tickLength : decided->seconds;
        requested = given;
        info.origin = given > 0.0 ? TransitionOrigin::Given : TransitionOrigin::None;
      }
      bd.weight = settings_.weight;
      if (decided && decided->weightFunction >= 0 && decided->weightFunction <= 3)
        bd.weight = WeightFunction(decided->weightFunction);  // the call's weight="..." (R7.6 extension)
      if (decided && decided->call < settings_.callWeights.size() && settings_.callWeights[decided->call])
        bd.weight = *settings_.callWeights[decided->call];
      info.weight = bd.weight;
      info.requested = requested;
      info.limit = transitionLimit(mode, span(i), span(i + 1));
      double T = settings_.transitions ? requested : 0.0;
      if (T > info.limit) {
        T = info.limit;
        if (info.origin == TransitionOrigin::Given && settings_.transitions) {
          info.origin = TransitionOrigin::Clamped;
          const CallSite* cs = decided->call < timeline_.calls.size() ? &timeline_.calls[decided->call] : nullptr;
          const std::string limitWhy = mode == BlendMode::EndOfFirst    ? "the length of the first segment"
                                       : mode == BlendMode::AcrossJoint ? "the length of the shorter segment"
                                                                        : "half the joined segments";
          diagnostics_.warning(cs ? cs->file : timeline_.program, cs ? cs->line : 0, cs ? cs->column : 0,
                               "transition after '" + (cs ? cs->callee : std::string("?")) + "' (" + fmt(requested) +
                                   " s) is longer than mode " + std::to_string(int(mode)) + " allows (" + fmt(T) +
                                   " s, " + limitWhy + "); shortened",
                               "R7.5");
        }
      }
      bd.seconds = T;
      bd.mode = mode;
      info.seconds = T;
      infoIndex[i] = int(infos_.size());
      if (a.instance != kNone && b.instance != kNone && inst[a.instance].next == b.instance)
        infoOfInstance_[a.instance] = int(infos_.size());
      infos_.push_back(std::move(info));
    }
    if (insertion && !c.segs.empty()) {  // R7.4 mode 3: make room, keep the total (R6.4)
      std::vector<double> L, T;
      for (const Segment& s : c.segs) L.push_back(s.seconds);
      for (const Boundary& bd : c.bounds) T.push_back(bd.seconds);
      const std::vector<double> L2 = insertionLayout(L, T);
      double t = c.segs[0].start;
      for (size_t i = 0; i < c.segs.size(); ++i) {
        Segment& s = c.segs[i];
        s.start = t;
        s.seconds = L2[i];
        s.rate = s.seconds > 0.0 ? double(s.clip->length()) / s.seconds : 0.0;
        starts_[s.instance] = s.start;
        lengths_[s.instance] = s.seconds;
        t += L2[i] + (i < T.size() ? T[i] : 0.0);
      }
    }
    for (size_t i = 0; i < c.bounds.size(); ++i) {
      Boundary& bd = c.bounds[i];
      bd.joint = bd.mode == BlendMode::Insertion ? c.segs[i].start + c.segs[i].seconds : c.segs[i + 1].start;
      bd.begin = bd.joint + windowStartFraction(bd.mode) * bd.seconds;
      bd.end = bd.begin + bd.seconds;
      TransitionInfo& info = infos_[size_t(infoIndex[i])];
      info.joint = bd.joint;
      info.begin = bd.begin;
      info.end = bd.end;
    }
    if (c.hasPred && !c.bounds.empty()) c.activeBegin = std::min(c.activeBegin, c.bounds.front().begin);
    if (c.hasSucc && !c.bounds.empty()) c.activeEnd = std::max(c.activeEnd, c.bounds.back().end);
  }
}

const TransitionInfo* Blender::transitionOf(uint32_t instance) const {
  if (instance >= infoOfInstance_.size() || infoOfInstance_[instance] < 0) return nullptr;
  return &infos_[size_t(infoOfInstance_[instance])];
}

Blender::Step Blender::locate(Chain& c, double t) {
  const size_t n = c.segs.size();  // > 0
  // The segment whose span [start(i), start(i+1)) holds t: the cached one, its neighbours, else search.
  size_t i = std::min(c.cursor, n - 1);
  auto holds = [&](size_t k) { return (k == 0 || c.segs[k].start <= t) && (k + 1 == n || t < c.segs[k + 1].start); };
  if (!holds(i)) {
    if (i + 1 < n && holds(i + 1))
      ++i;
    else {
      auto it =
          std::upper_bound(c.segs.begin(), c.segs.end(), t, [](double v, const Segment& s) { return v < s.start; });
      i = it == c.segs.begin() ? 0 : size_t(it - c.segs.begin()) - 1;
    }
    c.cursor = i;
  }
  Step step;
  step.segment = i;
  size_t k = 0;
  if (i > 0 && c.bounds[i - 1].seconds > 0.0 && t < c.bounds[i - 1].end && t >= c.bounds[i - 1].begin) {
    step.window = &c.bounds[i - 1];
    k = i - 1;
  } else if (i < c.bounds.size() && c.bounds[i].seconds > 0.0 && t >= c.bounds[i].begin && t < c.bounds[i].end) {
    step.window = &c.bounds[i];
    k = i;
  }
  if (!step.window) return step;
  const Boundary& w = *step.window;
  step.weights = blendWeights(w.mode, w.weight, float((t - w.begin) / w.seconds));
  const BlendWeights& bw = step.weights;
  step.segment = bw.base == BlendBase::First ? k : bw.base == BlendBase::Second ? k + 1 : (bw.param < 0.5f ? k : k + 1);
  return step;
}

SoaCursor& Blender::cursorFor(Chain& c, size_t segment) {
  ++c.clock;
  for (Chain::CursorSlot& k : c.cursors)
    if (k.segment == segment) {
      k.used = c.clock;
      return k.cursor;
    }
  Chain::CursorSlot& k = c.cursors[0].used <= c.cursors[1].used ? c.cursors[0] : c.cursors[1];
  k.segment = segment;
  k.used = c.clock;
  k.cursor.bind(c.segs[segment].clip);
  return k.cursor;
}

void Blender::sampleSegment(Chain& c, size_t i, double t, SoaPose& out) {
  Segment& s = c.segs[i];
  double ct = (t - s.start) * s.rate;
  ct = std::clamp(ct, 0.0, double(s.clip->length()));
  if (s.clip->trackCount() == 0)
    std::copy(bindSoa_.begin(), bindSoa_.end(), out.begin());
  else
    s.clip->sample(float(ct), settings_.interpolation, cursorFor(c, i), out);
  if (rootSlot_ >= 0) {
    SoaTransform& g = out[size_t(rootSlot_) / 4];
    g.set(rootSlot_ % 4, s.root.apply(g.get(rootSlot_ % 4)));
  }
}

void Blender::evalChain(Chain& c, double t, SoaPose& out) {
  if (c.segs.empty()) {
    std::copy(bindSoa_.begin(), bindSoa_.end(), out.begin());
    return;
  }
  const Step step = locate(c, t);
  sampleSegment(c, step.segment, t, out);
  if (!step.window) return;
  const SoaTransition& x = step.window->soa;
  blendTransition(out, x.groups.data(), x.lanes.data(), x.from.data(), x.to.data(), x.groups.size(), step.weights.param,
                  step.weights.transition, settings_.interpolation.rotation, frameScratch(out.size()).blend);
}

void Blender::pose(double t, SoaPose& out) {
  t = std::clamp(t, 0.0, duration_);
  out.resize(bindSoa_.size());
  if (chains_.empty()) {
    std::copy(bindSoa_.begin(), bindSoa_.end(), out.begin());
    return;
  }
  evalChain(chains_[0], t, out);
  for (size_t l = 1; l < chains_.size(); ++l) {
    Chain& c = chains_[l];
    if (t < c.activeBegin || t > c.activeEnd || c.segs.empty()) continue;
    SoaPose& branch = frameScratch(out.size()).branch;
    evalChain(c, t, branch);
    const float w = float(std::clamp(c.weight, 0.0, 1.0));  // §9 overlap rule, as applyBranch()
    for (size_t g = 0; g < out.size(); ++g) {
      if (c.weight < 0.0)
        copyLanes(out[g], branch[g], c.laneMask[g]);
      else
        blendGroup(out[g], branch[g], w, c.laneMask[g], settings_.interpolation.rotation);
    }
  }
}

void Blender::pose(double t, Transform* out) {
  SoaPose& local = frameScratch(bindSoa_.size()).local;
  pose(t, local);
  layout_.fromSoa(local, out);
}

void Blender::modelPose(double t, SoaPose& out) {
  SoaPose& local = frameScratch(bindSoa_.size()).local;
  pose(t, local);
  out.resize(local.size());
  layout_.localToModel(local, out);
}

void Blender::modelPose(double t, Transform* out) {
  SoaPose& model = frameScratch(bindSoa_.size()).model;
  modelPose(t, model);
  layout_.fromSoa(model, out);
}

void Blender::referenceSampleSegment(Segment& s, double t, Transform* out) {
  double ct = (t - s.start) * s.rate;
  ct = std::clamp(ct, 0.0, double(s.clip->length()));
  s.clip->referenceSample(float(ct), settings_.interpolation, s.cursor, out);
  if (rootBone_ >= 0) out[rootBone_] = s.root.apply(out[rootBone_]);
}

void Blender::referenceEvalChain(Chain& c, double t, Transform* out) {
  if (c.segs.empty()) return;
  const Step step = locate(c, t);
  referenceSampleSegment(c.segs[step.segment], t, out);
  if (!step.window) return;
  Transform* tr = scratchTransition_.data();
  step.window->segment.sample(step.weights.param, settings_.interpolation.rotation, tr);
  for (int b : step.window->segment.bones)
    blendInto(out[b], tr[b], step.weights.transition, settings_.interpolation.rotation);
}

void Blender::referencePose(double t, Transform* out) {
  t = std::clamp(t, 0.0, duration_);
  std::copy(bind_.begin(), bind_.end(), out);
  if (chains_.empty()) return;
  referenceEvalChain(chains_[0], t, out);
  for (size_t l = 1; l < chains_.size(); ++l) {
    Chain& c = chains_[l];
    if (t < c.activeBegin || t > c.activeEnd || c.segs.empty()) continue;
    std::copy(bind_.begin(), bind_.end(), scratchBranch_.begin());
    referenceEvalChain(c, t, scratchBranch_.data());
    applyBranch(out, scratchBranch_.data(), c.mask, c.weight, settings_.interpolation.rotation);
  }
}

void Blender::referenceModelPose(double t, Transform* out) {
  referencePose(t, scratchModelLocal_.data());
  layout_.localToModel(scratchModelLocal_.data(), out);
}

void Blender::clipPose(uint32_t clipRef, double clipTime, Transform* out) {
  std::copy(bind_.begin(), bind_.end(), out);
  if (clipRef >= clips_.size()) return;
  const BoundClip& c = *clips_[clipRef];
  SoaCursor cursor;  // single-clip preview: not the hot path
  SoaPose& pose = frameScratch(bindSoa_.size()).branch;
  c.sample(float(std::clamp(clipTime, 0.0, double(c.length()))), settings_.interpolation, cursor, pose);
  layout_.fromSoa(pose, out);
}

void Blender::annotate(Timeline& tl) const {
  for (size_t i = 0; i < tl.instances.size() && i < infoOfInstance_.size(); ++i) {
    ClipInstance& in = tl.instances[i];
    if (mode_ == BlendMode::Insertion) {
      in.start = starts_[i];
      in.seconds = lengths_[i];
      in.ticks = in.seconds / tl.tickLength;
      in.rate = in.seconds > 0.0 ? tl.clips[in.clip].length / in.seconds : 0.0;
    }
    if (!in.hasTransition || infoOfInstance_[i] < 0) continue;
    const TransitionInfo& info = infos_[size_t(infoOfInstance_[i])];
    Transition& tr = in.transition;
    if (tr.origin == TransitionOrigin::Auto) {
      tr.known = true;
      tr.seconds = info.seconds;
      tr.ticks = info.seconds / tl.tickLength;
    } else if (info.origin == TransitionOrigin::Clamped) {
      if (tr.givenTicks <= 0.0) tr.givenTicks = tr.ticks;
      tr.origin = TransitionOrigin::Clamped;
      tr.known = true;
      tr.seconds = info.seconds;
      tr.ticks = info.seconds / tl.tickLength;
    }
  }
}

Diagnostics fillTransitionLengths(Timeline& tl, const Skeleton* model, BlendSettings settings) {
  if (tl.instances.empty()) return {};
  const Skeleton* s = model;
  if (!s) {
    for (const ClipFile& f : tl.files)
      if (f.data && !f.data->skeleton.bones.empty()) {
        s = &f.data->skeleton;
        break;
      }
  }
  if (!s) return {};
  const Blender b(tl, *s, std::move(settings));
  b.annotate(tl);
  return b.diagnostics();
}

}  // namespace hanim::pha
