// Coverage of a conversion (coverage.h): each node of interest, its humanoid found through its
// ancestors, and where it went.
#include "converters/x3d2ogre/coverage.h"

#include <map>
#include <set>
#include <tuple>

namespace hanim::x3d {

namespace {

using PlaceKey = std::tuple<std::string, int, int>;
PlaceKey keyOf(const Place& p) { return {p.file, p.line, p.column}; }

enum class Kind { None, Humanoid, Joint, Segment, Site, Displacer, Motion, TimeSensor, Interpolator };

Kind kindOf(const Node& n) {
  if (isHumanoidNode(n)) return Kind::Humanoid;
  if (isJointNode(n)) return Kind::Joint;
  if (isSegmentNode(n)) return Kind::Segment;
  if (isSiteNode(n)) return Kind::Site;
  if (isDisplacerNode(n)) return Kind::Displacer;
  if (isMotionNode(n)) return Kind::Motion;
  if (n.type == "TimeSensor") return Kind::TimeSensor;
  if (isInterpolatorNode(n)) return Kind::Interpolator;
  return Kind::None;
}

class Accounting {
 public:
  Accounting(const CoverageInput& in, Diagnostics& diags) : in_(in), diags_(diags) {
    for (const Diagnostic& d : diags.items) {
      rulesAt_[{d.file, d.line, d.column}].push_back(d.rule);
      if (!d.node.empty()) rulesOfNode_[{d.file, d.node}].push_back(d.rule);
    }
    const std::vector<Humanoid>& hs = *in.humanoids;
    for (size_t hi = 0; hi < hs.size(); ++hi) {
      humanoidIndex_[hs[hi].node] = int(hi);
      for (size_t j = 0; j < hs[hi].joints.size(); ++j) jointIndex_[hs[hi].joints[j].node] = {int(hi), int(j)};
    }
    // the written clips and the interpolators in them
    for (const SkeletonMapping::Animation& a : in.skeleton->animations) {
      if (a.clip >= (*in.clips)[in.chosen].size()) continue;  // the default pose: no node of the input
      const X3dClip& c = (*in.clips)[in.chosen][a.clip];
      clipName_[c.node] = a.name;
      for (const Node* s : c.sources) trackOf_.emplace(s, a.name);
    }
    // nodes of the other humanoids' clips
    for (size_t hi = 0; hi < hs.size(); ++hi)
      if (hi != in.chosen)
        for (const X3dClip& c : (*in.clips)[hi]) {
          otherClip_.emplace(c.node, hi);
          for (const Node* s : c.sources) otherClip_.emplace(s, hi);
        }
    // A shape counts for every segment it lies below, up to its joint.
    const auto below = [](const Node* owner, const Node* shape, auto&& add) {
      if (isSegmentNode(*owner)) add(owner);
      for (const Node* p = shape->parent; p && !isJointNode(*p) && !isHumanoidNode(*p); p = p->parent)
        if (isSegmentNode(*p) && p != owner) add(p);
    };
    if (in.mesh) {
      for (const ShapeUse& u : in.mesh->shapes)
        below(u.owner, u.shape, [&](const Node* seg) { shapesOf_[seg].push_back(u.submesh); });
      for (const SkippedShape& s : in.mesh->skipped)
        below(s.owner, s.shape, [&](const Node* seg) { skippedOf_[seg].push_back(&s); });
    }
  }

  std::vector<CoverageEntry> run() {
    std::vector<CoverageEntry> out;
    std::vector<const Node*> sites, displacers;  // of the chosen humanoid
    for (const Node* n : in_.scene->allNodes()) {
      if (n->use) continue;
      const Kind k = kindOf(*n);
      if (k == Kind::None) continue;
      CoverageEntry e;
      e.type = n->type;
      e.node = nodeLabel(*n);
      e.place = n->place;
      const int hi = humanoidOf(*n);
      if (k == Kind::Humanoid) {
        if (hi == int(in_.chosen))
          set(e, "skeleton", in_.skeletonName);
        else
          byRule(e, *n, (*in_.humanoids)[size_t(hi)].node, "hanim.multiple");
      } else if (k == Kind::Joint || k == Kind::Segment || k == Kind::Site || k == Kind::Displacer) {
        if (hi < 0) {
          outside(e, *n, k);
        } else if (hi != int(in_.chosen)) {
          byRule(e, *n, (*in_.humanoids)[size_t(hi)].node, "hanim.multiple");
        } else if (k == Kind::Joint) {
          auto it = jointIndex_.find(n);
          if (it == jointIndex_.end())
            outside(e, *n, k);
          else
            set(e, "bone", in_.skeleton->bones[size_t(in_.skeleton->boneOfJoint[size_t(it->second.second)])]);
        } else if (k == Kind::Segment) {
          if (inAJoint(*n))
            segment(e, *n);
          else
            outside(e, *n, k);
        } else if (!in_.mesh) {
          set(e, "skipped", "--clips-only");  // sites and displacers belong to the model, like segments
        } else if (k == Kind::Site) {
          sites.push_back(n);
          set(e, "diagnostic", "hanim.site");
        } else {
          displacers.push_back(n);
          set(e, "diagnostic", "hanim.displacer");
        }
      } else if (k == Kind::Motion || k == Kind::TimeSensor) {
        auto c = clipName_.find(n);
        if (c != clipName_.end())
          set(e, "clip", c->second);
        else
          animationNode(e, *n);
      } else {
        auto t = trackOf_.find(n);
        if (t != trackOf_.end())
          set(e, "track", t->second);
        else
          animationNode(e, *n);
      }
      out.push_back(std::move(e));
    }
    noteSites(sites);
    for (const Node* d : displacers) {
      const Node* on = d->parent;
      std::string where;
      if (on && (isSegmentNode(*on) || isJointNode(*on)))
        where = std::string(isSegmentNode(*on) ? " of segment '" : " of joint '") + nodeLabel(*on) + "'";
      diags_
          .warning(d->place.file, d->place.line, d->place.column,
                   d->type + " '" + nodeLabel(*d) + "'" + where +
                       " is not converted: OGRE morph (pose) animation is not written, so its displacements are "
                       "lost",
                   "hanim.displacer")
          .node = d->def;
    }
    // The fallback: anything still unaccounted for is a converter defect, said as such.
    for (CoverageEntry& e : out)
      if (e.in.empty()) {
        diags_
            .warning(e.place.file, e.place.line, e.place.column,
                     e.type + (e.node.empty() ? "" : " '" + e.node + "'") +
                         " is neither in the output nor named by another diagnostic (a converter defect; please "
                         "report it)",
                     "x3d.unaccounted")
            .node = e.node;
        set(e, "diagnostic", "x3d.unaccounted");
      }
    return out;
  }

 private:
  const CoverageInput& in_;
  Diagnostics& diags_;
  std::map<PlaceKey, std::vector<std::string>> rulesAt_;
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> rulesOfNode_;
  std::map<const Node*, int> humanoidIndex_;
  std::map<const Node*, std::pair<int, int>> jointIndex_;  // node -> (humanoid, joint)
  std::map<const Node*, std::string> clipName_, trackOf_;
  std::map<const Node*, size_t> otherClip_;
  std::map<const Node*, std::vector<size_t>> shapesOf_;
  std::map<const Node*, std::vector<const SkippedShape*>> skippedOf_;

  static void set(CoverageEntry& e, const char* in, std::string name) {
    e.in = in;
    e.name = std::move(name);
  }

  /// The humanoid a node belongs to: a joint of a skeleton, else its nearest humanoid ancestor.
  int humanoidOf(const Node& n) const {
    if (auto j = jointIndex_.find(&n); j != jointIndex_.end()) return j->second.first;
    for (const Node* p = &n; p; p = p->parent)
      if (auto h = humanoidIndex_.find(p); h != humanoidIndex_.end()) return h->second;
    return -1;
  }

  /// True when the segment lies below a joint of a skeleton (not directly in a humanoid).
  bool inAJoint(const Node& n) const {
    for (const Node* p = n.parent; p; p = p->parent) {
      if (isJointNode(*p)) return jointIndex_.count(p) > 0;
      if (isHumanoidNode(*p)) return false;
    }
    return false;
  }

  /// The first rule of a diagnostic at the node's place or naming its DEF ("" when none).
  std::string ruleAt(const Node& n) const {
    if (auto it = rulesAt_.find(keyOf(n.place)); it != rulesAt_.end()) return it->second.front();
    if (!n.def.empty())
      if (auto it = rulesOfNode_.find({n.place.file, n.def}); it != rulesOfNode_.end()) return it->second.front();
    return {};
  }
  bool hasRuleAt(const Node& n, const std::string& rule) const {
    auto it = rulesAt_.find(keyOf(n.place));
    if (it == rulesAt_.end()) return false;
    for (const std::string& r : it->second)
      if (r == rule) return true;
    return false;
  }

  /// Named by `rule` at `owner` (the humanoid that was not converted), else by whatever names it.
  void byRule(CoverageEntry& e, const Node& n, const Node* owner, const char* rule) const {
    if (owner && hasRuleAt(*owner, rule))
      set(e, "diagnostic", rule);
    else if (std::string r = ruleAt(n); !r.empty())
      set(e, "diagnostic", r);
  }

  void outside(CoverageEntry& e, const Node& n, Kind k) {
    if (std::string r = ruleAt(n); !r.empty()) return set(e, "diagnostic", r);
    const std::string what = k == Kind::Joint     ? "is in no humanoid's skeleton"
                             : k == Kind::Segment ? "is inside no joint of a humanoid"
                                                  : "is inside no humanoid";
    diags_
        .warning(n.place.file, n.place.line, n.place.column,
                 n.type + (nodeLabel(n).empty() ? "" : " '" + nodeLabel(n) + "'") + " " + what + "; not converted",
                 "hanim.outside")
        .node = n.def;
    set(e, "diagnostic", "hanim.outside");
  }

  void segment(CoverageEntry& e, const Node& n) {
    if (!in_.mesh) return set(e, "skipped", "--clips-only");
    if (auto it = shapesOf_.find(&n); it != shapesOf_.end())
      return set(e, "submesh", in_.submeshMaterials[it->second.front()]);
    if (auto it = skippedOf_.find(&n); it != skippedOf_.end())
      for (const SkippedShape* s : it->second) {
        if (!s->rule.empty()) return set(e, "diagnostic", s->rule);
        if (std::string r = ruleAt(*s->shape); !r.empty()) return set(e, "diagnostic", r);
        for (const Node* g : s->shape->childrenIn("geometry"))
          if (std::string r = ruleAt(*g); !r.empty()) return set(e, "diagnostic", r);
      }
    if (std::string r = ruleAt(n); !r.empty()) return set(e, "diagnostic", r);
    set(e, "empty", "");
  }

  void animationNode(CoverageEntry& e, const Node& n) const {
    if (auto o = otherClip_.find(&n); o != otherClip_.end())
      return byRule(e, n, (*in_.humanoids)[o->second].node, "hanim.multiple");
    if (std::string r = ruleAt(n); !r.empty()) set(e, "diagnostic", r);
  }

  void noteSites(const std::vector<const Node*>& sites) {
    if (sites.empty()) return;
    const Humanoid& h = (*in_.humanoids)[in_.chosen];
    std::string names;
    for (size_t i = 0; i < sites.size() && i < 8; ++i) names += (i ? ", " : "") + nodeLabel(*sites[i]);
    if (sites.size() > 8) names += ", ... (" + std::to_string(sites.size() - 8) + " more)";
    diags_
        .note(h.node->place.file, h.node->place.line, h.node->place.column,
              "the humanoid's " + std::to_string(sites.size()) + " site" + (sites.size() == 1 ? "" : "s") + " (" +
                  names +
                  ") are not converted: an OGRE skeleton holds no feature points (shapes below a site are, on its "
                  "joint's bone)",
              "hanim.site")
        .node = h.node->def;
  }
};

}  // namespace

std::vector<CoverageEntry> accountFor(const CoverageInput& in, Diagnostics& diags) {
  return Accounting(in, diags).run();
}

}  // namespace hanim::x3d
