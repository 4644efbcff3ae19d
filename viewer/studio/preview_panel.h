// pha-studio's preview: the program being edited playing on the chosen models, drawn by pha-view's
// controller (viewer/viewer.h: the same player, keys and HUD) into a QVTKOpenGLNativeWidget. It
// plays the program from the editor's texts (a pha::RootFiles, e.g. a pha::OverlayFiles of the
// unsaved documents over the disk), follows every edit at once (setProgram), and is sought by the
// studio's timeline (seek, timeChanged).
#pragma once

#include "core/diagnostics.h"
#include "pha/root_files.h"
#include "viewer/animation_source.h"
#include "viewer/pha_source.h"
#include "viewer/skinning_mode.h"
#include "viewer/vertex_lighting.h"
#include "viewer/view_options.h"

#include <QElapsedTimer>
#include <QImage>
#include <QSize>
#include <QTimer>
#include <QWidget>

#include <memory>
#include <optional>
#include <string>
#include <vector>

class QVTKInteractorAdapter;
class QVTKOpenGLNativeWidget;

namespace hanim::viewer {
class Viewer;
}

namespace hanim::studio {

/// What the preview shows and how it plays: pha-view's model, blending and view options.
struct PreviewOptions {
  /// The figures, side by side: as pha-view's `--model` (OGRE .mesh.xml or .mesh, or an X3D
  /// humanoid, converted as pha-view converts it; viewer/model_loader.h loadAnyModel). At least one.
  std::vector<std::string> models;
  std::vector<std::string> resourceDirs;  ///< `--resources`: materials and skeletons
  std::string material;                   ///< `--material`: replaces every submesh's material; "" = their own
  /// The blending options the program plays with (pha-view's --weight, --slerp, --mode, ...; keys
  /// I, M and T change them).
  viewer::PlaySettings play;
  viewer::SkinningMode skinning = viewer::SkinningMode::Gpu;  ///< `--skinning`
  viewer::Shading shading = viewer::Shading::Vertex;          ///< `--shading`
  /// The viewer's own timeline strip under the 3D view; the studio has its own timeline, so it is
  /// off by default (the HUD stays).
  bool timelineStrip = false;
  /// The view's size until a layout gives it another (pixels).
  QSize size{800, 600};
};

/// The preview options of pha-view's merged settings (viewer/view_options.h mergeSettings: the
/// command line over pha.config.xml and resources.cfg, models found by name in the resource
/// folders): their models, resource folders, material and blending options.
PreviewOptions previewOptions(const viewer::ViewSettings& settings);

/// The preview panel. Needs an X display with GLX (Xvfb in tests; Qt's offscreen platform cannot
/// make the OpenGL context) and QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::
/// defaultFormat()) before the QApplication is made.
///
/// Playing: a QTimer ticks the viewer (Viewer::tick: the clock advanced by the wall time since the
/// last tick, at most 0.25 s) every 1/30 s while playing and shown, and the panel emits
/// timeChanged. Keys pressed on the panel or its view are the viewer's (docs/viewer.md "Keys": P
/// pause, Space restart, `,`/`.` frame steps while paused, Left/Right orbit, ...; Esc and Q do not
/// quit), as VTK's Qt interactor names them, which are the keysyms pha-view gets from X11.
class PreviewPanel : public QWidget {
  Q_OBJECT

 public:
  /// Loads the models and shows them in their bind pose, paused at 0 s, with no program. Throws
  /// hanim::InputError when a model cannot be loaded (as pha-view fails); the warnings of loading
  /// them (materials, textures) are modelReport().
  explicit PreviewPanel(const PreviewOptions& options, QWidget* parent = nullptr);
  ~PreviewPanel() override;

  /// Loads and links `spec` (its `files` and `cache` are replaced by `files` and the panel's
  /// cache) for every figure, and plays it from the current time (clamped to the new length).
  /// Clip files already read are not read again unless they changed (PhaSourceCache), so an edit
  /// costs its link and the rebinding of the clips it changes. On success returns true and
  /// diagnostics() holds the load's and link's warnings and notes. On failure the last good
  /// program keeps playing (the HUD shows the error, as after a failed live reload) and
  /// diagnostics() holds every diagnostic (FILE:LINE:COL). `files` null = the disk; not owned,
  /// must outlive the next setProgram (the viewer reads through it again when a watched file
  /// changes on disk).
  bool setProgram(const viewer::PhaProgramSpec& spec, const pha::RootFiles* files = nullptr);
  /// Whether a program is playing (a setProgram succeeded).
  bool hasProgram() const { return hasProgram_; }
  /// The diagnostics of the last setProgram.
  const Diagnostics& diagnostics() const { return diagnostics_; }
  /// The warnings of loading the models.
  const Diagnostics& modelReport() const { return modelReport_; }

  /// Moves to `seconds` (clamped to the play range) and redraws; emits timeChanged when the time
  /// moved.
  void seek(double seconds);
  /// The current time, seconds.
  double time() const;
  /// The program's length, seconds (1 without a program).
  double length() const;
  /// Starts or stops playing (the viewer's pause, key P); redraws.
  void setPlaying(bool playing);
  bool playing() const;

  /// The program playing as the viewer's strip draws it: every clip instance (start, end, label,
  /// row) and every transition window with its length as blended (an automatic one's computed
  /// length), in seconds, for the first figure; empty without a program.
  viewer::TimelineView timelineView() const;

  /// Applies new blending options to the program playing (as keys I, M, T do); on failure the old
  /// ones stay and the HUD shows the error.
  void setPlaySettings(const viewer::PlaySettings& settings);

  /// The frame at the current time as drawn in the view (QOpenGLWidget::grabFramebuffer), the
  /// view's size.
  QImage picture();
  /// The view: the QVTKOpenGLNativeWidget the viewer draws into.
  QVTKOpenGLNativeWidget* view() const { return view_; }
  /// The viewer (its clock, camera, HUD text, figures), for the studio's menus and for tests.
  viewer::Viewer& viewer() { return *viewer_; }
  /// The clip files and bindings kept across setProgram calls.
  const viewer::PhaSourceCache& cache() const { return *cache_; }

 signals:
  /// The time moved: a tick while playing, a seek, a key (restart, frame step), a click on the
  /// viewer's strip.
  void timeChanged(double seconds);
  /// Playing started or stopped (setPlaying, key P).
  void playingChanged(bool playing);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  /// The timer runs only while the panel is shown.
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;
  /// The view's key events are handled as the panel's (and go no further).
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void tick();
  void afterInteraction();  // a key or click went to the viewer: timer, redraw, signals
  void redraw();
  void syncTimer();

  QVTKOpenGLNativeWidget* view_ = nullptr;
  QVTKInteractorAdapter* keys_ = nullptr;  // Qt key events as VTK key events (VTK's own naming)
  std::unique_ptr<viewer::Viewer> viewer_;
  QTimer timer_;
  QElapsedTimer sinceTick_;
  viewer::PhaProgramSpec spec_;  // the program playing (or being tried)
  std::shared_ptr<viewer::PhaSourceCache> cache_;
  Diagnostics diagnostics_, modelReport_;
  Diagnostics* pending_ = nullptr;  // where the source factory adds a load's warnings
  bool hasProgram_ = false;
  double lastTime_ = 0.0;
  bool lastPlaying_ = false;
  unsigned long keyObserver_ = 0, clickObserver_ = 0;
};

}  // namespace hanim::studio
