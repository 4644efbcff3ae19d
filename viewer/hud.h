// The HUD text (top left of the 3D view) and the key help (H), as plain strings so that tests can
// read what the user sees.
#pragma once

#include "viewer/animation_source.h"
#include "viewer/playback_clock.h"

#include <string>

namespace hanim::viewer {

/// Lines: program; procedure; time / length and tick; the fragment; speed, direction, pause;
/// blend mode; interpolation; transitions on/off; the clip playing and its call path, or inside a
/// parallel the path the branches share and one line per branch (`Branch N: CLIP  [JOINTS]`,
/// "(held)" once a branch has ended); one line per transition in progress; then `status` (the
/// last key's effect) and `error` (a failed reload's diagnostic) when not empty.
std::string formatHud(const HudInfo& info, const PlaybackClock& clock, const PlaySettings& settings,
                      const std::string& status, const std::string& error);

/// `text` with every line longer than `columns` (at least 8) characters broken at its last space
/// that fits; when there is none, or it fills less than half the line and a long name follows,
/// after the name's last '/' that fits, else its last '.' (and, in a line without a space that
/// fits, its last '_'); else after `columns` characters. Continuation lines are indented by 4
/// spaces. Lines that fit are kept as they are.
std::string wrapText(const std::string& text, size_t columns);

/// The key help shown by H (docs/viewer.md lists the same).
std::string keyHelpText();

}  // namespace hanim::viewer
