// Joint names: missing, white space, 1.x and other aliases, non-standard names (R3.5 x_ marker),
// duplicates. The figure's `standard` names are already resolved (validator_x3d/ogre.cpp).
#include "converters/validator/figure.h"

#include "core/edit_distance.h"
#include "core/hanim_tables.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace hanim::validate {

Diagnostic& Figure::emit(const char* ruleId, Where where, std::string message, std::string node,
                         std::string suggestion) const {
  const Rule& r = rule(ruleId);
  Diagnostic& d = report->diagnostics.add(r.severity, report->file, where.line, where.column, std::move(message), r.id);
  d.node = std::move(node);
  d.suggestion = std::move(suggestion);
  return d;
}

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

const char* aliasKindText(AliasKind k) {
  switch (k) {
    case AliasKind::Hanim1:
      return "the H-Anim 1.x name";
    case AliasKind::Loa123Figure:
      return "the unnumbered LOA 1-3 figure name";
    case AliasKind::DigitOne:
      return "a legacy spelling (digit one for letter l)";
    case AliasKind::Spelling:
      return "another spelling";
  }
  return "an alias";
}

bool hasWhitespace(const std::string& s) {
  return std::any_of(s.begin(), s.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
}

std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

}  // namespace

std::string nearestStandardJoint(const std::string& name, const Figure* f) {
  std::set<std::string> used;
  if (f)
    for (const FigureJoint& j : f->joints) used.insert(j.standard);
  const std::string n = lower(trim(name));
  // A quarter of the length catches typos (l_elbw) and one dropped or extra word
  // (l_tarsal_distal_interphalangeal_1 -> l_tarsal_interphalangeal_1) without wild guesses.
  const size_t limit = std::max<size_t>(1, n.size() / 4);
  std::string best;
  size_t bestScore = SIZE_MAX;
  for (const JointInfo& j : standardJoints()) {
    // A typo does not change sides: l_/r_ names are only matched on their own side.
    const std::string cand = j.name;
    if ((n.rfind("l_", 0) == 0 || n.rfind("r_", 0) == 0) && cand.compare(0, 2, n, 0, 2) != 0) continue;
    const size_t d = editDistance(n, cand, limit);
    if (d > limit) continue;
    // A name the humanoid already uses would only make a duplicate: free names win at any distance.
    const size_t score = d + (used.count(j.name) ? 1000 : 0);
    if (score < bestScore) bestScore = score, best = j.name;
  }
  return best;
}

void checkJointNames(const Figure& f) {
  std::map<std::string, int> firstByName, firstByStandard;
  for (size_t i = 0; i < f.joints.size(); ++i) {
    const FigureJoint& j = f.joints[i];
    const std::string node = Figure::nodeOf(j);
    if (j.name.empty()) {
      std::string msg = !j.placeholder.empty()
                            ? "bone '" + j.placeholder +
                                  "' stands for a joint without a name (x3d2ogre's unnamed_ marker); name the joint"
                        : f.ogre ? "a bone has an empty name"
                                 : "joint has no name; give it its standard H-Anim name";
      std::string suggestion;
      if (!j.def.empty()) {
        // A DEF like hanim_l_sternoclavicular tells which joint was meant.
        for (const JointInfo& s : standardJoints()) {
          const std::string sn = s.name;
          if (j.def.size() >= sn.size() && j.def.compare(j.def.size() - sn.size(), sn.size(), sn) == 0 &&
              (j.def.size() == sn.size() || j.def[j.def.size() - sn.size() - 1] == '_') &&
              sn.size() > suggestion.size())
            suggestion = sn;
        }
        if (!suggestion.empty()) msg += " (its DEF '" + j.def + "' suggests '" + suggestion + "')";
      }
      f.emit("name.missing", j.where, msg, node, suggestion);
      continue;
    }
    if (hasWhitespace(j.name)) {
      const std::string t = trim(j.name);
      f.emit("name.whitespace", j.where,
             "joint name '" + j.name + "' contains white space; names are single tokens" +
                 (t != j.name && !t.empty() ? " (write '" + t + "')" : ""),
             node, t != j.name ? t : "");
    }
    if (auto a = jointAlias(j.name)) {
      f.emit("name.alias", j.where,
             "'" + j.name + "' is " + aliasKindText(a->kind) + " of '" + a->standard + "'; rename it to '" +
                 a->standard + "'",
             node, a->standard);
    } else if (auto p = prefixedJointName(j.name)) {
      f.emit("name.prefix", j.where,
             "'" + j.name + "' carries the prefix '" + p->prefix +
                 "' (the DEF convention written into the name); it is taken as '" + p->standard + "'; name it '" +
                 p->plain + "'" + (p->plain != p->standard ? " (the 2.0 name is '" + p->standard + "')" : ""),
             node, p->plain);
    } else if (!isStandardJoint(j.name) && j.standard.empty()) {
      const bool marked = j.name.rfind("x_", 0) == 0;
      if (!marked) {
        const std::string near = nearestStandardJoint(j.name, &f);
        std::string msg = "'" + j.name + "' is not an H-Anim 2.0 joint name";
        if (!near.empty())
          msg += "; did you mean '" + near + "'? A non-standard joint is named with the x_ marker (x_" + j.name + ")";
        else
          msg += "; name non-standard joints with the x_ marker (x_" + j.name + ")";
        f.emit("name.nonstandard", j.where, msg, node, near.empty() ? "x_" + j.name : near);
      }
    }
    auto [it, fresh] = firstByName.emplace(j.name, static_cast<int>(i));
    if (!fresh) {
      const FigureJoint& first = f.joints[it->second];
      f.emit("name.duplicate", j.where,
             "joint name '" + j.name + "' is already used by the joint at line " + std::to_string(first.where.line) +
                 "; each joint of a humanoid needs its own name",
             node);
      continue;
    }
    if (!j.standard.empty()) {
      auto [st, freshStd] = firstByStandard.emplace(j.standard, static_cast<int>(i));
      if (!freshStd && !j.placeholder.empty())
        f.emit("name.duplicate", j.where,
               "bone '" + j.name + "' is x3d2ogre's name for a second joint named '" + f.joints[st->second].name +
                   "' (line " + std::to_string(f.joints[st->second].where.line) +
                   "); each joint of a humanoid needs its own name",
               node);
      else if (!freshStd)
        f.emit("name.duplicate", j.where,
               "'" + j.name + "' and '" + f.joints[st->second].name + "' (line " +
                   std::to_string(f.joints[st->second].where.line) + ") both name the standard joint '" + j.standard +
                   "'; keep one",
               node);
    }
  }
}

}  // namespace hanim::validate
