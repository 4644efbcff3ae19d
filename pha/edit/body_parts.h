// Named body-part groups for the branches of a parallel (pha-spec §9: a branch drives the joints
// it names and every joint below them). The editor offers them as presets for a branch's
// `joints` and names a timeline lane after the preset its branch uses.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hanim::pha::edit {

struct BodyPart {
  std::string name;    ///< "left foot", "arms", ...
  std::string joints;  ///< the `joints` value it writes: H-Anim 2.0 joint names, space-separated
};

/// The presets, in the order the editor lists them: left foot (l_talocrural), right foot
/// (r_talocrural), left leg (l_hip), right leg (r_hip), left arm (l_shoulder), right arm
/// (r_shoulder), arms (l_shoulder r_shoulder), trunk (vl5: the spine and everything above it),
/// head (skullbase).
const std::vector<BodyPart>& bodyParts();

/// The name of the lane a branch with this `joints` value plays in: the preset's name when the
/// value names the same joints as a preset (in any order and spacing), "whole body" when empty,
/// else the value itself.
std::string laneName(std::string_view joints);

}  // namespace hanim::pha::edit
