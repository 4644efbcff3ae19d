#include "viewer/hud.h"

#include <cstdio>

namespace hanim::viewer {

namespace {
std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
const char* modeName(int m) {
  switch (m) {
    case 1:
      return "1 (end of first clip)";
    case 2:
      return "2 (across the joint)";
    case 3:
      return "3 (insertion)";
    default:
      return "?";
  }
}
}  // namespace

std::string formatHud(const HudInfo& info, const PlaybackClock& clock, const PlaySettings& settings,
                      const std::string& status, const std::string& error) {
  std::string s;
  s += "Program: " + (info.program.empty() ? std::string("(none)") : info.program);
  if (!info.procedure.empty()) s += "   procedure " + info.procedure;
  s += "\nClip: " + (info.clip.empty() ? std::string("-") : info.clip);
  if (!info.path.empty()) {
    s += "   path ";
    for (size_t i = 0; i < info.path.size(); ++i) s += (i ? " > " : "") + info.path[i];
  }
  s += "\n";
  if (info.tickLength > 0.0) s += fmt("Tick %.2f   ", info.tick);
  s += fmt("Time %.2f / %.2f s", clock.time(), clock.length());
  if (clock.from() > 0.0 || clock.to() < clock.length()) s += fmt("   fragment [%.2f, %.2f]", clock.from(), clock.to());
  s += fmt("\nSpeed x%.3g", clock.speed());
  s += clock.backwards() ? "  backwards" : "  forwards";
  if (clock.paused()) s += "  PAUSED";
  s += std::string("\nBlend mode ") + modeName(settings.blendMode) + "   Interpolation " +
       settings.interpolation.label() + "   Transitions " + (settings.transitions ? "on" : "off");
  s += "\nTransition: " + (info.transition.empty() ? std::string("-") : info.transition);
  if (!status.empty()) s += "\n" + status;
  if (!error.empty()) s += "\nRELOAD FAILED (keeping the last good program):\n" + error;
  s += "\nH: help";
  return s;
}

std::string keyHelpText() {
  return "Keys\n"
         "B / V        faster / slower (x1.25 / /1.25)\n"
         "P            pause / resume\n"
         "Space        restart (start of the play range)\n"
         "R            play backwards / forwards\n"
         ", / .        one frame back / forward (when paused)\n"
         "I            next interpolation (LERP/SLERP x linear/spline)\n"
         "M            next blend mode (1, 2, 3)\n"
         "T            transitions on / off\n"
         "Left / Right camera around the figures (10 deg)\n"
         "Up / Down    camera nearer / farther (x1.1)\n"
         "PgUp / PgDn  camera up / down\n"
         "J / L        turn the models about Y (15 deg)\n"
         "K / O        turn the models about X (15 deg)\n"
         "S            screenshot (pha-view-NNN.png)\n"
         "F            camera follows the figures on / off\n"
         "H            this help       Esc / Q  quit\n"
         "Mouse: left drag orbit, wheel / right drag zoom,\n"
         "middle drag pan; click the timeline to seek";
}

}  // namespace hanim::viewer
