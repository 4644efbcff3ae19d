#include "converters/bvh/retarget.h"

#include "core/hanim_tables.h"
#include "core/x3d_mannequin.h"

#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace hanim::bvh {

namespace {

std::string groupOf(const std::string& joint) {
  const JointInfo* j = findJoint(joint);
  return j ? j->group : "";
}

/// The shortest turn taking direction `from` onto direction `to` (both non-zero).
glm::dquat turnBetween(glm::dvec3 from, glm::dvec3 to) {
  from = glm::normalize(from);
  to = glm::normalize(to);
  const double c = glm::dot(from, to);
  if (c > 1.0 - 1e-12) return glm::dquat(1.0, 0.0, 0.0, 0.0);
  if (c < -1.0 + 1e-12) {  // opposite: half a turn about any axis across `from`
    glm::dvec3 axis = glm::cross(from, glm::dvec3(1.0, 0.0, 0.0));
    if (glm::length(axis) < 1e-6) axis = glm::cross(from, glm::dvec3(0.0, 1.0, 0.0));
    return glm::angleAxis(M_PI, glm::normalize(axis));
  }
  return glm::rotation(from, to);
}

/// Hip to knee to ankle, averaged over the sides `centers` has; 0 when it has none.
double legLength(const std::map<std::string, glm::dvec3>& centers) {
  double sum = 0.0;
  int sides = 0;
  for (const char* side : {"l_", "r_"}) {
    const std::string s = side;
    auto hip = centers.find(s + "hip"), knee = centers.find(s + "knee"), ankle = centers.find(s + "talocrural");
    if (hip == centers.end() || knee == centers.end() || ankle == centers.end()) continue;
    sum += glm::length(knee->second - hip->second) + glm::length(ankle->second - knee->second);
    ++sides;
  }
  return sides ? sum / sides : 0.0;
}

double heightOf(const std::map<std::string, glm::dvec3>& centers) {
  double lo = 1e300, hi = -1e300;
  for (const auto& [name, c] : centers) {
    lo = std::min(lo, c.y);
    hi = std::max(hi, c.y);
  }
  return centers.empty() ? 0.0 : hi - lo;
}

}  // namespace

RetargetResult retargetOnto(const X3dHumanoidScene& capture, const Skeleton& model, const std::string& modelName,
                            bool clipsOnly, const std::string& file, Diagnostics& diags,
                            const std::vector<Place>& places) {
  if (model.bones.empty()) throw std::invalid_argument("the model has no joints");
  if (capture.clips.empty()) throw std::invalid_argument("the capture has no clip");
  const X3dClip& clip = capture.clips[0];
  const size_t keys = clip.fractions.size();
  RetargetResult r;

  // ---- the capture: places, world rotations per key ----
  const size_t nc = capture.joints.size();
  std::map<std::string, int> capIndex;
  std::map<std::string, glm::dvec3> capCenters;
  for (size_t j = 0; j < nc; ++j) {
    capIndex[capture.joints[j].name] = int(j);
    capCenters[capture.joints[j].name] = capture.joints[j].center;
  }
  std::vector<const X3dTrack*> trackOf(nc, nullptr);
  for (const X3dTrack& t : clip.tracks) trackOf[size_t(t.joint)] = &t;
  std::vector<std::vector<glm::dquat>> capWorld(nc, std::vector<glm::dquat>(keys));
  for (size_t j = 0; j < nc; ++j)
    for (size_t k = 0; k < keys; ++k) {
      const glm::dquat local =
          trackOf[j] && !trackOf[j]->rotations.empty() ? trackOf[j]->rotations[k] : glm::dquat(1.0, 0.0, 0.0, 0.0);
      const int p = capture.joints[j].parent;
      capWorld[j][k] = p >= 0 ? capWorld[size_t(p)][k] * local : local;
    }

  // ---- the model: joints parents first, places ----
  const std::vector<Transform> bind = model.bindModel();
  const std::vector<int> order = model.order();
  std::vector<int> outOf(model.bones.size(), -1);
  std::map<std::string, glm::dvec3> modelCenters;
  X3dHumanoidScene& sc = r.scene;
  for (int b : order) {
    X3dJoint j;
    j.name = model.bones[size_t(b)].name;
    j.parent = model.bones[size_t(b)].parent >= 0 ? outOf[size_t(model.bones[size_t(b)].parent)] : -1;
    j.center = glm::dvec3(bind[size_t(b)].translation);
    if (!clipsOnly) {
      const JointInfo* info = findJoint(j.name);
      j.segment = info ? std::string(info->segment) : j.name + "_segment";
    }
    modelCenters[j.name] = j.center;
    outOf[size_t(b)] = int(sc.joints.size());
    sc.joints.push_back(std::move(j));
  }
  const size_t nm = sc.joints.size();
  std::vector<std::vector<size_t>> children(nm);
  for (size_t j = 0; j < nm; ++j)
    if (sc.joints[j].parent >= 0) children[size_t(sc.joints[j].parent)].push_back(j);

  // ---- alignments ----
  std::vector<glm::dquat> align(nm, glm::dquat(1.0, 0.0, 0.0, 0.0));
  std::vector<int> capOf(nm, -1);
  for (size_t j = 0; j < nm; ++j) {
    auto it = capIndex.find(sc.joints[j].name);
    if (it != capIndex.end()) capOf[j] = it->second;
  }
  for (size_t j = 0; j < nm; ++j) {
    const int parent = sc.joints[j].parent;
    if (parent < 0 || capOf[j] < 0) continue;  // the root keeps its orientation
    std::vector<size_t> common;
    for (size_t c : children[j])
      if (capOf[c] >= 0) common.push_back(c);
    const std::string group = groupOf(sc.joints[j].name);
    std::vector<size_t> chosen;
    for (size_t c : common)
      if (!group.empty() && groupOf(sc.joints[c].name) == group) {
        chosen = {c};
        break;
      }
    if (chosen.empty()) chosen = common;
    glm::dvec3 dm(0.0), dc(0.0);
    for (size_t c : chosen) {
      dm += sc.joints[c].center - sc.joints[j].center;
      dc += capture.joints[size_t(capOf[c])].center - capture.joints[size_t(capOf[j])].center;
    }
    if (chosen.empty() || glm::length(dm) < 1e-9 || glm::length(dc) < 1e-9)
      align[j] = align[size_t(parent)];
    else
      align[j] = turnBetween(dm, dc);
  }

  // ---- world and local rotations of the model per key ----
  std::vector<std::vector<glm::dquat>> world(nm, std::vector<glm::dquat>(keys));
  X3dClip out;
  out.name = clip.name;
  out.description = clip.description;
  out.cycleInterval = clip.cycleInterval;
  out.loop = clip.loop;
  out.fractions = clip.fractions;
  for (size_t j = 0; j < nm; ++j) {
    const int parent = sc.joints[j].parent;
    X3dTrack t;
    t.joint = int(j);
    bool turns = false;
    for (size_t k = 0; k < keys; ++k) {
      const glm::dquat pw = parent >= 0 ? world[size_t(parent)][k] : glm::dquat(1.0, 0.0, 0.0, 0.0);
      world[j][k] = capOf[j] >= 0 ? capWorld[size_t(capOf[j])][k] * align[j] : pw;
      glm::dquat local = glm::normalize(glm::conjugate(pw) * world[j][k]);
      if (k && glm::dot(t.rotations.back(), local) < 0.0) local = -local;
      turns |= std::abs(std::abs(local.w) - 1.0) > 1e-12;
      t.rotations.push_back(local);
    }
    if (turns) out.tracks.push_back(std::move(t));
  }

  // ---- the root's translation: along the ground scaled by the legs, up and down so that the
  // lowest foot joint is as far above its default-pose height as the capture's (scaled) ----
  const double mLeg = legLength(modelCenters), cLeg = legLength(capCenters);
  const double mH = heightOf(modelCenters), cH = heightOf(capCenters);
  r.translationScale = mLeg > 0.0 && cLeg > 0.0 ? mLeg / cLeg : (mH > 0.0 && cH > 0.0 ? mH / cH : 1.0);
  const X3dTrack* rootTrack = trackOf[0];
  if (rootTrack && !rootTrack->translations.empty()) {
    const int root = 0;  // the model's joints are parents first: its first is a root
    // the foot joints both have
    std::vector<size_t> capFeet, modelFeet;
    for (size_t j = 0; j < nm; ++j)
      if (capOf[j] >= 0 && groupOf(sc.joints[j].name) == "foot") {
        modelFeet.push_back(j);
        capFeet.push_back(size_t(capOf[j]));
      }
    // lowest foot joint height in one key, the root left at its default place
    auto lowest = [](const std::vector<X3dJoint>& joints, const std::vector<std::vector<glm::dquat>>& w, size_t k,
                     const std::vector<size_t>& which) {
      std::vector<glm::dvec3> pos(joints.size());
      for (size_t j = 0; j < joints.size(); ++j) {
        const int p = joints[j].parent;
        pos[j] =
            p < 0 ? joints[j].center : pos[size_t(p)] + w[size_t(p)][k] * (joints[j].center - joints[size_t(p)].center);
      }
      double low = 1e300;
      for (size_t j : which) low = std::min(low, pos[j].y);
      return low;
    };
    auto restLowest = [](const std::vector<X3dJoint>& joints, const std::vector<size_t>& which) {
      double low = 1e300;
      for (size_t j : which) low = std::min(low, joints[j].center.y);
      return low;
    };
    const bool withFeet = !capFeet.empty() && !modelFeet.empty();
    X3dTrack t;
    t.joint = root;
    for (size_t k = 0; k < keys; ++k) {
      const glm::dvec3 tr = rootTrack->translations[k];
      glm::dvec3 m = r.translationScale * tr;
      if (withFeet) {
        const double capAbove =
            lowest(capture.joints, capWorld, k, capFeet) + tr.y - restLowest(capture.joints, capFeet);
        const double modelAbove = lowest(sc.joints, world, k, modelFeet) - restLowest(sc.joints, modelFeet);
        m.y = r.translationScale * capAbove - modelAbove;
      }
      t.translations.push_back(m);
    }
    auto it = std::find_if(out.tracks.begin(), out.tracks.end(), [&](const X3dTrack& x) { return x.joint == root; });
    if (it != out.tracks.end())
      it->translations = std::move(t.translations);
    else {
      t.rotations.assign(keys, glm::dquat(1.0, 0.0, 0.0, 0.0));
      out.tracks.insert(out.tracks.begin(), std::move(t));
    }
  }
  sc.clips.push_back(std::move(out));

  // ---- what does not carry over ----
  for (size_t j = 0; j < nc; ++j) {
    const std::string& name = capture.joints[j].name;
    if (modelCenters.count(name)) continue;
    r.dropped.push_back(name);
    const Place at = j < places.size() ? places[j] : Place{};
    diags.note(file, at.line, at.column, "the model has no joint '" + name + "': its motion is dropped",
               "bvh.retarget");
  }
  for (const X3dJoint& j : sc.joints)
    if (!capCenters.count(j.name)) r.untouched.push_back(j.name);
  if (!r.untouched.empty()) {
    std::string list;
    for (size_t i = 0; i < r.untouched.size(); ++i) list += (i ? ", " : "") + r.untouched[i];
    diags.note(file, 0, 0,
               std::to_string(r.untouched.size()) +
                   " joint(s) of the model are not in the capture and keep their "
                   "default pose: " +
                   list,
               "bvh.retarget");
  }
  diags.note(file, 0, 0,
             "retargeted onto " + modelName + ": the root's translation scaled by " +
                 formatDecimal(r.translationScale, 4) + " (the legs' lengths)",
             "bvh.retarget");

  sc.name = capture.name;
  sc.title = capture.title + " on " + modelName;
  sc.description = capture.description + ", retargeted onto " + modelName;
  sc.meta = capture.meta;
  sc.positionDecimals = capture.positionDecimals;
  sc.rotationDecimals = capture.rotationDecimals;
  sc.keyDecimals = capture.keyDecimals;
  std::vector<std::string> names;
  for (const X3dJoint& j : sc.joints) names.push_back(j.name);
  sc.loa = claimedLoa(names);
  if (!clipsOnly) {
    double top = 0.0;
    for (const X3dJoint& j : sc.joints) top = std::max(top, j.center.y);
    addMannequinShapes(sc, std::clamp(top / 1.6, 0.05, 5.0));
  }
  return r;
}

}  // namespace hanim::bvh
