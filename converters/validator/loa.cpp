// Level of articulation (H-Anim 2.0 §4.9.6, hanim.md §1.1): the highest complete LOA, and what is
// missing for (or beyond) the declared or requested one.
#include "converters/validator/figure.h"

#include "core/hanim_tables.h"

#include <set>

namespace hanim::validate {

namespace {
std::set<std::string> presentNames(const Figure& f) {
  std::set<std::string> r;
  for (const FigureJoint& j : f.joints)
    if (!j.standard.empty()) r.insert(j.standard);
  return r;
}
}  // namespace

int completeLoa(const Figure& f) {
  const std::set<std::string> present = presentNames(f);
  int best = -1;
  for (int loa = 0; loa <= 4; ++loa) {
    for (const JointInfo* j : jointsAtLoa(loa))
      if (!present.count(j->name)) return best;
    best = loa;
  }
  return best;
}

void checkLoa(const Figure& f, std::optional<int> declared, std::optional<int> forced) {
  const int complete = completeLoa(f);
  std::optional<int> target = forced;
  if (!target && declared && *declared >= 0 && *declared <= 4) target = declared;
  if (!target) {
    if (!declared && !f.ogre)
      f.emit("loa.undeclared", f.where,
             complete >= 0
                 ? "the humanoid declares no loa; its joints make a complete LOA " + std::to_string(complete) +
                       " (write loa='" + std::to_string(complete) + "')"
                 : std::string(
                       "the humanoid declares no loa, and its joints make no complete LOA (there is no humanoid_root)"),
             {}, complete >= 0 ? std::to_string(complete) : "");
    return;
  }
  const int loa = *target;
  const std::string claim = forced ? "--loa " + std::to_string(loa) : "loa='" + std::to_string(loa) + "'";
  const std::set<std::string> present = presentNames(f);
  std::vector<std::string> missing;
  const auto wanted = jointsAtLoa(loa);
  for (const JointInfo* j : wanted)
    if (!present.count(j->name)) missing.push_back(j->name);
  if (!missing.empty()) {
    std::string list;
    const size_t shown = std::min<size_t>(missing.size(), 12);
    for (size_t i = 0; i < shown; ++i) list += (i ? ", " : "") + missing[i];
    if (shown < missing.size()) list += " and " + std::to_string(missing.size() - shown) + " more";
    f.emit("loa.incomplete", f.where,
           claim + " needs " + std::to_string(wanted.size()) + " joints but " + std::to_string(missing.size()) +
               " are missing: " + list + "; the joints present make a complete LOA " + std::to_string(complete) +
               " (add the missing joints or declare loa='" + std::to_string(complete) + "')",
           {}, std::to_string(complete));
  }
  for (const FigureJoint& j : f.joints) {
    if (j.standard.empty()) continue;
    const int min = jointLoa(j.standard);
    if (min > loa)
      f.emit("loa.exceeds", j.where,
             "'" + j.name + "' belongs to LOA " + std::to_string(min) + ", above " + claim + " (declare loa='" +
                 std::to_string(min) + "' or remove the joint)",
             Figure::nodeOf(j));
  }
}

}  // namespace hanim::validate
