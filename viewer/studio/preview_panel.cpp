#include "viewer/studio/preview_panel.h"

#include "viewer/figure.h"
#include "viewer/model_loader.h"
#include "viewer/viewer.h"

#include <QVTKInteractor.h>
#include <QVTKInteractorAdapter.h>
#include <QVTKOpenGLNativeWidget.h>
#include <QKeyEvent>
#include <QVBoxLayout>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>

#include <algorithm>
#include <set>

namespace hanim::studio {

namespace {
constexpr double kLongestTick = 0.25;  // seconds: a stalled frame must not jump far (as pha-view)
}

PreviewOptions previewOptions(const viewer::ViewSettings& settings) {
  PreviewOptions o;
  o.models = settings.models;
  o.resourceDirs = settings.resourceDirs;
  o.material = settings.material;
  o.play = settings.play;
  return o;
}

PreviewPanel::PreviewPanel(const PreviewOptions& options, QWidget* parent)
    : QWidget(parent), cache_(std::make_shared<viewer::PhaSourceCache>()) {
  if (options.models.empty()) throw InputError("", 0, 0, "the preview needs a model to play on", "R11.4");
  std::vector<viewer::ViewerModel> models;
  for (const std::string& m : options.models)
    models.push_back(viewer::loadAnyModel(m, options.resourceDirs, modelReport_));

  view_ = new QVTKOpenGLNativeWidget(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  view_->setRenderWindow(window);
  resize(options.size);
  view_->resize(options.size);
  // makes the OpenGL context (initializeGL), which adding a figure asks for its limits
  view_->grabFramebuffer();

  viewer::ViewerOptions vo;
  vo.width = options.size.width();
  vo.height = options.size.height();
  vo.title = "pha-studio";
  vo.skinning = options.skinning;
  vo.shading = options.shading;
  vo.window = window;
  vo.interactor = view_->interactor();
  vo.timelineStrip = options.timelineStrip;
  viewer_ = std::make_unique<viewer::Viewer>(vo);
  for (viewer::ViewerModel& m : models)
    viewer_->addFigure(std::make_unique<viewer::Figure>(std::move(m), options.material, modelReport_));
  for (const std::string& n : viewer_->notes()) modelReport_.note("", 0, 0, n);
  viewer_->setSettings(options.play);
  viewer_->clock().setPaused(true);
  viewer_->frameCamera();

  // after the viewer's interactor style (priority 0) has handled a key or a click
  vtkNew<vtkCallbackCommand> after;
  after->SetClientData(this);
  after->SetCallback(
      [](vtkObject*, unsigned long, void* panel, void*) { static_cast<PreviewPanel*>(panel)->afterInteraction(); });
  keyObserver_ = view_->interactor()->AddObserver(vtkCommand::KeyPressEvent, after, -1.0f);
  clickObserver_ = view_->interactor()->AddObserver(vtkCommand::LeftButtonPressEvent, after, -1.0f);

  keys_ = new QVTKInteractorAdapter(this);
  view_->installEventFilter(this);
  setFocusPolicy(Qt::StrongFocus);
  timer_.setInterval(std::max(1, int(vo.frameSeconds * 1000.0)));
  connect(&timer_, &QTimer::timeout, this, &PreviewPanel::tick);
  lastTime_ = time();
  lastPlaying_ = playing();
}

PreviewPanel::~PreviewPanel() {
  timer_.stop();
  if (view_->interactor()) {
    view_->interactor()->RemoveObserver(keyObserver_);
    view_->interactor()->RemoveObserver(clickObserver_);
  }
  viewer_.reset();  // before the widget and its window
}

bool PreviewPanel::setProgram(const viewer::PhaProgramSpec& spec, const pha::RootFiles* files) {
  const viewer::PhaProgramSpec good = spec_;
  spec_ = spec;
  spec_.files = files;
  spec_.cache = cache_;
  Diagnostics report;
  pending_ = &report;
  bool ok = false;
  auto factory = [this](const viewer::Figure& f, const viewer::PlaySettings& s) {
    try {
      return viewer::makePhaSource(spec_, f.skeleton(), s, pending_);
    } catch (const viewer::SourceError& e) {
      if (pending_)
        pending_->items.insert(pending_->items.end(), e.diagnostics.items.begin(), e.diagnostics.items.end());
      throw;
    } catch (const InputError& e) {
      if (pending_) pending_->items.push_back(e.diagnostic);
      throw;
    } catch (const std::exception& e) {
      if (pending_) pending_->error(spec_.file, 0, 0, e.what(), "io");
      throw;
    }
  };
  if (!hasProgram_) {
    try {
      viewer_->setSourceFactory(factory);
      ok = true;
    } catch (const std::exception&) {
      for (size_t i = 0; i < viewer_->figureCount(); ++i) viewer_->figure(i).setSource(nullptr);
    }
  } else {
    ok = viewer_->reload();
  }
  pending_ = nullptr;
  if (ok) {
    hasProgram_ = true;
    cache_->dropUnused();  // the bindings of clip files that changed
  } else {
    spec_ = good;  // the watcher's reloads replay the program playing
  }
  // one figure's load repeats the others' diagnostics: keep each once
  diagnostics_ = Diagnostics();
  std::set<std::string> seen;
  for (const Diagnostic& d : report.items)
    if (seen.insert(d.format()).second) diagnostics_.items.push_back(d);
  redraw();
  return ok;
}

void PreviewPanel::seek(double seconds) {
  viewer_->clock().seek(seconds);
  redraw();
}

double PreviewPanel::time() const { return viewer_->clock().time(); }

double PreviewPanel::length() const { return viewer_->clock().length(); }

bool PreviewPanel::playing() const { return !viewer_->clock().paused(); }

void PreviewPanel::setPlaying(bool on) {
  viewer_->clock().setPaused(!on);
  redraw();
}

viewer::TimelineView PreviewPanel::timelineView() const {
  if (!hasProgram_ || viewer_->figureCount() == 0 || !viewer_->figure(0).source()) return {};
  return viewer_->figure(0).source()->timeline();
}

void PreviewPanel::setPlaySettings(const viewer::PlaySettings& settings) {
  viewer_->setSettings(settings);
  redraw();
}

QImage PreviewPanel::picture() {
  viewer_->updateFrame();
  return view_->grabFramebuffer();
}

void PreviewPanel::keyPressEvent(QKeyEvent* event) {
  // named by VTK's Qt interactor adapter as pha-view's X11 interactor names them, and handed to
  // the viewer's interactor style (Viewer::handleKey); afterInteraction redraws
  keys_->ProcessEvent(event, viewer_->interactor());
}

void PreviewPanel::keyReleaseEvent(QKeyEvent* event) { keys_->ProcessEvent(event, viewer_->interactor()); }

bool PreviewPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_ && (event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease)) {
    keys_->ProcessEvent(event, viewer_->interactor());
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

void PreviewPanel::tick() {
  const double dt = double(sinceTick_.restart()) / 1000.0;
  viewer_->tick(std::min(dt, kLongestTick));
  view_->update();
  if (time() != lastTime_) {
    lastTime_ = time();
    emit timeChanged(lastTime_);
  }
}

void PreviewPanel::afterInteraction() { redraw(); }

void PreviewPanel::redraw() {
  viewer_->updateFrame();
  viewer_->render();
  view_->update();
  syncTimer();
  if (playing() != lastPlaying_) {
    lastPlaying_ = playing();
    emit playingChanged(lastPlaying_);
  }
  if (time() != lastTime_) {
    lastTime_ = time();
    emit timeChanged(lastTime_);
  }
}

void PreviewPanel::syncTimer() {
  const bool run = playing() && isVisible();
  if (run && !timer_.isActive()) {
    sinceTick_.start();
    timer_.start();
  } else if (!run && timer_.isActive()) {
    timer_.stop();
  }
}

void PreviewPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  syncTimer();
}

void PreviewPanel::hideEvent(QHideEvent* event) {
  QWidget::hideEvent(event);
  syncTimer();
}

}  // namespace hanim::studio
