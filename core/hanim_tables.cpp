#include "core/hanim_tables.h"

#include <algorithm>
#include <set>
#include <unordered_map>

namespace hanim {

const std::vector<JointInfo>& standardJoints() {
  static const std::vector<JointInfo> joints = {
#include "core/hanim_joints.inc"
  };
  return joints;
}

const std::vector<SiteInfo>& standardSites() {
  static const std::vector<SiteInfo> sites = {
#include "core/hanim_sites.inc"
  };
  return sites;
}

namespace {

template <class T>
const std::unordered_map<std::string_view, const T*>& indexOf(const std::vector<T>& v) {
  static const std::unordered_map<std::string_view, const T*> m = [&] {
    std::unordered_map<std::string_view, const T*> r;
    for (const T& x : v) r.emplace(x.name, &x);
    return r;
  }();
  return m;
}

const std::unordered_map<std::string, Alias>& aliasMap() {
  static const std::unordered_map<std::string, Alias> m = [] {
    std::unordered_map<std::string, Alias> r;
    for (const JointInfo& j : standardJoints()) {
      if (*j.hanim1Name) r.emplace(j.hanim1Name, Alias{j.name, AliasKind::Hanim1});
      if (*j.loa123FigureName) r.emplace(j.loa123FigureName, Alias{j.name, AliasKind::Loa123Figure});
    }
    // The X3DUOM lists the 1.x foot alias "metatarsal" only for the right side (hanim.md §2.4).
    r.emplace("l_metatarsal", Alias{"l_tarsal_distal_interphalangeal_2", AliasKind::Hanim1});
    for (int i = 1; i <= 5; ++i)
      r.emplace("v1" + std::to_string(i), Alias{"vl" + std::to_string(i), AliasKind::DigitOne});
    // Spellings the X3DUOM/Schematron flag as aliases (hanim.md §2.4, §10).
    r.emplace("SIJ", Alias{"sacroiliac", AliasKind::Spelling});
    r.emplace("SI joint", Alias{"sacroiliac", AliasKind::Spelling});
    for (const char* side : {"l_", "r_"}) {
      const std::string s = side;
      r.emplace(s + "calcaneuscuboid", Alias{s + "calcaneocuboid", AliasKind::Spelling});
      r.emplace(s + "talocalcaneal", Alias{s + "talocalcaneonavicular", AliasKind::Spelling});
      r.emplace(s + "cuneonavicular", Alias{s + "cuneonavicular_2", AliasKind::Spelling});
      r.emplace(s + "tarsal_proximal_interphalangeal",
                Alias{s + "tarsal_proximal_interphalangeal_2", AliasKind::Spelling});
      r.emplace(s + "tarsal_distal_interphalangeal", Alias{s + "tarsal_distal_interphalangeal_2", AliasKind::Spelling});
      r.emplace(s + "carpometacarpal", Alias{s + "carpometacarpal_2", AliasKind::Spelling});
      r.emplace(s + "metacarpophalangeal", Alias{s + "metacarpophalangeal_2", AliasKind::Spelling});
      r.emplace(s + "carpal_proximal_interphalangeal",
                Alias{s + "carpal_proximal_interphalangeal_2", AliasKind::Spelling});
      r.emplace(s + "carpal_distal_interphalangeal", Alias{s + "carpal_distal_interphalangeal_2", AliasKind::Spelling});
    }
    return r;
  }();
  return m;
}

}  // namespace

const JointInfo* findJoint(std::string_view name) {
  const auto& m = indexOf(standardJoints());
  auto it = m.find(name);
  return it == m.end() ? nullptr : it->second;
}

const SiteInfo* findSite(std::string_view name) {
  const auto& m = indexOf(standardSites());
  auto it = m.find(name);
  if (it != m.end()) return it->second;
  for (std::string_view suffix : {"_tip", "_view", "_pt"}) {
    if (name.size() > suffix.size() && name.substr(name.size() - suffix.size()) == suffix) {
      it = m.find(name.substr(0, name.size() - suffix.size()));
      if (it != m.end()) return it->second;
    }
  }
  return nullptr;
}

bool isStandardJoint(std::string_view name) { return findJoint(name) != nullptr; }

int jointLoa(std::string_view name) {
  const JointInfo* j = findJoint(name);
  return j ? j->loaMin : -1;
}

std::vector<const JointInfo*> jointsAtLoa(int loa) {
  std::vector<const JointInfo*> r;
  for (const JointInfo& j : standardJoints())
    if (j.loaMin <= loa) r.push_back(&j);
  return r;
}

std::optional<std::string> expectedParent(std::string_view joint, int loa) {
  const JointInfo* j = findJoint(joint);
  if (!j || loa < j->loaMin || loa < 0) return std::nullopt;
  if (loa >= 4) return std::string(j->parent);
  if (loa == 0) return std::string();  // only humanoid_root
  return std::string(j->parentAtLoa[loa - 1]);
}

std::optional<Alias> jointAlias(std::string_view name) {
  if (isStandardJoint(name)) return std::nullopt;
  const auto& m = aliasMap();
  auto it = m.find(std::string(name));
  if (it == m.end()) return std::nullopt;
  return it->second;
}

std::optional<PrefixedName> prefixedJointName(std::string_view name) {
  if (isStandardJoint(name) || jointAlias(name)) return std::nullopt;
  for (size_t u = name.find('_'); u != std::string_view::npos && u + 1 < name.size(); u = name.find('_', u + 1)) {
    const std::string_view prefix = name.substr(0, u + 1), plain = name.substr(u + 1);
    if (prefix == "x_") continue;
    if (isStandardJoint(plain)) return PrefixedName{std::string(prefix), std::string(plain), std::string(plain)};
    if (auto a = jointAlias(plain)) return PrefixedName{std::string(prefix), std::string(plain), a->standard};
  }
  return std::nullopt;
}

std::optional<std::string> standardJointName(std::string_view name) {
  if (isStandardJoint(name)) return std::string(name);
  if (auto a = jointAlias(name)) return a->standard;
  if (auto p = prefixedJointName(name)) return p->standard;
  return std::nullopt;
}

int claimedLoa(const std::vector<std::string>& jointNames) {
  std::set<std::string_view> present;
  int highest = -1;
  for (const std::string& n : jointNames)
    if (isStandardJoint(n)) {
      present.insert(n);
      highest = std::max(highest, jointLoa(n));
    }
  int complete = -1;
  for (int loa = 0; loa <= 4; ++loa) {
    const auto wanted = jointsAtLoa(loa);
    if (!std::all_of(wanted.begin(), wanted.end(), [&](const JointInfo* j) { return present.count(j->name) > 0; }))
      break;
    complete = loa;
  }
  return highest <= complete ? complete : -1;
}

}  // namespace hanim
