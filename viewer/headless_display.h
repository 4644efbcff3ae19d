// Debian's VTK renders through X11/GLX only, even off-screen (viewers.md §1): without an X
// display it aborts. For off-screen work (screenshots, frames, bench, tests) the viewer starts a
// private Xvfb when DISPLAY is not set, so a user needs no xvfb-run.
#pragma once

#include <string>

namespace hanim::viewer {

/// Makes sure DISPLAY names an X server: keeps a set DISPLAY; otherwise starts `Xvfb -displayfd`
/// (the server picks a free display number itself, so parallel runs cannot collide), sets
/// DISPLAY=":N" for this process and its children, and stops the server at exit. Returns "" on
/// success, else a message saying why there is no display (Xvfb not installed, failed to start).
std::string ensureDisplay();

}  // namespace hanim::viewer
