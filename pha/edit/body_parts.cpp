#include "pha/edit/body_parts.h"

#include <algorithm>
#include <sstream>

namespace hanim::pha::edit {

namespace {

std::vector<std::string> words(std::string_view s) {
  std::istringstream in{std::string(s)};
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  std::sort(w.begin(), w.end());
  return w;
}

}  // namespace

const std::vector<BodyPart>& bodyParts() {
  static const std::vector<BodyPart> parts = {
      {"left foot", "l_talocrural"},
      {"right foot", "r_talocrural"},
      {"left leg", "l_hip"},
      {"right leg", "r_hip"},
      {"left arm", "l_shoulder"},
      {"right arm", "r_shoulder"},
      {"arms", "l_shoulder r_shoulder"},
      {"trunk", "vl5"},
      {"head", "skullbase"},
  };
  return parts;
}

std::string laneName(std::string_view joints) {
  const std::vector<std::string> w = words(joints);
  if (w.empty()) return "whole body";
  for (const BodyPart& p : bodyParts())
    if (words(p.joints) == w) return p.name;
  return std::string(joints);
}

}  // namespace hanim::pha::edit
