#include "pha/analyze.h"

#include "core/quaternion.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hanim::pha {

namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;

// Rotation vector (axis * angle, radians) of b * a^-1: the turn from a to b, short way.
glm::dvec3 turnVector(const glm::quat& a, const glm::quat& b) {
  glm::dquat d = glm::dquat(b) * glm::conjugate(glm::dquat(a));
  if (d.w < 0.0) d = -d;
  const double s = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (s < 1e-12) return glm::dvec3(0.0);
  const double angle = 2.0 * std::atan2(s, d.w);
  return glm::dvec3(d.x, d.y, d.z) * (angle / s);
}

// Largest |w(k+1) - w(k)| (deg/s) per bone over frames t0, t0 + dt, ..., t1 (inclusive).
std::vector<double> velocityJumps(Blender& p, double t0, double t1, double dt, const std::vector<int>& bones) {
  const int frames = std::max(3, int(std::ceil((t1 - t0) / dt - 1e-9)) + 1);
  std::vector<double> jump(bones.size(), 0.0);
  std::vector<glm::dvec3> prevW(bones.size());
  Pose a, b;
  p.pose(t0, a);
  for (int k = 1; k < frames; ++k) {
    p.pose(t0 + k * dt, b);
    for (size_t i = 0; i < bones.size(); ++i) {
      const size_t bi = size_t(bones[i]);
      const glm::dvec3 w = turnVector(a[bi].rotation, b[bi].rotation) * (kDeg / dt);
      if (k > 1) jump[i] = std::max(jump[i], glm::length(w - prevW[i]));
      prevW[i] = w;
    }
    std::swap(a, b);
  }
  return jump;
}

std::string clipName(const Timeline& tl, uint32_t instance) {
  return instance < tl.instances.size() ? tl.clips[tl.instances[instance].clip].name : std::string();
}
}  // namespace

ProgramAnalysis analyzeProgram(const Timeline& tl, const Skeleton& skeleton, const BlendSettings& settings,
                               double fps) {
  if (!(fps > 0.0)) fps = 120.0;
  const double dt = 1.0 / fps;
  Blender blended(tl, skeleton, settings);
  BlendSettings off = settings;
  off.transitions = false;
  Blender hard(tl, skeleton, off);
  ProgramAnalysis r;
  r.seconds = blended.duration();
  r.fps = fps;
  for (const TransitionInfo& info : blended.transitions()) {
    TransitionAnalysis ta;
    ta.number = int(r.transitions.size() + 1);
    ta.info = info;
    ta.fromClip = clipName(tl, info.from);
    ta.toClip = clipName(tl, info.to);
    ta.gapMeanDeg = info.autoLength.meanGap * kDeg;
    ta.gapMaxDeg = info.autoLength.maxGap * kDeg;
    // The window, widened by two frames each side so the velocity on both sides is compared; a
    // zero-length transition is looked at around its joint.
    const double t0 = std::max(0.0, (info.seconds > 0.0 ? info.begin : info.joint) - 2.0 * dt);
    const double t1 = std::min(r.seconds, (info.seconds > 0.0 ? info.end : info.joint) + 2.0 * dt);
    const std::vector<double> with = velocityJumps(blended, t0, t1, dt, info.bones);
    const std::vector<double> without = velocityJumps(hard, t0, t1, dt, info.bones);
    // Per-bone gaps, recomputed from the clips' end poses the blender used.
    for (size_t i = 0; i < info.bones.size(); ++i) {
      JointTransitionFigures j;
      j.bone = info.bones[i];
      j.joint = skeleton.bones[size_t(j.bone)].name;
      j.jumpWith = with[i];
      j.jumpWithout = without[i];
      ta.joints.push_back(j);
      if (j.jumpWith >= ta.jumpWith) {
        ta.jumpWith = j.jumpWith;
        ta.jumpJoint = j.joint;
      }
      ta.jumpWithout = std::max(ta.jumpWithout, j.jumpWithout);
    }
    r.transitions.push_back(std::move(ta));
  }
  // Per-joint pose gaps, measured independently of R7.3's bookkeeping: the turn the unblended
  // blender makes at the joint (just before it vs at it; the clips hold their end poses, D7.4).
  for (TransitionAnalysis& ta : r.transitions) {
    Pose a, b;
    hard.pose(std::max(0.0, ta.info.joint - 1e-7), a);
    hard.pose(ta.info.joint, b);
    double best = -1.0;
    for (JointTransitionFigures& j : ta.joints) {
      j.gapDeg = angleBetween(a[size_t(j.bone)].rotation, b[size_t(j.bone)].rotation) * kDeg;
      if (j.gapDeg > best) {
        best = j.gapDeg;
        ta.gapJoint = j.joint;
      }
    }
  }
  // Whole program: speeds, frame turns, root path.
  const int frames = int(std::floor(r.seconds * fps + 1e-9)) + 1;
  Pose a, b;
  std::vector<Transform> ma(skeleton.bones.size()), mb(skeleton.bones.size());
  blended.pose(0.0, a);
  blended.layout().localToModel(a.data(), ma.data());
  const int root = blended.rootBone();
  for (int k = 1; k < frames + 1; ++k) {
    const double t = std::min(r.seconds, k * dt);
    blended.pose(t, b);
    blended.layout().localToModel(b.data(), mb.data());
    const double step = t - (k - 1) * dt;
    for (size_t i = 0; i < skeleton.bones.size(); ++i) {
      const double turn = angleBetween(a[i].rotation, b[i].rotation) * kDeg;
      r.maxFrameTurnDeg = std::max(r.maxFrameTurnDeg, turn);
      if (step > 1e-9 && turn / step > r.maxAngularSpeed) {
        r.maxAngularSpeed = turn / step;
        r.maxSpeedJoint = skeleton.bones[i].name;
        r.maxSpeedTime = t;
      }
    }
    if (root >= 0)
      r.rootPathLength += glm::length(glm::dvec3(mb[size_t(root)].translation - ma[size_t(root)].translation));
    std::swap(a, b);
    std::swap(ma, mb);
    if (t >= r.seconds) break;
  }
  return r;
}

void trimAnalysis(ProgramAnalysis& a, double from, double to) {
  if (!(to > from)) return;
  if (!a.trimmed) a.allTransitions = a.transitions.size();
  a.trimmed = true;
  a.from = from;
  a.to = to;
  std::vector<TransitionAnalysis> kept;
  for (TransitionAnalysis& t : a.transitions) {
    const bool inside =
        t.info.seconds > 0.0 ? t.info.end >= from && t.info.begin <= to : t.info.joint >= from && t.info.joint <= to;
    if (inside) kept.push_back(std::move(t));
  }
  a.transitions = std::move(kept);
}

std::string analysisJson(const ProgramAnalysis& a, const Timeline& tl) {
  using nlohmann::ordered_json;
  auto round = [](double v) { return std::round(v * 1e6) / 1e6; };
  ordered_json j;
  j["program"] = tl.program;
  j["procedure"] = tl.procedure;
  j["seconds"] = round(a.seconds);
  j["fps"] = a.fps;
  j["maxAngularSpeed"] = {
      {"degPerSecond", round(a.maxAngularSpeed)}, {"joint", a.maxSpeedJoint}, {"time", round(a.maxSpeedTime)}};
  j["maxFrameTurnDeg"] = round(a.maxFrameTurnDeg);
  j["rootPathLength"] = round(a.rootPathLength);
  if (a.trimmed) j["range"] = {{"from", round(a.from)}, {"to", round(a.to)}, {"transitions", a.allTransitions}};
  ordered_json ts = ordered_json::array();
  for (const TransitionAnalysis& t : a.transitions) {
    ordered_json o;
    o["number"] = t.number;
    o["from"] = t.fromClip;
    o["to"] = t.toClip;
    o["lane"] = t.info.lane;
    o["mode"] = int(t.info.mode);
    o["weight"] = weightFunctionName(t.info.weight);
    o["joint"] = round(t.info.joint);
    o["start"] = round(t.info.begin);
    o["seconds"] = round(t.info.seconds);
    o["origin"] = originName(t.info.origin);
    o["requested"] = round(t.info.requested);
    o["poseGap"] = {{"meanDeg", round(t.gapMeanDeg)}, {"maxDeg", round(t.gapMaxDeg)}, {"joint", t.gapJoint}};
    o["velocityJump"] = {
        {"withBlending", round(t.jumpWith)}, {"withoutBlending", round(t.jumpWithout)}, {"joint", t.jumpJoint}};
    ordered_json js = ordered_json::array();
    for (const JointTransitionFigures& f : t.joints)
      js.push_back({{"joint", f.joint},
                    {"gapDeg", round(f.gapDeg)},
                    {"jumpWith", round(f.jumpWith)},
                    {"jumpWithout", round(f.jumpWithout)}});
    o["joints"] = js;
    ts.push_back(o);
  }
  j["transitions"] = ts;
  return j.dump(2) + "\n";
}

std::string analysisTable(const ProgramAnalysis& a) {
  std::string s;
  char line[512];
  std::snprintf(line, sizeof line,
                "%.3f s sampled at %g fps; max angular speed %.1f deg/s (%s at %.3f s); root path %.3f m\n", a.seconds,
                a.fps, a.maxAngularSpeed, a.maxSpeedJoint.c_str(), a.maxSpeedTime, a.rootPathLength);
  s += line;
  if (a.trimmed) {
    std::snprintf(line, sizeof line, "transitions in [%.3f, %.3f] s: %zu of %zu\n", a.from, a.to, a.transitions.size(),
                  a.allTransitions);
    s += line;
  }
  s += "     #     joint   length  origin    gap mean/max deg   vel. jump with/without deg/s   from -> to\n";
  for (const TransitionAnalysis& t : a.transitions) {
    std::snprintf(line, sizeof line, "%6d %9.3f %8.3f  %-8s %7.1f %7.1f      %9.1f %9.1f             %s -> %s%s\n",
                  t.number, t.info.joint, t.info.seconds, originName(t.info.origin), t.gapMeanDeg, t.gapMaxDeg,
                  t.jumpWith, t.jumpWithout, t.fromClip.empty() ? "(parallel)" : t.fromClip.c_str(),
                  t.toClip.empty() ? "(parallel)" : t.toClip.c_str(), t.info.lane ? " [branch]" : "");
    s += line;
  }
  return s;
}

}  // namespace hanim::pha
