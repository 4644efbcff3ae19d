// The viewer controller: a VTK window with the figures, ground, lights, HUD and timeline strip;
// the playback clock; key handling (R11.3 and the keys docs/viewer.md adds); live reload; capture.
//
// Tests drive it like a user: keys go in through handleKey() or as injected VTK key events
// (iren->SetKeyEventInformation + InvokeEvent(KeyPressEvent), which the viewer's interactor style
// forwards to handleKey), clicks through clickTimeline() or injected button events.
#pragma once

#include "core/diagnostics.h"
#include "viewer/animation_source.h"
#include "viewer/figure.h"
#include "viewer/file_watcher.h"
#include "viewer/playback_clock.h"
#include "viewer/timeline_strip.h"
#include "viewer/vertex_lighting.h"

#include <vtkActor.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace hanim::viewer {

/// A failed program load or link: `what()` is every diagnostic, formatted one per line.
class SourceError : public std::runtime_error {
 public:
  explicit SourceError(const Diagnostics& d) : std::runtime_error(d.format()), diagnostics(d) {}
  Diagnostics diagnostics;
};

/// Builds the animation a figure plays, with the given settings. Throws SourceError or
/// hanim::InputError when the program cannot be loaded or linked.
using SourceFactory = std::function<std::unique_ptr<AnimationSource>(const Figure&, const PlaySettings&)>;

struct ViewerOptions {
  int width = 1024, height = 768;  ///< window size in pixels
  bool offscreen = false;          ///< render into an off-screen buffer (still needs X, viewers.md §1)
  double frameSeconds = 1.0 / 30;  ///< the interactive timer period and the , / . step, seconds
  std::string title = "pha-view";
  /// Where figures are skinned. Gpu falls back to Cpu, per figure, when the OpenGL limits do not
  /// allow it (see Viewer::notes()).
  SkinningMode skinning = SkinningMode::Gpu;
  /// How figures are lit (vertex_lighting.h); the ground, grid and overlays are not affected.
  Shading shading = Shading::Vertex;
  /// Draw into this window instead of one of the viewer's own: the vtkGenericOpenGLRenderWindow of
  /// a QVTKOpenGLNativeWidget (viewers.md "Qt 5 + VTK"). Its size is the widget's, so `width`,
  /// `height` (except for the key help's font size), `offscreen` and `title` are not used; the
  /// program that owns the widget drives the viewer (tick, handleKey) instead of run(), and Esc/Q
  /// do not quit. Before each of the window's renders, whoever starts it (the widget's paint, the
  /// interactor's camera moves), the viewer lays the overlays out for the window's size and sets
  /// the clipping range and the ground's colour, as render() does.
  vtkSmartPointer<vtkRenderWindow> window;
  /// The interactor of `window` (the widget's QVTKInteractor), given with it; the viewer sets its
  /// interactor style. Null with `window` = one of the viewer's own.
  vtkSmartPointer<vtkRenderWindowInteractor> interactor;
  /// The timeline strip under the 3D view (TimelineStrip); false = none, the 3D view and the HUD
  /// panel reach the bottom of the window and clickTimeline() seeks nowhere.
  bool timelineStrip = true;
};

/// An RGB image, rows from the top.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  ///< width * height * 3 bytes
  const uint8_t* at(int x, int y) const { return &rgb[(size_t(y) * size_t(width) + size_t(x)) * 3]; }
};

/// A pixel rectangle, top-left origin, inclusive; empty when x0 > x1.
struct PixelBox {
  int x0 = 1, y0 = 1, x1 = 0, y1 = 0;
  bool empty() const { return x0 > x1 || y0 > y1; }
};

/// Wall-clock milliseconds of the last frame's phases.
struct FrameTimes {
  double pose = 0.0;    ///< sampling + blending + forward kinematics + skinning matrices, all figures
  double skin = 0.0;    ///< CPU skinning into the drawn arrays / GPU: bone uniforms and bounds, all figures
  double render = 0.0;  ///< Render() until the GPU finished (WaitForCompletion)
  /// Process CPU time of that render, all threads (llvmpipe rasterises in this process's
  /// threads): on a contended machine this, not the wall time, shows the work done.
  double renderCpu = 0.0;
};

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& options);
  const ViewerOptions& options() const { return options_; }
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Adds a figure; figures stand side by side along X, 1.3 x the widest figure apart, centred
  /// on the origin. With ViewerOptions::skinning Gpu it is switched to GPU skinning when it fits
  /// (else a line in notes() says why it stays on the CPU).
  void addFigure(std::unique_ptr<Figure> figure);
  /// Things worth telling the user that are not errors (a figure kept on CPU skinning).
  const std::vector<std::string>& notes() const { return notes_; }
  /// GL_MAX_VERTEX_UNIFORM_COMPONENTS as read when the first figure was added for GPU skinning
  /// (-1 when it was not read).
  int maxVertexUniforms() const { return maxVertexUniforms_; }
  size_t figureCount() const { return figures_.size(); }
  Figure& figure(size_t i) { return *figures_[i]; }
  const Figure& figure(size_t i) const { return *figures_[i]; }

  /// Sets how sources are made and builds every figure's source now (throws what the factory
  /// throws). The clock takes the longest source's length; the watcher watches their files.
  void setSourceFactory(SourceFactory factory);
  const PlaySettings& settings() const { return settings_; }
  /// Applies settings to every source (reconfigure); on failure keeps the old ones and shows the
  /// error.
  void setSettings(const PlaySettings& settings);

  PlaybackClock& clock() { return clock_; }
  const PlaybackClock& clock() const { return clock_; }

  /// Points the camera at the figures' bind-pose bounds from the front (+Z, the humanoids face
  /// +Z, R3.1), a little above their middle, at the distance that fits them with 15 % margin in a
  /// 30 degree view angle.
  void frameCamera();

  /// Poses and skins every figure at the clock's time and refreshes HUD and timeline cursor.
  void updateFrame();
  /// Renders the window (and waits for the GPU, so FrameTimes::render is honest). Sets the
  /// ground's colour first: its lit colour for the current camera and lights (prepareRender).
  void render();
  /// What render() does before the window renders: lays the overlays out again when the window's
  /// size changed (in a ViewerOptions::window also framing the camera again, frameCamera), resets
  /// the camera's clipping range and sets the ground's lit colour.
  void prepareRender();
  /// One interactive step: advance the clock by `wallSeconds`, poll for reload once per second
  /// of wall time, update (the HUD text at most every 100 ms of wall time), render.
  void tick(double wallSeconds);

  /// A key by its VTK/X11 keysym ("b", "space", "Left", "Prior", "comma", ...; letters in either
  /// case). Returns false for keys the viewer does not use. See keyHelpText().
  bool handleKey(const std::string& keysym);
  /// A left click at display position (x, y), VTK convention (origin bottom left). Inside the
  /// timeline strip it seeks to the time under x and returns true.
  bool clickTimeline(int x, int y);

  /// Reloads when a watched file changed since the last check. Returns true when a reload was
  /// tried. On failure the old sources keep playing and errorText() holds the diagnostic.
  bool reloadIfChanged();
  /// Rebuilds every source now (same rules as reloadIfChanged). Returns true on success.
  bool reload();
  const std::string& errorText() const { return error_; }
  const std::string& statusText() const { return status_; }
  /// The HUD text (formatHud), before it is wrapped to the panel.
  std::string hudText() const;
  bool helpVisible() const { return helpVisible_; }
  /// Key F: whether the camera follows the figures' root motion horizontally (default on), so a
  /// figure walking five strides stays in view.
  bool following() const { return follow_; }
  /// Shows or hides the HUD text and the timeline strip (both shown by default).
  void setOverlaysVisible(bool visible);
  /// The strip's height as a fraction of the window: TimelineStrip::kHeight, or 0 without one
  /// (ViewerOptions::timelineStrip).
  double stripHeight() const { return stripHeight_; }
  double modelYaw() const { return yaw_; }
  double modelPitch() const { return pitch_; }
  const TimelineStrip& timeline() const { return strip_; }

  /// Renders and reads the window back.
  Image capture();
  /// Renders and writes a PNG atomically (without `overwrite` an existing file is an error).
  void writeScreenshot(const std::string& path, bool overwrite);
  /// Encodes an image as PNG bytes.
  static std::string encodePng(const Image& image);

  /// The pixel box (in capture() coordinates) of every skinned vertex projected through the
  /// current camera: where the figures must appear.
  PixelBox projectedFigureBox();
  /// The 3D view's pixel rectangle in capture() coordinates (right of the HUD panel, above the
  /// strip).
  PixelBox viewBox() const;
  /// The HUD panel's pixel rectangle in capture() coordinates (left of the 3D view, above the
  /// strip): kHudColumns (34) characters of the HUD font wide, at most 40 % of the window.
  PixelBox hudPanelBox() const;
  /// Where the HUD text is drawn (renders first), capture() coordinates.
  PixelBox hudTextBox();
  /// The HUD text as drawn: hudText() wrapped to the panel's width (as of the last update).
  std::string hudShownText() const;
  /// Characters per HUD line in the panel.
  size_t hudColumns() const { return hudColumns_; }

  /// Runs the interactive loop until the window is closed or Esc/Q is pressed.
  void run();

  const FrameTimes& frameTimes() const { return times_; }
  vtkRenderWindow* window() const { return window_; }
  vtkRenderWindowInteractor* interactor() const { return interactor_; }
  vtkRenderer* renderer() const { return renderer_; }
  /// The ground plane is drawn unlit with the colour VTK's lighting would give it (set in
  /// render(): it is flat and the lights are directional without specular, so that colour is
  /// uniform). `true` draws it with VTK's per-fragment lighting instead: the reference the tests
  /// compare with, ~3.5 ms a frame slower on llvmpipe.
  void setGroundShaderLit(bool on);
  vtkActor* ground() const { return ground_; }

  /// The folder and prefix of S screenshots (default: current folder, "pha-view").
  void setScreenshotPrefix(const std::string& prefix) { screenshotPrefix_ = prefix; }
  /// Path of the last S screenshot ("" when none).
  const std::string& lastScreenshot() const { return lastScreenshot_; }

 private:
  void placeFigures();
  void followFigures();      // key F's camera move with the figures' root motion since the last one
  bool relayoutIfResized();  // overlays (and, in a widget's window, the camera) for a new window size
  void layoutOverlays();
  void lightGround();
  void rebuildTimeline();
  void refreshClockLength();
  void applySettings(const PlaySettings& s, const std::string& what);

  ViewerOptions options_;
  double stripHeight_ = TimelineStrip::kHeight;
  unsigned long prepareObserver_ = 0;  // the window's StartEvent observer (external windows)
  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkRenderWindowInteractor> interactor_;
  vtkSmartPointer<vtkRenderer> hudPanel_;
  vtkSmartPointer<vtkTextActor> hud_, help_;
  double panelFraction_ = 0.0;  // HUD panel width / window width
  size_t hudColumns_ = 34;
  int layoutSize_[2] = {0, 0};  // the window size the overlays were laid out for
  vtkSmartPointer<vtkActor> ground_;
  bool groundShaderLit_ = false;
  TimelineStrip strip_;
  std::vector<std::unique_ptr<Figure>> figures_;
  SourceFactory factory_;
  PlaySettings settings_;
  PlaybackClock clock_;
  FileWatcher watcher_;
  double sincePoll_ = 0.0;
  std::string status_, error_;
  bool helpVisible_ = false;
  double yaw_ = 0.0, pitch_ = 0.0;
  bool follow_ = true;
  glm::vec3 followRef_{0.0f};  // root centroid the camera was last placed for
  glm::vec3 rootCentroid() const;
  FrameTimes times_;
  std::vector<std::string> notes_;
  bool throttleHud_ = false;  // set during tick(): HUD text refreshed at most every 100 ms
  std::string hudShown_;      // the text the HUD actor holds
  std::chrono::steady_clock::time_point hudShownAt_{};
  int maxVertexUniforms_ = -1;  // GL_MAX_VERTEX_UNIFORM_COMPONENTS, read once
  std::string screenshotPrefix_ = "pha-view";
  std::string lastScreenshot_;
  int screenshotCounter_ = 0;
};

}  // namespace hanim::viewer
