// TimeSensor -> interpolator -> joint clips (through ROUTEs and IS/connect), and HAnimMotion clips.
#include "converters/x3d/animation.h"

#include "converters/x3d/time_warp.h"

#include "core/hanim_tables.h"
#include "core/quaternion.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

namespace hanim::x3d {

namespace {

/// `set_rotation`, `rotation_changed` and `rotation` are one inputOutput field (X3D 19775-1 4.4.2.2).
std::string baseField(std::string f) {
  if (f.rfind("set_", 0) == 0) f = f.substr(4);
  if (f.size() > 8 && f.compare(f.size() - 8, 8, "_changed") == 0) f = f.substr(0, f.size() - 8);
  return f;
}

struct Endpoint {
  const Node* node;
  std::string field;
  bool operator<(const Endpoint& o) const { return node != o.node ? node < o.node : field < o.field; }
};

/// The event graph: ROUTEs plus IS/connect links between ProtoBody nodes and their instance.
class EventGraph {
 public:
  explicit EventGraph(const Scene& scene) {
    for (const Route& r : scene.routes)
      if (r.from && r.to) add({r.from->resolved(), baseField(r.fromField)}, {r.to->resolved(), baseField(r.toField)});
    for (const Node* n : scene.allNodes())
      for (const IsConnect& c : n->connects) {
        // Events flow out of the body through outputs and in through inputs; the access type is not
        // needed to follow them, both directions are linked.
        Endpoint body{n, baseField(c.nodeField)}, inst{c.instance, baseField(c.protoField)};
        add(body, inst);
        add(inst, body);
      }
  }
  const std::vector<Endpoint>& next(const Endpoint& e) const {
    static const std::vector<Endpoint> none;
    auto it = edges_.find(e);
    return it == edges_.end() ? none : it->second;
  }
  /// Every endpoint of `n` that events leave from.
  std::vector<Endpoint> outputsOf(const Node* n) const {
    std::vector<Endpoint> out;
    for (auto it = edges_.lower_bound(Endpoint{n, std::string()}); it != edges_.end() && it->first.node == n; ++it)
      out.push_back(it->first);
    return out;
  }

 private:
  std::map<Endpoint, std::vector<Endpoint>> edges_;
  void add(const Endpoint& a, const Endpoint& b) { edges_[a].push_back(b); }
};

bool isInterpolator(const Node& n) { return n.type == "OrientationInterpolator" || n.type == "PositionInterpolator"; }

void warnAt(Diagnostics& d, const Node& n, const std::string& msg, const std::string& rule) {
  d.warning(n.place.file, n.place.line, n.place.column, msg, rule).node = n.def;
}

std::string label(const Node& n) { return n.type + (n.def.empty() ? "" : " '" + n.def + "'"); }

/// Key times (fractions) of an interpolator, checked: non-decreasing, within [0, 1].
std::vector<double> interpolatorKeys(const Node& interp, size_t& valueCount, size_t keyValueCount, Diagnostics& d) {
  std::vector<double> keys;
  if (const Field* f = interp.field("key")) keys = parseMFFloat(*f);
  if (keys.size() != keyValueCount) {
    warnAt(d, interp,
           label(interp) + ": " + std::to_string(keys.size()) + " keys but " + std::to_string(keyValueCount) +
               " keyValues; the extra entries are ignored",
           "x3d.interpolator");
  }
  valueCount = std::min(keys.size(), keyValueCount);
  keys.resize(valueCount);
  bool clamped = false;
  for (size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] < 0.0 || keys[i] > 1.0) clamped = true;
    keys[i] = std::clamp(keys[i], 0.0, 1.0);
    if (i > 0 && keys[i] < keys[i - 1]) {
      warnAt(
          d, interp,
          label(interp) + ": keys decrease at index " + std::to_string(i) + "; the key is moved up to its predecessor",
          "x3d.interpolator");
      keys[i] = keys[i - 1];
    }
  }
  if (clamped) warnAt(d, interp, label(interp) + ": keys outside [0, 1] are clamped", "x3d.interpolator");
  return keys;
}

struct Channel {
  std::vector<double> times;
  std::vector<glm::dquat> rotations;
  std::vector<glm::dvec3> vectors;
};

Channel readInterpolator(const Node& interp, double cycle, Diagnostics& d) {
  Channel c;
  const Field* kv = interp.field("keyValue");
  if (interp.type == "OrientationInterpolator") {
    std::vector<glm::dvec4> values = kv ? parseMFRotation(*kv) : std::vector<glm::dvec4>{};
    size_t n = 0;
    std::vector<double> keys = interpolatorKeys(interp, n, values.size(), d);
    bool badAxis = false;
    for (size_t i = 0; i < n; ++i) {
      // Checked here rather than by catching quatFromAxisAngle's exception: GCC 12 -O2 was seen to
      // keep the previous iteration's value in `q` on the throwing path.
      const glm::dvec3 axis(values[i]);
      const bool zeroAxis = glm::length(axis) < 1e-12;
      if (zeroAxis && std::abs(values[i].w) >= 1e-12) badAxis = true;
      glm::dquat q = zeroAxis ? glm::dquat(1, 0, 0, 0) : quatFromAxisAngle(axis, values[i].w);
      if (!c.rotations.empty()) q = glm::dot(c.rotations.back(), q) < 0 ? -q : q;  // continuity (R7.8)
      c.rotations.push_back(q);
      c.times.push_back(keys[i] * cycle);
    }
    if (badAxis)
      warnAt(d, interp, label(interp) + ": a keyValue has a zero axis and a non-zero angle; taken as no rotation",
             "x3d.rotation");
  } else {
    std::vector<glm::dvec3> values = kv ? parseMFVec3f(*kv) : std::vector<glm::dvec3>{};
    size_t n = 0;
    std::vector<double> keys = interpolatorKeys(interp, n, values.size(), d);
    for (size_t i = 0; i < n; ++i) {
      c.vectors.push_back(values[i]);
      c.times.push_back(keys[i] * cycle);
    }
  }
  return c;
}

double cycleIntervalOf(const Node& ts, Diagnostics& d) {
  double cycle = 1.0;
  if (const Field* f = ts.field("cycleInterval")) cycle = parseSFFloat(*f);
  if (!(cycle > 0.0)) {
    warnAt(d, ts, label(ts) + ": cycleInterval " + std::to_string(cycle) + " is not positive; 1 s is used",
           "x3d.timesensor");
    cycle = 1.0;
  }
  return cycle;
}

/// Where a humanoid's joints (or the humanoid itself) sit: (humanoid, joint; -1 = the humanoid).
struct Target {
  int humanoid, joint;
};

/// The joint fields events leaving `n` reach through the graph (through interpolators and
/// anything else), as "the rotation of joint 'l_hip'" phrases, sorted and unique.
std::vector<std::string> jointFieldsReached(const EventGraph& graph, const Node* n,
                                            const std::vector<Humanoid>& humanoids,
                                            const std::map<const Node*, Target>& targetOf) {
  std::set<std::string> found;
  std::set<Endpoint> seen;
  std::deque<Endpoint> queue;
  for (const Endpoint& e : graph.outputsOf(n)) queue.push_back(e);
  while (!queue.empty()) {
    const Endpoint at = queue.front();
    queue.pop_front();
    if (!seen.insert(at).second) continue;
    for (const Endpoint& e : graph.next(at)) {
      auto t = targetOf.find(e.node);
      if (t != targetOf.end() && (e.field == "rotation" || e.field == "translation" || e.field == "scale")) {
        const Humanoid& h = humanoids[size_t(t->second.humanoid)];
        found.insert("the " + e.field + " of " +
                     (t->second.joint < 0 ? "humanoid '" + h.name + "'"
                                          : "joint '" + h.joints[size_t(t->second.joint)].name + "'"));
        continue;
      }
      // an interpolator passes its input on as its value
      if (e.field == "fraction" && isInterpolatorNode(*e.node))
        queue.push_back({e.node, e.node->type == "EaseInEaseOut" ? "modifiedFraction" : "value"});
      else
        queue.push_back(e);
    }
  }
  return {found.begin(), found.end()};
}

/// The way a TimeSensor's fraction reaches a joint field: through these ScalarInterpolators (time
/// warps, in order), then `interp` (an Orientation- or PositionInterpolator).
struct EventPath {
  std::vector<const Node*> warps;
  const Node* interp = nullptr;
  bool operator<(const EventPath& o) const { return interp != o.interp ? interp < o.interp : warps < o.warps; }
  bool operator!=(const EventPath& o) const { return interp != o.interp || warps != o.warps; }
};

/// Interpolators read once (with their diagnostics once), as fractions (times = keys).
struct Readers {
  std::map<const Node*, Channel> values;
  std::map<const Node*, ScalarCurve> warps;

  const Channel& value(const Node& interp, Diagnostics& d) {
    auto it = values.find(&interp);
    if (it == values.end()) {
      it = values.emplace(&interp, readInterpolator(interp, 1.0, d)).first;
      if (it->second.times.empty()) warnAt(d, interp, label(interp) + " has no keys; ignored", "x3d.interpolator");
    }
    return it->second;
  }
  const ScalarCurve& warp(const Node& s, Diagnostics& d) {
    auto it = warps.find(&s);
    if (it == warps.end()) {
      ScalarCurve c;
      std::vector<double> values;
      if (const Field* f = s.field("keyValue")) values = parseMFFloat(*f);
      size_t n = 0;
      c.keys = interpolatorKeys(s, n, values.size(), d);
      c.values.assign(values.begin(), values.begin() + long(n));
      if (c.keys.empty())
        warnAt(d, s, label(s) + " has no keys; the fraction passes through it unchanged", "x3d.interpolator");
      it = warps.emplace(&s, std::move(c)).first;
    }
    return it->second;
  }
};

/// The channel a path gives, in seconds of a clip of `length`: the interpolator's keys, or with
/// time warps the composed function sampled at every point where a stage crosses a key
/// (time_warp.h), exact under linear interpolation of the channel.
Channel channelOf(const EventPath& path, double length, Readers& r, Diagnostics& d) {
  const Channel& values = r.value(*path.interp, d);
  Channel c;
  if (values.times.empty()) return c;
  if (path.warps.empty()) {
    c = values;
    for (double& t : c.times) t *= length;
    return c;
  }
  std::vector<ScalarCurve> warps;
  for (const Node* w : path.warps)
    if (!r.warp(*w, d).keys.empty()) warps.push_back(r.warp(*w, d));
  const bool rotation = path.interp->type == "OrientationInterpolator";
  for (const WarpPoint& p : warpPoints(warps, values.times)) {
    c.times.push_back(p.x * length);
    if (rotation) {
      glm::dquat q = interpolate(values.times, values.rotations, p.u, p.late,
                                 [](const glm::dquat& a, const glm::dquat& b, double t) { return slerp(a, b, t); });
      if (!c.rotations.empty() && glm::dot(c.rotations.back(), q) < 0) q = -q;  // continuity (R7.8)
      c.rotations.push_back(q);
    } else {
      c.vectors.push_back(
          interpolate(values.times, values.vectors, p.u, p.late,
                      [](const glm::dvec3& a, const glm::dvec3& b, double t) { return a + (b - a) * t; }));
    }
  }
  return c;
}

// ---- HAnimMotion ------------------------------------------------------------------------------

std::vector<std::string> splitWords(const std::string& s) {
  std::vector<std::string> out;
  std::string w;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',' || c == '"') {
      if (!w.empty()) out.push_back(w), w.clear();
    } else {
      w += c;
    }
  }
  if (!w.empty()) out.push_back(w);
  return out;
}

/// Joint lookup by name: exact, else through the 1.x alias tables on both sides (the motion may
/// say HumanoidRoot where the skeleton says humanoid_root, or the other way round).
int jointByName(const Humanoid& h, const std::string& name) {
  for (size_t i = 0; i < h.joints.size(); ++i)
    if (h.joints[i].name == name) return int(i);
  auto want = standardJointName(name);
  if (!want) return -1;
  for (size_t i = 0; i < h.joints.size(); ++i)
    if (standardJointName(h.joints[i].name) == want) return int(i);
  return -1;
}

void readMotion(const Node& m, const Humanoid& h, std::vector<X3dClip>& out, Diagnostics& d) {
  X3dClip clip;
  clip.node = &m;
  clip.source = "HAnimMotion";
  clip.place = m.place;
  const Field* nameField = m.field("name");
  clip.name = nameField && !nameField->value.empty() ? nameField->value : m.def;
  std::vector<std::string> joints = splitWords(m.field("joints") ? m.field("joints")->value : "");
  std::vector<std::string> chanWords = splitWords(m.field("channels") ? m.field("channels")->value : "");
  std::vector<double> values = m.field("values") ? parseMFFloat(*m.field("values")) : std::vector<double>{};
  double frameDuration = 0.1;
  if (const Field* f = m.field("frameDuration")) frameDuration = parseSFFloat(*f);
  if (!(frameDuration > 0)) {
    warnAt(d, m, "HAnimMotion: frameDuration is not positive; 0.1 s is used", "hanim.motion");
    frameDuration = 0.1;
  }
  if (const Field* f = m.field("enabled"))
    if (!parseSFBool(*f))
      d.note(m.place.file, m.place.line, m.place.column,
             "HAnimMotion '" + clip.name + "' has enabled='false'; converted anyway as a clip", "hanim.motion");
  // channels: per group a count, then that many channel names.
  std::vector<std::vector<std::string>> groups;
  for (size_t i = 0; i < chanWords.size();) {
    char* end = nullptr;
    long n = std::strtol(chanWords[i].c_str(), &end, 10);
    if (*end != '\0' || n < 0 || size_t(n) > chanWords.size() - i - 1) {
      warnAt(d, m,
             "HAnimMotion: malformed channels list near word " + std::to_string(i + 1) + " ('" + chanWords[i] + "')",
             "hanim.motion");
      return;
    }
    groups.emplace_back(chanWords.begin() + long(i) + 1, chanWords.begin() + long(i) + 1 + n);
    i += size_t(n) + 1;
  }
  if (groups.size() != joints.size()) {
    warnAt(d, m,
           "HAnimMotion: " + std::to_string(joints.size()) + " joints but " + std::to_string(groups.size()) +
               " channel groups; the shorter count is used",
           "hanim.motion");
  }
  size_t perFrame = 0;
  for (auto& g : groups) perFrame += g.size();
  if (perFrame == 0) return warnAt(d, m, "HAnimMotion: no channels", "hanim.motion");
  const size_t frames = values.size() / perFrame;
  if (values.size() % perFrame != 0)
    warnAt(d, m,
           "HAnimMotion: " + std::to_string(values.size()) + " values is not a multiple of " +
               std::to_string(perFrame) + " channels; the partial last frame is ignored",
           "hanim.motion");
  if (frames == 0) return warnAt(d, m, "HAnimMotion: no complete frame of values", "hanim.motion");
  clip.length = frames > 1 ? double(frames - 1) * frameDuration : frameDuration;
  const double degree = M_PI / 180.0;
  size_t offset = 0;
  std::set<std::string> unknown;
  for (size_t g = 0; g < groups.size(); ++g) {
    const std::vector<std::string>& ch = groups[g];
    const size_t groupOffset = offset;
    offset += ch.size();
    if (g >= joints.size() || joints[g] == "IGNORED") continue;
    const int j = jointByName(h, joints[g]);
    if (j < 0) {
      unknown.insert(joints[g]);
      continue;
    }
    FieldTrack t;
    t.joint = j;
    bool hasRot = false, hasPos = false, hasScale = false;
    for (const std::string& c : ch) {
      hasRot |= c.find("rotation") != std::string::npos;
      hasPos |= c.find("position") != std::string::npos;
      hasScale |= c.find("scale") != std::string::npos;
    }
    for (size_t f = 0; f < frames; ++f) {
      const double* v = &values[f * perFrame + groupOffset];
      glm::dquat q(1, 0, 0, 0);
      glm::dvec3 pos = h.joints[size_t(j)].pose.translation, scale = h.joints[size_t(j)].pose.scale;
      for (size_t k = 0; k < ch.size(); ++k) {
        const std::string& c = ch[k];
        const int axis = c.empty()                    ? -1
                         : c[0] == 'X' || c[0] == 'x' ? 0
                         : c[0] == 'Y' || c[0] == 'y' ? 1
                         : c[0] == 'Z' || c[0] == 'z' ? 2
                                                      : -1;
        if (axis < 0) continue;
        if (c.find("rotation") != std::string::npos) {
          glm::dvec3 a(0.0);
          a[axis] = 1.0;
          q = q * glm::angleAxis(v[k] * degree, a);  // listed order, intrinsic (BVH)
        } else if (c.find("position") != std::string::npos) {
          pos[axis] = v[k];
        } else if (c.find("scale") != std::string::npos) {
          scale[axis] = v[k];
        }
      }
      const double time = double(f) * frameDuration;
      if (hasRot) {
        if (!t.rotations.empty() && glm::dot(t.rotations.back(), q) < 0) q = -q;
        t.rotationTimes.push_back(time);
        t.rotations.push_back(q);
      }
      if (hasPos) t.translationTimes.push_back(time), t.translations.push_back(pos);
      if (hasScale) t.scaleTimes.push_back(time), t.scales.push_back(scale);
    }
    // Two groups for one joint: the later wins.
    auto it = std::find_if(clip.tracks.begin(), clip.tracks.end(), [&](const FieldTrack& x) { return x.joint == j; });
    if (it != clip.tracks.end())
      *it = t;
    else
      clip.tracks.push_back(t);
  }
  for (const std::string& u : unknown)
    warnAt(d, m, "HAnimMotion '" + clip.name + "': joint '" + u + "' is not in the humanoid; its channels are ignored",
           "hanim.motion");
  if (!clip.tracks.empty()) out.push_back(std::move(clip));
}

}  // namespace

bool isInterpolatorNode(const Node& n) {
  return (n.type.size() > 12 && n.type.compare(n.type.size() - 12, 12, "Interpolator") == 0) ||
         n.type == "EaseInEaseOut";
}

std::vector<std::vector<X3dClip>> findClips(const Scene& scene, const std::vector<Humanoid>& humanoids,
                                            Diagnostics& d) {
  std::vector<std::vector<X3dClip>> clips(humanoids.size());
  EventGraph graph(scene);
  std::map<const Node*, Target> targetOf;
  std::vector<std::set<const Node*>> motions(humanoids.size());
  for (size_t hi = 0; hi < humanoids.size(); ++hi) {
    const Humanoid& h = humanoids[hi];
    for (size_t i = 0; i < h.joints.size(); ++i) targetOf.emplace(h.joints[i].node, Target{int(hi), int(i)});
    targetOf.emplace(h.node, Target{int(hi), -1});
    motions[hi].insert(h.motions.begin(), h.motions.end());
  }

  Readers readers;                  // each interpolator read once, whatever it drives
  std::set<const Node*> reached;    // nodes a TimeSensor's events reach
  std::set<const Node*> accounted;  // in a clip's sources, or named in a diagnostic here
  std::set<const Node*> keyless;    // TimeSensors whose joint interpolators have no keys
  const auto joinList = [](const std::vector<std::string>& v) {
    std::string list;
    for (size_t i = 0; i < v.size(); ++i) list += (i ? ", " : "") + v[i];
    return list;
  };
  // Clips in document order of their TimeSensor / HAnimMotion.
  for (const Node* n : scene.allNodes()) {
    if (n->use) continue;
    if (isMotionNode(*n)) {
      for (size_t hi = 0; hi < humanoids.size(); ++hi)
        if (motions[hi].count(n) || motions[hi].empty()) readMotion(*n, humanoids[hi], clips[hi], d);
      continue;
    }
    const bool sensor = n->type.size() > 6 && n->type.compare(n->type.size() - 6, 6, "Sensor") == 0;
    if (n->type == "Script" || (sensor && n->type != "TimeSensor")) {
      // Not run: say so, and what it would have animated.
      const std::string what = n->type == "Script" ? "scripts are not run" : "interactive sensors are not run";
      const std::vector<std::string> lost = jointFieldsReached(graph, n, humanoids, targetOf);
      if (lost.empty())
        d.note(n->place.file, n->place.line, n->place.column, label(*n) + " ignored (" + what + ")", "x3d.ignored");
      else
        warnAt(d, *n,
               label(*n) + " ignored (" + what + "); it drives " + joinList(lost) +
                   " through ROUTEs, so that animation is not converted",
               "x3d.lost");
      continue;
    }
    if (n->type != "TimeSensor") continue;
    // Follow fraction_changed through the graph: state = (endpoint, the ScalarInterpolators the
    // fraction went through, the interpolator whose value travels).
    struct State {
      Endpoint at;
      EventPath path;
    };
    std::deque<State> queue{{{n, "fraction"}, {}}};
    std::set<std::pair<Endpoint, EventPath>> seen;
    std::map<std::tuple<int, int, std::string>, EventPath> targets;  // (humanoid, joint, field) -> path
    std::vector<const Node*> otherStages;                            // interpolators of types clips are not made of
    while (!queue.empty()) {
      State s = queue.front();
      queue.pop_front();
      if (!seen.insert({s.at, s.path}).second) continue;
      reached.insert(s.at.node);
      for (const Endpoint& e : graph.next(s.at)) {
        if (e.field == "fraction" && !s.path.interp && e.node->type == "ScalarInterpolator") {
          // a time warp; an event loop through one warp twice is cut, as browsers cut it
          if (std::count(s.path.warps.begin(), s.path.warps.end(), e.node) || s.path.warps.size() >= 16) continue;
          EventPath p = s.path;
          p.warps.push_back(e.node);
          queue.push_back({{e.node, "value"}, p});
          continue;
        }
        if (e.field == "fraction" && !s.path.interp && isInterpolator(*e.node)) {
          EventPath p = s.path;
          p.interp = e.node;
          queue.push_back({{e.node, "value"}, p});
          continue;
        }
        if (e.field == "fraction" && isInterpolatorNode(*e.node)) {
          reached.insert(e.node);
          if (std::find(otherStages.begin(), otherStages.end(), e.node) == otherStages.end())
            otherStages.push_back(e.node);
          continue;
        }
        auto j = targetOf.find(e.node);
        if (j != targetOf.end() && s.path.interp &&
            (e.field == "rotation" || e.field == "translation" || e.field == "scale")) {
          const Node* interp = s.path.interp;
          const bool isRot = interp->type == "OrientationInterpolator";
          if (isRot != (e.field == "rotation")) {
            warnAt(d, *interp, label(*interp) + " is routed to '" + e.field + "', which has another type; ignored",
                   "x3d.route.type");
            accounted.insert(interp);
            continue;
          }
          const auto key = std::make_tuple(j->second.humanoid, j->second.joint, e.field);
          auto prev = targets.find(key);
          if (prev != targets.end() && prev->second != s.path) {
            const Node* dropped = prev->second.interp;
            warnAt(d, *dropped,
                   label(*dropped) + " is not converted: " + label(*interp) +
                       " of the same TimeSensor drives the same joint field (the " + e.field + " of " +
                       (j->second.joint < 0
                            ? std::string("the humanoid")
                            : "joint '" + humanoids[size_t(j->second.humanoid)].joints[size_t(j->second.joint)].name +
                                  "'") +
                       "), and the later one is used",
                   "clip.conflict");
            accounted.insert(dropped);
          }
          targets[key] = s.path;
          continue;
        }
        queue.push_back({e, s.path});
      }
    }
    for (const Node* o : otherStages) {
      const std::vector<std::string> lost = jointFieldsReached(graph, o, humanoids, targetOf);
      if (lost.empty()) continue;  // noted below with what it animates
      warnAt(d, *o,
             label(*o) +
                 " is not converted (clips follow Orientation-, Position- and ScalarInterpolators); it drives " +
                 joinList(lost) + ", so that animation is not converted",
             "x3d.lost");
      accounted.insert(o);
    }
    if (targets.empty()) continue;
    const double length = cycleIntervalOf(*n, d);
    std::vector<std::map<int, FieldTrack>> tracks(humanoids.size());
    std::vector<std::set<const Node*>> sources(humanoids.size());
    for (auto& [key, path] : targets) {
      auto [hi, joint, field] = key;
      const Channel c = channelOf(path, length, readers, d);
      accounted.insert(path.interp);  // in a track, or warned about (no keys)
      accounted.insert(path.warps.begin(), path.warps.end());
      if (c.times.empty()) continue;
      sources[size_t(hi)].insert(path.interp);
      sources[size_t(hi)].insert(path.warps.begin(), path.warps.end());
      FieldTrack& t = tracks[size_t(hi)][joint];
      t.joint = joint;
      if (field == "rotation")
        t.rotationTimes = c.times, t.rotations = c.rotations;
      else if (field == "translation")
        t.translationTimes = c.times, t.translations = c.vectors;
      else
        t.scaleTimes = c.times, t.scales = c.vectors;
    }
    for (size_t hi = 0; hi < humanoids.size(); ++hi) {
      X3dClip clip;
      clip.node = n;
      clip.source = "TimeSensor";
      clip.place = n->place;
      clip.name = n->def;
      clip.length = length;
      for (auto& [j, t] : tracks[hi])
        if (!t.rotationTimes.empty() || !t.translationTimes.empty() || !t.scaleTimes.empty()) clip.tracks.push_back(t);
      clip.sources.assign(sources[hi].begin(), sources[hi].end());
      std::sort(clip.sources.begin(), clip.sources.end(), [](const Node* a, const Node* b) {
        return std::tie(a->place.file, a->place.line, a->place.column) <
               std::tie(b->place.file, b->place.line, b->place.column);
      });
      if (!clip.tracks.empty()) {
        clips[hi].push_back(std::move(clip));
        accounted.insert(n);
      }
    }
    if (!accounted.count(n)) keyless.insert(n);
  }
  // What animates something else, or is never started: named, so nothing goes silently.
  for (const Node* n : scene.allNodes()) {
    if (n->use || accounted.count(n) || (n->type != "TimeSensor" && !isInterpolatorNode(*n))) continue;
    std::set<std::string> drives;
    for (const Endpoint& out : graph.outputsOf(n))
      for (const Endpoint& e : graph.next(out)) drives.insert("the " + e.field + " of " + label(*e.node));
    std::string why;
    if (keyless.count(n))
      why = "the interpolators it drives into joint fields have no keys";
    else if (n->type != "TimeSensor" && !reached.count(n))
      why = "no TimeSensor drives it";
    else if (drives.empty())
      why = "it drives nothing";
    else
      why = "it drives no joint field (" + joinList({drives.begin(), drives.end()}) + ")";
    d.note(n->place.file, n->place.line, n->place.column, label(*n) + " is not converted: " + why, "x3d.unused").node =
        n->def;
  }
  return clips;
}

}  // namespace hanim::x3d
