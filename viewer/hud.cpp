#include "viewer/hud.h"

#include <algorithm>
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
  if (!info.procedure.empty()) s += "\nProcedure: " + info.procedure;
  s += fmt("\nTime %.2f / %.2f s", clock.time(), clock.length());
  if (info.tickLength > 0.0) s += fmt("   Tick %.2f", info.tick);
  if (clock.from() > 0.0 || clock.to() < clock.length())
    s += fmt("\nFragment [%.2f, %.2f] s", clock.from(), clock.to());
  s += fmt("\nSpeed x%.3g", clock.speed());
  s += clock.backwards() ? "  backwards" : "  forwards";
  if (clock.paused()) s += "  PAUSED";
  s += std::string("\nBlend mode ") + modeName(settings.blendMode);
  s += "\nInterpolation " + settings.interpolation.label();
  s += std::string("\nTransitions ") + (settings.transitions ? "on" : "off");
  auto pathText = [](const std::vector<std::string>& path) {
    std::string p;
    for (size_t i = 0; i < path.size(); ++i) p += (i ? " > " : "") + path[i];
    return p;
  };
  const bool branches = !info.playing.empty() && info.playing[0].branch > 0;
  if (info.playing.empty()) {
    s += "\nClip: -";
  } else if (!branches) {
    s += "\nClip: " + info.playing[0].clip;
    if (!info.playing[0].path.empty()) s += "\n  path " + pathText(info.playing[0].path);
  } else {
    // the call path the branches share (the procedure with the parallel)
    std::vector<std::string> common = info.playing[0].path;
    for (const HudClip& c : info.playing) {
      size_t n = 0;
      while (n < common.size() && n < c.path.size() && common[n] == c.path[n]) ++n;
      common.resize(n);
    }
    s += "\nParallel: " + std::to_string(info.playing.size()) + " branches";
    if (!common.empty()) s += "\n  path " + pathText(common);
    for (const HudClip& c : info.playing) {
      const size_t dot = c.clip.rfind('.');
      s += "\nBranch " + std::to_string(c.branch) + ": " + (dot == std::string::npos ? c.clip : c.clip.substr(dot + 1));
      if (c.held) s += " (held)";
      s += "  [" + (c.joints.empty() ? std::string("all joints") : c.joints) + "]";
    }
  }
  if (info.transitions.empty()) s += "\nTransition: -";
  for (const std::string& t : info.transitions) s += "\nTransition: " + t;
  if (!status.empty()) s += "\n" + status;
  if (!error.empty()) s += "\nRELOAD FAILED (keeping the last good program):\n" + error;
  s += "\nH: help";
  return s;
}

std::string wrapText(const std::string& text, size_t columns) {
  columns = std::max<size_t>(columns, 8);
  std::string out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    bool first = true;
    while (true) {
      const std::string indent = first ? "" : "    ";
      const size_t room = columns - indent.size();
      if (line.size() <= room) {
        out += indent + line;
        break;
      }
      // the last space that leaves a line of at most `room` characters, unless that fills less
      // than half of it and a long name goes on: then after the name's last '/' that fits,
      // else its last '.' (without a space: else its last '_'); else a hard break
      size_t cut = line.rfind(' ', room);
      if (cut == std::string::npos || cut == 0 || cut < room / 2) {
        const bool noSpace = cut == std::string::npos || cut == 0;
        size_t mark = std::string::npos;  // between a path's folders, a name's parts, else inside a part
        for (const char c : {'/', '.', '_'})
          if ((mark == std::string::npos || mark == 0) && (c != '_' || noSpace)) mark = line.find_last_of(c, room - 1);
        if (mark != std::string::npos && mark > 0 && (cut == std::string::npos || cut == 0 || mark > cut))
          cut = mark + 1;
        else if (cut == std::string::npos || cut == 0)
          cut = room;
      }
      size_t keep = cut;  // no spaces left at the end of a line
      while (keep > 0 && line[keep - 1] == ' ') --keep;
      out += indent + line.substr(0, keep) + "\n";
      line = line.substr(cut);
      while (!line.empty() && line[0] == ' ') line.erase(0, 1);
      first = false;
      if (line.empty()) {
        out.pop_back();
        break;
      }
    }
    if (end == text.size()) break;
    out += "\n";
    start = end + 1;
  }
  return out;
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
