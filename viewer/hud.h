// The HUD text (top left of the 3D view) and the key help (H), as plain strings so that tests can
// read what the user sees.
#pragma once

#include "viewer/animation_source.h"
#include "viewer/playback_clock.h"

#include <string>

namespace hanim::viewer {

/// Lines: program and procedure; clip and call path; tick and time / length; speed, direction,
/// pause; blend mode, interpolation, transitions on/off; the transition in progress; then
/// `status` (the last key's effect) and `error` (a failed reload's diagnostic) when not empty.
std::string formatHud(const HudInfo& info, const PlaybackClock& clock, const PlaySettings& settings,
                      const std::string& status, const std::string& error);

/// The key help shown by H (docs/viewer.md lists the same).
std::string keyHelpText();

}  // namespace hanim::viewer
