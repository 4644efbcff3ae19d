#include "viewer/x_display.h"

#include "core/diagnostics.h"

#include <GL/glx.h>
#include <X11/Xlib.h>

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace hanim::viewer {

namespace {

std::string displayName() {
  const char* d = std::getenv("DISPLAY");
  return d ? d : "";
}

// What vtkXOpenGLRenderWindow asks glXChooseFBConfig for (VTK 9.1), without the optional
// alpha, stencil and multisample parts; tried double-buffered first, then single-buffered.
bool hasDrawableConfig(Display* dpy) {
  for (const int doubleBuffer : {True, False}) {
    const int attributes[] = {GLX_DRAWABLE_TYPE,
                              GLX_WINDOW_BIT,
                              GLX_RENDER_TYPE,
                              GLX_RGBA_BIT,
                              GLX_RED_SIZE,
                              1,
                              GLX_GREEN_SIZE,
                              1,
                              GLX_BLUE_SIZE,
                              1,
                              GLX_DEPTH_SIZE,
                              1,
                              GLX_DOUBLEBUFFER,
                              doubleBuffer,
                              None};
    int n = 0;
    GLXFBConfig* configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), attributes, &n);
    bool found = false;
    for (int i = 0; i < n && !found; ++i)
      if (XVisualInfo* v = glXGetVisualFromFBConfig(dpy, configs[i])) {
        found = true;
        XFree(v);
      }
    if (configs) XFree(configs);
    if (found) return true;
  }
  return false;
}

// The handlers' context: set once by installXErrorHandlers.
std::string g_program = "pha-view";
bool g_offscreen = false;
std::atomic<bool> g_failing{false};

[[noreturn]] void fail(const std::string& what) {
  // A second failure while exiting (a destructor that talks to the dead server) ends at once.
  if (g_failing.exchange(true)) ::_exit(kDisplayExitStatus);
  std::fputs((displayFailureMessage(g_program, what, g_offscreen) + "\n").c_str(), stderr);
  std::fflush(stderr);
  std::exit(kDisplayExitStatus);
}

int onXError(Display* dpy, XErrorEvent* e) {
  char text[256] = "";
  XGetErrorText(dpy, e->error_code, text, sizeof text);
  char what[512];
  std::snprintf(what, sizeof what, "X error from the display '%s': %s (request %d.%d)", displayName().c_str(), text,
                int(e->request_code), int(e->minor_code));
  fail(what);
}

int onXIOError(Display*) { fail("lost the connection to the X display '" + displayName() + "'"); }

}  // namespace

std::string displayProblem() {
  const std::string name = displayName();
  if (name.empty()) return "no X display (DISPLAY is not set)";
  Display* dpy = XOpenDisplay(nullptr);
  if (!dpy) return "cannot open the X display '" + name + "'";
  std::string problem;
  int errorBase = 0, eventBase = 0, major = 0, minor = 0;
  if (!glXQueryExtension(dpy, &errorBase, &eventBase))
    problem = "the X display '" + name + "' has no GLX extension (OpenGL cannot draw on it)";
  else if (!glXQueryVersion(dpy, &major, &minor) || major < 1 || (major == 1 && minor < 3))
    problem = "the X display '" + name + "' has GLX " + std::to_string(major) + "." + std::to_string(minor) +
              "; OpenGL drawing needs GLX 1.3";
  else if (!hasDrawableConfig(dpy))
    problem = "the X display '" + name + "' offers no GLX visual with RGB colour and a depth buffer";
  XCloseDisplay(dpy);
  return problem;
}

std::string displayFailureMessage(const std::string& program, const std::string& what, bool offscreen) {
  Diagnostic d;
  d.severity = Severity::Error;
  d.rule = "view.display";
  d.message = what + (offscreen ? "; for pictures without a display unset DISPLAY (pha-view then starts its own Xvfb), "
                                  "or run under xvfb-run -a"
                                : "; use --offscreen with --screenshot or --frames, or run under xvfb-run -a");
  checkRuleId(d.rule);
  return program + ": " + d.format();
}

void installXErrorHandlers(const std::string& program, bool offscreen) {
  g_program = program;
  g_offscreen = offscreen;
  XSetErrorHandler(onXError);
  XSetIOErrorHandler(onXIOError);
}

}  // namespace hanim::viewer
