// The DEF convention of R3.4: DEF = prefix + name, one prefix for every joint of a humanoid,
// `hanim_` when the file has one humanoid. A DEF that ends in another standard joint's name is
// reported as such (JoeKick's l_sternoclavicular named l_acromioclavicular; WinterAndSpringTest's
// right leg DEF'd r_* but named l_*).
#include "converters/validator/figure.h"

#include "core/hanim_tables.h"

#include <map>

namespace hanim::validate {

namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The longest standard joint name the DEF ends with, as a whole `_`-separated word.
std::string standardNameInDef(const std::string& def) {
  std::string best;
  for (const JointInfo& j : standardJoints()) {
    const std::string n = j.name;
    if (endsWith(def, n) && (def.size() == n.size() || def[def.size() - n.size() - 1] == '_') && n.size() > best.size())
      best = n;
  }
  return best;
}

std::string swapSide(const std::string& n) {
  if (n.rfind("l_", 0) == 0) return "r_" + n.substr(2);
  if (n.rfind("r_", 0) == 0) return "l_" + n.substr(2);
  return n;
}

}  // namespace

std::string defPrefix(const std::string& def, const std::string& name) {
  return endsWith(def, name) ? def.substr(0, def.size() - name.size()) : std::string();
}

std::string commonDefPrefix(const Figure& f) {
  std::map<std::string, int> count;
  std::vector<std::string> order;
  for (const FigureJoint& j : f.joints) {
    if (j.def.empty() || j.name.empty() || !endsWith(j.def, j.name)) continue;
    const std::string p = defPrefix(j.def, j.name);
    if (p.empty()) continue;
    if (count[p]++ == 0) order.push_back(p);
  }
  std::string best;
  int n = 0;
  for (const std::string& p : order)  // the most used prefix; at a tie the first in document order
    if (count[p] > n) n = count[p], best = p;
  return best;
}

void checkDefs(const Figure& f, bool oneHumanoid) {
  const std::string common = commonDefPrefix(f);
  for (const FigureJoint& j : f.joints) {
    const std::string node = Figure::nodeOf(j);
    if (j.def.empty()) {
      if (!j.name.empty())
        f.emit("def.missing", j.where,
               "joint '" + j.name + "' has no DEF; ROUTEs cannot reach it (R3.4: DEF='" +
                   (common.empty() ? "hanim_" : common) + j.name + "')",
               node, (common.empty() ? "hanim_" : common) + j.name);
      continue;
    }
    if (j.name.empty()) continue;  // name.missing says it
    const std::string inDef = standardNameInDef(j.def);
    const std::string named = j.standard.empty() ? j.name : j.standard;
    if (!inDef.empty() && inDef != named && inDef != j.name && !endsWith(j.def, "_" + j.name)) {
      if (swapSide(inDef) == named)
        f.emit("name.side", j.where,
               "joint '" + j.name + "' is DEF'd '" + j.def + "', which names the " +
                   (inDef[0] == 'l' ? "left" : "right") + " joint '" + inDef +
                   "': left and right are swapped in the name or the DEF (R3.1)",
               node, inDef);
      else
        f.emit("def.other-joint", j.where,
               "joint '" + j.name + "' is DEF'd '" + j.def + "', which names the standard joint '" + inDef +
                   "'; the name or the DEF is wrong (R3.4)",
               node, inDef);
      continue;
    }
    // An alias whose DEF already carries the 2.0 name (hanim_vl1 named v11): name.alias says it.
    const std::string defName = endsWith(j.def, j.name)                              ? j.name
                                : !j.standard.empty() && endsWith(j.def, j.standard) ? j.standard
                                                                                     : "";
    if (defName.empty()) {
      f.emit("def.name", j.where,
             "DEF '" + j.def + "' of joint '" + j.name + "' is not a prefix followed by the name (R3.4: DEF='" +
                 (common.empty() ? "hanim_" : common) + j.name + "')",
             node, (common.empty() ? "hanim_" : common) + j.name);
      continue;
    }
    const std::string p = defPrefix(j.def, defName);
    if (p.empty())
      f.emit(
          "def.prefix", j.where,
          "DEF '" + j.def + "' has no prefix; R3.4 wants DEF='" + (common.empty() ? "hanim_" : common) + j.name + "'",
          node, (common.empty() ? "hanim_" : common) + j.name);
    else if (p != common)
      f.emit("def.prefix", j.where,
             "DEF '" + j.def + "' uses the prefix '" + p + "' but the humanoid's joints use '" + common +
                 "'; one prefix for all joints (R3.4): DEF='" + common + j.name + "'",
             node, common + j.name);
  }
  if (oneHumanoid && !common.empty() && common != "hanim_")
    f.emit("def.hanim", f.where,
           "the joints' DEF prefix is '" + common + "'; with one humanoid in the file R3.4 recommends 'hanim_'", {},
           "hanim_");
}

}  // namespace hanim::validate
