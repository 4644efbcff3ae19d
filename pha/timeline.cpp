#include "pha/timeline.h"

#include <algorithm>

namespace hanim::pha {

const char* originName(TransitionOrigin origin) {
  switch (origin) {
    case TransitionOrigin::Given:
      return "given";
    case TransitionOrigin::Auto:
      return "auto";
    case TransitionOrigin::None:
      return "none";
    case TransitionOrigin::Clamped:
      return "clamped";
  }
  return "auto";
}

std::vector<std::string> Timeline::pathOf(const ClipInstance& instance) const {
  std::vector<std::string> r;
  for (uint32_t n = instance.path; n != kNone; n = paths[n].parent) r.push_back(procedures[paths[n].procedure]);
  std::reverse(r.begin(), r.end());
  return r;
}

std::vector<uint32_t> Timeline::pathNodesOf(const ClipInstance& instance) const {
  std::vector<uint32_t> r;
  for (uint32_t n = instance.path; n != kNone; n = paths[n].parent) r.push_back(n);
  std::reverse(r.begin(), r.end());
  return r;
}

std::string Timeline::argumentsText(uint32_t node) const {
  std::string r;
  if (node >= paths.size() || paths[node].args == kNone) return r;
  for (const auto& [name, value] : arguments[paths[node].args])
    r += (r.empty() ? "" : ", ") + name + "=" + value.shown();
  return r;
}

}  // namespace hanim::pha
