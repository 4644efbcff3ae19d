// The X display pha-view draws on, checked before VTK touches it, and X errors turned into one
// clear diagnostic. Debian's VTK 9.1 draws through X11/GLX only (viewers.md §1); a DISPLAY that
// cannot be opened makes it abort (or crash, with an interactor), and Xlib's default handlers end
// the process on a lost connection. Every such failure is reported as `[view.display]` with exit
// status 2 instead.
#pragma once

#include <string>

namespace hanim::viewer {

/// Exit status of every display failure (the environment cannot give what was asked, like an
/// unreadable input).
inline constexpr int kDisplayExitStatus = 2;

/// "" when DISPLAY names an X server that can be opened and offers GLX with an RGBA visual with a
/// depth buffer (what vtkXOpenGLRenderWindow asks for); otherwise what is wrong, in words
/// ("cannot open the X display ':99'", "the X display ':5' has no GLX extension", ...). Opens
/// and closes its own connection.
std::string displayProblem();

/// The one-line message of a display failure: `PROGRAM: error: WHAT; HINT [view.display]`, with
/// the hint that fits (`offscreen`: unset DISPLAY so that a private Xvfb is started, or use
/// xvfb-run -a; interactive: use --offscreen, or xvfb-run -a).
std::string displayFailureMessage(const std::string& program, const std::string& what, bool offscreen);

/// Installs process-wide Xlib handlers: an X protocol error (BadMatch, a missing visual, ...)
/// and a lost connection to the X server print displayFailureMessage() with Xlib's description
/// of the error on stderr and end the process with kDisplayExitStatus, never with a signal or
/// silently. VTK's own temporary handlers (while it creates an OpenGL context) still take
/// precedence while they are installed.
void installXErrorHandlers(const std::string& program, bool offscreen);

}  // namespace hanim::viewer
