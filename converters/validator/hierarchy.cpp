// Hierarchy (H-Anim 2.0 §4.9.6 figures, R3.4, R3.5): one humanoid_root on top; every standard
// joint's nearest standard ancestor is its standard parent, where the standard parent is the
// nearest ancestor in the LOA-4 tree that the humanoid has (hanim.md §1.2: this reproduces the
// LOA 1-3 figures exactly and accepts partial skeletons, e.g. a hand on the root); non-standard
// joints may hang below standard ones but not sit between a joint and its standard parent.
#include "converters/validator/figure.h"

#include "core/hanim_tables.h"

#include <set>

namespace hanim::validate {

namespace {

/// The nearest ancestor of standard joint `name` in the LOA-4 tree that is in `present`; "" if none.
std::string expectedParentIn(const std::string& name, const std::set<std::string>& present) {
  const JointInfo* j = findJoint(name);
  while (j && *j->parent) {
    if (present.count(j->parent)) return j->parent;
    j = findJoint(j->parent);
  }
  return {};
}

}  // namespace

void checkHierarchy(const Figure& f) {
  const char* what = f.ogre ? "bone" : "joint";
  std::set<std::string> present;
  for (const FigureJoint& j : f.joints)
    if (!j.standard.empty()) present.insert(j.standard);

  if (f.joints.empty()) {
    f.emit("hierarchy.root", f.where,
           std::string("the ") + (f.ogre ? "skeleton has no bones" : "humanoid has no skeleton") +
               "; it needs at least a humanoid_root " + what,
           {});
    return;
  }
  // Top joints.
  std::vector<int> tops;
  for (size_t i = 0; i < f.joints.size(); ++i)
    if (f.joints[i].parent < 0) tops.push_back(static_cast<int>(i));
  for (size_t k = 0; k < tops.size(); ++k) {
    const FigureJoint& t = f.joints[tops[k]];
    if (k > 0)
      f.emit("hierarchy.root", t.where,
             std::string("a second top ") + what + " '" + t.name +
                 "'; a humanoid has one skeleton starting at humanoid_root: move it under its standard parent",
             Figure::nodeOf(t));
    else if (t.standard != "humanoid_root")
      f.emit("hierarchy.root", t.where,
             std::string("the skeleton starts at '") + t.name +
                 "'; it must start at humanoid_root (add a humanoid_root " + what + " above it)",
             Figure::nodeOf(t), "humanoid_root");
  }

  for (size_t i = 0; i < f.joints.size(); ++i) {
    const FigureJoint& j = f.joints[i];
    if (j.standard.empty()) continue;
    // Walk up to the nearest standard ancestor, collecting the non-standard joints passed.
    std::vector<int> between;
    int a = j.parent;
    while (a >= 0 && f.joints[a].standard.empty()) {
      between.push_back(a);
      a = f.joints[a].parent;
    }
    const std::string actual = a >= 0 ? f.joints[a].standard : std::string();
    if (j.standard == "humanoid_root") {
      if (a >= 0)
        f.emit("hierarchy.parent", j.where,
               std::string("humanoid_root is below '") + f.joints[a].name + "'; it must be the top " + what +
                   " of the skeleton",
               Figure::nodeOf(j));
      continue;
    }
    const std::string expected = expectedParentIn(j.standard, present);
    if (a < 0) continue;  // a top joint: reported by hierarchy.root
    if (actual != expected) {
      std::string msg = std::string("'") + j.name + "' is " + (between.empty() ? "a child of '" : "below '") +
                        f.joints[a].name + "'; its standard parent is '" +
                        (expected.empty() ? std::string("humanoid_root") : expected) + "'";
      msg += "; move it there";
      f.emit("hierarchy.parent", j.where, msg, Figure::nodeOf(j), expected);
      continue;
    }
    for (int b : between) {
      const FigureJoint& x = f.joints[b];
      if (x.name.empty()) continue;  // name.missing already asks for its (standard) name
      f.emit("hierarchy.inserted", x.where,
             std::string("non-standard ") + what + " '" + x.name + "' is inserted between '" + f.joints[a].name +
                 "' and '" + j.name + "'; non-standard joints may only hang below standard ones (R3.5): move '" +
                 j.name + "' under '" + f.joints[a].name + "'",
             Figure::nodeOf(x));
    }
  }
}

}  // namespace hanim::validate
