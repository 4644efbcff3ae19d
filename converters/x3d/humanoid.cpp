// Builds the H-Anim view (humanoids, joints, segments, sites, skin) from the generic scene graph.
#include "converters/x3d/humanoid.h"

#include "core/hanim_tables.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <map>
#include <set>

namespace hanim::x3d {

namespace {

bool typeIs(const Node& n, const char* bare) {
  const std::string& t = n.type;
  return t == bare || t == std::string("HAnim") + bare;
}

glm::dmat4 rotationMatrix(const glm::dvec4& r, const Place& where) {
  const glm::dvec3 axis(r.x, r.y, r.z);
  const double len = glm::length(axis);
  if (len < 1e-12) {
    if (std::abs(r.w) < 1e-12) return glm::dmat4(1.0);
    throw InputError(where.file, where.line, where.column, "rotation with a zero axis and a non-zero angle",
                     "x3d.rotation");
  }
  return glm::rotate(glm::dmat4(1.0), r.w, axis / len);
}

}  // namespace

bool isHumanoidNode(const Node& n) { return typeIs(n, "Humanoid"); }
bool isJointNode(const Node& n) { return typeIs(n, "Joint"); }
bool isSegmentNode(const Node& n) { return typeIs(n, "Segment"); }
bool isSiteNode(const Node& n) { return typeIs(n, "Site"); }
bool isDisplacerNode(const Node& n) { return typeIs(n, "Displacer"); }
bool isMotionNode(const Node& n) { return typeIs(n, "Motion"); }

glm::dmat4 transformMatrix(const TransformFields& t, const Place& where) {
  const glm::dmat4 T = glm::translate(glm::dmat4(1.0), t.translation);
  const glm::dmat4 C = glm::translate(glm::dmat4(1.0), t.center);
  const glm::dmat4 Ci = glm::translate(glm::dmat4(1.0), -t.center);
  const glm::dmat4 R = rotationMatrix(t.rotation, where);
  const glm::dmat4 SR = rotationMatrix(t.scaleOrientation, where);
  const glm::dmat4 S = glm::scale(glm::dmat4(1.0), t.scale);
  return T * C * R * SR * S * glm::inverse(SR) * Ci;
}

TransformFields readTransformFields(const Node& node) {
  TransformFields t;
  if (const Field* f = node.field("translation")) t.translation = parseSFVec3f(*f);
  if (const Field* f = node.field("rotation")) t.rotation = parseSFRotation(*f);
  if (const Field* f = node.field("scale")) t.scale = parseSFVec3f(*f);
  if (const Field* f = node.field("scaleOrientation")) t.scaleOrientation = parseSFRotation(*f);
  if (const Field* f = node.field("center")) t.center = parseSFVec3f(*f);
  return t;
}

int Humanoid::jointIndex(const Node* n) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].node == n) return int(i);
  return -1;
}

bool Humanoid::skinned() const {
  if (!skinCoord) return false;
  for (const HumanoidJoint& j : joints)
    if (!j.skinCoordIndex.empty()) return true;
  return false;
}

std::string stringField(const Node& n, const char* name) {
  const Field* f = n.field(name);
  if (!f) return {};
  // SFString in the XML encoding is written bare; tolerate a quoted value too ("l_hip").
  std::string v = f->value;
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
  return v;
}

std::string nodeLabel(const Node& n) { return !n.def.empty() ? n.def : stringField(n, "name"); }

namespace {

class HumanoidBuilder {
 public:
  HumanoidBuilder(Humanoid& h, Diagnostics& d) : h_(h), d_(d) {}

  void build(const Node& hn) {
    h_.node = &hn;
    h_.name = stringField(hn, "name");
    h_.version = stringField(hn, "version");
    if (const Field* f = hn.field("loa")) h_.loa = parseSFInt32(*f);
    h_.transform = readTransformFields(hn);
    if (hn.field("skeletalConfiguration")) h_.skeletalConfiguration = stringField(hn, "skeletalConfiguration");
    if (h_.skeletalConfiguration.empty()) h_.skeletalConfiguration = "BASIC";
    if (const Field* f = hn.field("jointBindingPositions")) h_.jointBindingPositions = parseMFVec3f(*f);
    if (const Field* f = hn.field("jointBindingRotations")) h_.jointBindingRotations = parseMFRotation(*f);
    if (const Field* f = hn.field("jointBindingScales")) h_.jointBindingScales = parseMFVec3f(*f);

    std::vector<const Node*> roots = hn.childrenIn("skeleton");
    for (const Node* n : hn.childrenIn("humanoidBody")) roots.push_back(n);
    if (roots.empty()) {
      // Lenient: a joint written as a plain child of the humanoid (wrong containerField).
      for (const Node* n : hn.childrenIn("children"))
        if (isJointNode(*n)) {
          warn(*n, "joint under the humanoid without containerField='skeleton'; taken as a top-level joint",
               "hanim.structure");
          roots.push_back(n);
        }
    }
    for (const Node* r : roots) {
      if (isJointNode(*r))
        addJoint(*r, -1);
      else if (isSiteNode(*r))
        h_.sites.push_back({r, stringField(*r, "name"), -1});
    }
    for (const Node* n : hn.childrenIn("joints")) h_.jointsList.push_back(n);
    for (const Node* n : hn.childrenIn("skin")) h_.skin.push_back(n);
    for (const Node* n : hn.childrenIn("motions")) h_.motions.push_back(n);
    auto coords = hn.childrenIn("skinCoord");
    if (!coords.empty()) h_.skinCoord = coords.front();
    if (coords.size() > 1) warn(*coords[1], "more than one skinCoord; the first is used", "hanim.skin");
    auto normals = hn.childrenIn("skinNormal");
    if (!normals.empty()) h_.skinNormal = normals.front();
    // A 1.x/VRML-style skinCoord written as an MFVec3f field instead of a node is not supported.
    readBinding(hn, {"skinBindingCoords", "skinBindingCoord"}, "point", h_.skinBindingCoords);
    readBinding(hn, {"skinBindingNormals", "skinBindingNormal"}, "vector", h_.skinBindingNormals);
  }

 private:
  Humanoid& h_;
  Diagnostics& d_;
  std::set<const Node*> seen_;

  void warn(const Node& n, const std::string& msg, const std::string& rule) {
    d_.warning(n.place.file, n.place.line, n.place.column, msg, rule).node = n.def;
  }

  /// The first of `names` the humanoid has as a node (its `valueField`). The 2.0 VRML PROTO's MFVec3f
  /// form is not read, as skinCoord's is not (that PROTO's skin cannot be converted anyway).
  void readBinding(const Node& hn, std::initializer_list<const char*> names, const char* valueField,
                   Humanoid::BindingArray& out) {
    for (const char* name : names) {
      const auto nodes = hn.childrenIn(name);
      if (!nodes.empty()) {
        out.present = true;
        out.place = nodes.front()->place;
        if (const Field* f = nodes.front()->field(valueField)) out.values = parseMFVec3f(*f);
        if (nodes.size() > 1)
          warn(*nodes[1], std::string("more than one ") + name + "; the first is used", "hanim.binding");
        return;
      }
    }
  }

  void addJoint(const Node& jn, int parent, std::vector<const Node*> via = {}) {
    if (!seen_.insert(&jn).second) {
      warn(
          jn,
          "joint '" + stringField(jn, "name") + "' is reached twice in the skeleton (USE); the second place is ignored",
          "hanim.structure");
      return;
    }
    HumanoidJoint j;
    j.node = &jn;
    j.name = stringField(jn, "name");
    j.parent = parent;
    j.pose = readTransformFields(jn);
    j.via = std::move(via);
    if (auto p = prefixedJointName(j.name))
      warn(jn,
           "joint '" + j.name + "' carries the prefix '" + p->prefix +
               "' (the DEF convention written into the name); "
               "it is taken as '" +
               p->standard + "'; name it '" + p->plain + "'",
           "name.prefix");
    if (const Field* f = jn.field("skinCoordIndex")) j.skinCoordIndex = parseMFInt32(*f);
    if (const Field* f = jn.field("skinCoordWeight")) j.skinCoordWeight = parseMFFloat(*f);
    const int me = int(h_.joints.size());
    h_.joints.push_back(j);
    for (const Node* c : jn.childrenIn("children")) {
      if (isJointNode(*c)) {
        addJoint(*c, me);
      } else if (isSiteNode(*c)) {
        h_.sites.push_back({c, stringField(*c, "name"), me});
      } else {
        if (isSegmentNode(*c))
          h_.joints[size_t(me)].segments.push_back(c);
        else
          h_.joints[size_t(me)].otherChildren.push_back(c);
        addNestedJoints(*c, me, {c});
      }
    }
  }

  /// Joints below `n` (a segment or grouping node of joint `parent`, reached through `via`): they
  /// join the skeleton under `parent`. Shapes and other leaves are the parent's geometry. Each node
  /// is walked once: a DEF'd group USEd again (a DAG, which can hold 2^N paths) is not walked
  /// again, and when it holds joints a warning names the place that is ignored. Returns whether
  /// joints were found below `n`.
  bool addNestedJoints(const Node& n, int parent, std::vector<const Node*> via) {
    if (via.size() > 64) return false;  // far deeper than any figure; a USE cycle is cut by the loader
    bool found = false;
    for (const Node* c : n.childrenIn("children")) {
      if (isJointNode(*c)) {
        // named after the node directly under the joint: the segment, or the grouping node
        const Node& outer = *via.front();
        std::string where = isSegmentNode(outer) ? "segment" : outer.type;
        const std::string outerName = !stringField(outer, "name").empty() ? stringField(outer, "name") : outer.def;
        if (!outerName.empty()) where += " '" + outerName + "'";
        d_.warning(c->place.file, c->place.line, c->place.column,
                   "joint '" + stringField(*c, "name") + "' is inside " + where + " of joint '" +
                       h_.joints[size_t(parent)].name +
                       "' (H-Anim puts joints in joints' children); it joins the skeleton under '" +
                       h_.joints[size_t(parent)].name + "'",
                   "hierarchy.joint-in-segment")
            .node = c->def;
        addJoint(*c, parent, via);
        found = true;
      } else if (c->type != "Shape") {
        const Node* target = c->use ? c->use : c;
        if (const auto it = walked_.find(target); it != walked_.end()) {
          if (it->second)
            warn(*c,
                 c->type + " '" + target->def +
                     "' holding joints is reached twice in the skeleton (USE); its joints join at the first place "
                     "only",
                 "hanim.structure");
          found = found || it->second;
          continue;
        }
        walked_[target] = false;
        std::vector<const Node*> deeper = via;
        deeper.push_back(c);
        const bool below = addNestedJoints(*c, parent, deeper);
        walked_[target] = below;
        found = found || below;
      }
    }
    return found;
  }

 private:
  std::map<const Node*, bool> walked_;  ///< nodes addNestedJoints has walked: whether joints were below
};

}  // namespace

std::vector<Humanoid> findHumanoids(const Scene& scene, Diagnostics& diags) {
  std::vector<Humanoid> out;
  for (const Node* n : scene.allNodes()) {
    if (n->use || !isHumanoidNode(*n)) continue;
    // A humanoid nested in another humanoid's skeleton is not a separate figure, but H-Anim forbids
    // nesting anyway; each DEF'd humanoid node is one figure.
    Humanoid h;
    HumanoidBuilder(h, diags).build(*n);
    out.push_back(std::move(h));
  }
  return out;
}

}  // namespace hanim::x3d
