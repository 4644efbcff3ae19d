#include "viewer/viewer.h"

#include "core/atomic_file.h"
#include "viewer/gpu_skinning.h"
#include "viewer/hud.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPNGWriter.h>
#include <vtkPlaneSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <limits>

namespace hanim::viewer {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
double cpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

constexpr double kTurnStepDeg = 15.0;   // J/L, K/O
constexpr double kOrbitStepDeg = 10.0;  // Left/Right
constexpr double kDollyFactor = 1.1;    // Up/Down
constexpr double kLiftFraction = 0.05;  // PageUp/PageDown: of the framed height

// Keys go to the viewer; VTK's own character keys (w/e/q/f/3/...) are dropped (viewers.md §3).
class ViewerStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static ViewerStyle* New();
  vtkTypeMacro(ViewerStyle, vtkInteractorStyleTrackballCamera);
  Viewer* viewer = nullptr;
  void OnKeyPress() override {
    if (!viewer || !this->Interactor) return;
    const char* sym = this->Interactor->GetKeySym();
    std::string key = sym ? sym : "";
    if (key.empty() && this->Interactor->GetKeyCode()) key = std::string(1, this->Interactor->GetKeyCode());
    if (viewer->handleKey(key)) viewer->updateFrame();
  }
  void OnChar() override {}
  void OnLeftButtonDown() override {
    if (viewer && this->Interactor) {
      const int* p = this->Interactor->GetEventPosition();
      if (viewer->clickTimeline(p[0], p[1])) {
        viewer->updateFrame();
        return;
      }
    }
    vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
  }
};
vtkStandardNewMacro(ViewerStyle);

vtkSmartPointer<vtkActor> groundActor(bool grid) {
  vtkNew<vtkPlaneSource> plane;
  // normal +Y: (P1 - O) x (P2 - O) = (0,0,20) x (20,0,0) = (0,400,0)
  const double y = grid ? -0.002 : -0.003;
  plane->SetOrigin(-10, y, -10);
  plane->SetPoint1(-10, y, 10);
  plane->SetPoint2(10, y, -10);
  if (grid) plane->SetResolution(20, 20);
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputConnection(plane->GetOutputPort());
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(m);
  a->PickableOff();
  if (grid) {
    a->GetProperty()->SetRepresentationToWireframe();
    a->GetProperty()->SetColor(0.55, 0.57, 0.6);
    a->GetProperty()->LightingOff();
  } else {
    // drawn unlit with its lit colour computed per frame: Viewer::lightGround()
    a->GetProperty()->LightingOff();
    a->GetProperty()->SetAmbient(0.0);
    a->GetProperty()->SetDiffuse(1.0);
  }
  return a;
}

// The HUD panel: room for kHudColumns characters of Courier (advance 0.6 em) at the font size,
// at most kHudMaxFraction of the window's width; longer lines are wrapped.
constexpr size_t kHudColumns = 34;
constexpr double kHudMaxFraction = 0.4;
constexpr double kCourierAdvance = 0.6;
int hudFontSize(int windowHeight) { return std::clamp(windowHeight / 48, 10, 18); }
int hudPadding(int font) { return std::max(6, font / 2); }

constexpr double kGroundColour[3] = {0.78, 0.79, 0.8};
constexpr double kGroundAmbient = 0.3, kGroundDiffuse = 0.7;

}  // namespace

Viewer::Viewer(const ViewerOptions& options) : options_(options) {
  stripHeight_ = options_.timelineStrip ? TimelineStrip::kHeight : 0.0;
  if (options_.window) {
    window_ = options_.window;
  } else {
    window_ = vtkSmartPointer<vtkRenderWindow>::New();
    window_->SetSize(options_.width, options_.height);
    window_->SetWindowName(options_.title.c_str());
    if (options_.offscreen) window_->SetOffScreenRendering(1);
  }
  window_->SetMultiSamples(0);  // 3-4x faster on llvmpipe (viewers.md §1)

  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  // a plain sky: VTK's gradient background is a full-window fill that cost ~1 ms of the 16 ms
  // frame budget on llvmpipe (bench/README.md), while a plain colour is a cheap clear
  renderer_->SetBackground(0.74, 0.8, 0.88);
  // soft lighting with two lights: a warm key light above the camera's left and a weaker camera
  // headlight as fill. (vtkLightKit's four lights cost ~30 % more render time on llvmpipe.)
  renderer_->AutomaticLightCreationOff();
  vtkNew<vtkLight> key;
  key->SetLightTypeToCameraLight();
  key->SetPosition(-0.6, 1.0, 1.0);  // camera frame: left, up, towards the viewer
  key->SetFocalPoint(0, 0, 0);
  key->SetColor(1.0, 0.97, 0.92);
  key->SetIntensity(0.8);
  renderer_->AddLight(key);
  vtkNew<vtkLight> fill;
  fill->SetLightTypeToHeadlight();
  fill->SetColor(0.9, 0.93, 1.0);
  fill->SetIntensity(0.45);
  renderer_->AddLight(fill);
  ground_ = groundActor(false);
  renderer_->AddActor(ground_);
  renderer_->AddActor(groundActor(true));

  // The HUD: monospaced text in a panel of its own left of the 3D view, so it never covers the
  // figures (layoutOverlays sizes it).
  hudPanel_ = vtkSmartPointer<vtkRenderer>::New();
  hudPanel_->SetBackground(0.16, 0.17, 0.2);
  hudPanel_->InteractiveOff();
  hud_ = vtkSmartPointer<vtkTextActor>::New();
  hud_->GetTextProperty()->SetFontFamilyToCourier();
  hud_->GetTextProperty()->SetColor(0.92, 0.93, 0.95);
  hud_->GetTextProperty()->SetVerticalJustificationToTop();
  hud_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  hudPanel_->AddActor2D(hud_);
  const int font = hudFontSize(options_.height);
  help_ = vtkSmartPointer<vtkTextActor>::New();
  help_->SetInput(keyHelpText().c_str());
  help_->GetTextProperty()->SetFontSize(font);
  help_->GetTextProperty()->SetColor(1, 1, 1);
  help_->GetTextProperty()->SetBackgroundColor(0.1, 0.1, 0.15);
  help_->GetTextProperty()->SetBackgroundOpacity(0.85);
  help_->GetTextProperty()->SetFontFamilyToCourier();
  help_->GetTextProperty()->SetVerticalJustificationToCentered();
  help_->GetTextProperty()->SetJustificationToCentered();
  help_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  help_->SetPosition(0.5, 0.5);
  help_->SetVisibility(0);
  renderer_->AddActor2D(help_);

  window_->AddRenderer(renderer_);
  window_->AddRenderer(hudPanel_);
  if (options_.timelineStrip) window_->AddRenderer(strip_.renderer());
  layoutOverlays();

  interactor_ =
      options_.window && options_.interactor ? options_.interactor : vtkSmartPointer<vtkRenderWindowInteractor>::New();
  if (interactor_->GetRenderWindow() != window_) interactor_->SetRenderWindow(window_);
  if (options_.window) {
    // the widget renders on its own (paint, resize, camera drags): prepare every render as render() does
    vtkNew<vtkCallbackCommand> prepare;
    prepare->SetClientData(this);
    prepare->SetCallback(
        [](vtkObject*, unsigned long, void* viewer, void*) { static_cast<Viewer*>(viewer)->prepareRender(); });
    prepareObserver_ = window_->AddObserver(vtkCommand::StartEvent, prepare);
  }
  vtkNew<ViewerStyle> style;
  style->viewer = this;
  style->SetDefaultRenderer(renderer_);
  interactor_->SetInteractorStyle(style);
}

void Viewer::layoutOverlays() {
  const int* ws = window_->GetSize();
  const int w = std::max(1, ws[0]), h = std::max(1, ws[1]);
  layoutSize_[0] = w;
  layoutSize_[1] = h;
  const int font = hudFontSize(h), pad = hudPadding(font);
  const double advance = kCourierAdvance * font;
  const int want = int(std::ceil(double(kHudColumns) * advance)) + 2 * pad;
  const int panel = std::min(want, int(kHudMaxFraction * w));
  panelFraction_ = double(panel) / double(w);
  hudColumns_ = size_t(std::max(8.0, std::floor(double(panel - 2 * pad) / advance)));
  const double bottom = stripHeight_;
  hudPanel_->SetViewport(0.0, bottom, panelFraction_, 1.0);
  renderer_->SetViewport(panelFraction_, bottom, 1.0, 1.0);
  hud_->GetTextProperty()->SetFontSize(font);
  const double panelHeight = (1.0 - bottom) * h;
  hud_->SetPosition(double(pad) / panel, 1.0 - double(pad) / panelHeight);
  hudShown_.clear();  // wrapped again at the next update
}

Viewer::~Viewer() {
  if (prepareObserver_) window_->RemoveObserver(prepareObserver_);
  if (interactor_) interactor_->SetInteractorStyle(nullptr);
  if (options_.window) {
    window_->RemoveRenderer(renderer_);
    window_->RemoveRenderer(hudPanel_);
    window_->RemoveRenderer(strip_.renderer());
  }
}

void Viewer::addFigure(std::unique_ptr<Figure> figure) {
  if (options_.skinning == SkinningMode::Gpu) {
    if (maxVertexUniforms_ < 0) maxVertexUniforms_ = maxVertexUniformComponents(window_);
    const std::string why = figure->useGpuSkinning(maxVertexUniforms_);
    if (!why.empty()) notes_.push_back(figure->model().meshFile + ": skinned on the CPU: " + why);
  }
  if (options_.shading == Shading::Vertex) figure->useVertexLighting(renderer_->GetLights()->GetNumberOfItems());
  figure->addTo(renderer_);
  figures_.push_back(std::move(figure));
  placeFigures();
}

void Viewer::placeFigures() {
  float widest = 0.6f;
  for (auto& f : figures_) widest = std::max(widest, f->bindMax().x - f->bindMin().x);
  const double spacing = 1.3 * widest;
  const double n = double(figures_.size());
  for (size_t i = 0; i < figures_.size(); ++i)
    figures_[i]->setPlacement((double(i) - (n - 1) / 2) * spacing, yaw_, pitch_);
}

void Viewer::setSourceFactory(SourceFactory factory) {
  factory_ = std::move(factory);
  for (auto& f : figures_) f->setSource(factory_(*f, settings_));
  std::vector<std::string> files;
  for (auto& f : figures_)
    if (f->source())
      for (const std::string& w : f->source()->watchedFiles())
        if (std::find(files.begin(), files.end(), w) == files.end()) files.push_back(w);
  watcher_.watch(files);
  refreshClockLength();
  rebuildTimeline();
}

void Viewer::refreshClockLength() {
  double len = 0.0;
  for (auto& f : figures_)
    if (f->source()) len = std::max(len, f->source()->length());
  clock_.setLength(len > 0.0 ? len : 1.0);
}

void Viewer::rebuildTimeline() {
  if (!options_.timelineStrip) return;
  TimelineView view;
  for (auto& f : figures_)
    if (f->source()) {
      view = f->source()->timeline();
      break;
    }
  strip_.setTimeline(view, clock_.length(), double(window_->GetSize()[0]), double(window_->GetSize()[1]));
}

void Viewer::setSettings(const PlaySettings& s) { applySettings(s, ""); }

void Viewer::applySettings(const PlaySettings& s, const std::string& what) {
  const PlaySettings old = settings_;
  settings_ = s;
  try {
    for (auto& f : figures_)
      if (f->source()) f->source()->configure(settings_);
    error_.clear();
    if (!what.empty()) status_ = what;
  } catch (const InputError& e) {
    settings_ = old;
    for (auto& f : figures_)
      if (f->source()) f->source()->configure(settings_);
    error_ = e.diagnostic.format();
  } catch (const std::exception& e) {
    settings_ = old;
    for (auto& f : figures_)
      if (f->source()) f->source()->configure(settings_);
    error_ = e.what();
  }
  refreshClockLength();
  rebuildTimeline();
}

void Viewer::frameCamera() {
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (auto& f : figures_) {
    const glm::vec3 a = f->bindMin(), b = f->bindMax();
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 c((k & 1) ? b.x : a.x, (k & 2) ? b.y : a.y, (k & 4) ? b.z : a.z);
      const glm::vec3 w = glm::vec3(f->placement() * glm::vec4(c, 1.0f));
      lo = glm::min(lo, w);
      hi = glm::max(hi, w);
    }
  }
  if (figures_.empty()) lo = glm::vec3(-0.5f, 0.0f, -0.5f), hi = glm::vec3(0.5f, 1.8f, 0.5f);
  const glm::vec3 c = 0.5f * (lo + hi), size = hi - lo;
  const int* ws = window_->GetSize();
  const double aspect = double(ws[0]) * (1.0 - panelFraction_) / std::max(1.0, double(ws[1]) * (1.0 - stripHeight_));
  const double halfAngle = 15.0 * M_PI / 180.0;
  const double halfHeight = 1.15 * std::max(0.5 * size.y, 0.5 * size.x / aspect);
  const double dist = std::max(halfHeight / std::tan(halfAngle) + 0.5 * size.z, 0.5);
  vtkCamera* cam = renderer_->GetActiveCamera();
  cam->SetViewAngle(30.0);
  cam->SetFocalPoint(c.x, c.y, c.z);
  cam->SetPosition(c.x, c.y + 0.12 * size.y, c.z + dist);
  cam->SetViewUp(0, 1, 0);
  cam->OrthogonalizeViewUp();
  renderer_->ResetCameraClippingRange();
  // framed for the bind pose; following starts from the bind pose's root
  followRef_ = glm::vec3(0.0f);
  for (auto& f : figures_) {
    const Skeleton& sk = f->skeleton();
    const std::vector<Transform> bind = sk.bindModel();
    glm::vec3 r(f->placement()[3]);
    for (size_t i = 0; i < sk.bones.size(); ++i)
      if (sk.bones[i].parent < 0) {
        r = glm::vec3(f->placement() * glm::vec4(bind[i].translation, 1.0f));
        break;
      }
    followRef_ += r;
  }
  if (!figures_.empty()) followRef_ /= float(figures_.size());
}

glm::vec3 Viewer::rootCentroid() const {
  glm::vec3 c(0.0f);
  for (auto& f : figures_) c += f->rootWorld();
  return figures_.empty() ? c : c / float(figures_.size());
}

void Viewer::updateFrame() {
  const double t = clock_.time();
  auto t0 = Clock::now();
  for (auto& f : figures_) f->pose(t);
  times_.pose = msSince(t0);
  followFigures();
  t0 = Clock::now();
  for (auto& f : figures_) f->skin();
  times_.skin = msSince(t0);
  // The HUD is re-rasterised by FreeType whenever its text changes (~1.5 ms a frame on this
  // machine, bench/README.md). Frames of the running loop refresh it at most 10 times a second
  // (the tick/time figures change every frame, faster than anyone reads); everything else
  // (keys, clicks, captures) shows the exact text at once.
  relayoutIfResized();
  const auto now = Clock::now();
  if (!throttleHud_ || now - hudShownAt_ >= std::chrono::milliseconds(100)) {
    const std::string text = hudText();
    if (text != hudShown_) {
      hud_->SetInput(wrapText(text, hudColumns_).c_str());
      hudShown_ = text;
    }
    hudShownAt_ = now;
  }
  strip_.setCursor(t, clock_.from(), clock_.to());
  help_->SetVisibility(helpVisible_ ? 1 : 0);
}

void Viewer::followFigures() {
  if (!follow_) return;
  // move the camera with the figures' horizontal root motion (X, Z); height stays
  const glm::vec3 now = rootCentroid(), d = now - followRef_;
  if (d.x != 0.0f || d.z != 0.0f) {
    vtkCamera* cam = renderer_->GetActiveCamera();
    double p[3], f[3];
    cam->GetPosition(p);
    cam->GetFocalPoint(f);
    cam->SetPosition(p[0] + d.x, p[1], p[2] + d.z);
    cam->SetFocalPoint(f[0] + d.x, f[1], f[2] + d.z);
  }
  followRef_ = now;
}

bool Viewer::relayoutIfResized() {
  const int* ws = window_->GetSize();
  if (ws[0] == layoutSize_[0] && ws[1] == layoutSize_[1]) return false;
  layoutOverlays();
  rebuildTimeline();
  if (options_.window) {
    // a widget's window: the camera is framed again for the view's new shape
    frameCamera();
    followFigures();
  }
  return true;
}

std::string Viewer::hudText() const {
  HudInfo info;
  for (auto& f : figures_)
    if (f->source()) {
      info = f->source()->info(clock_.time());
      break;
    }
  return formatHud(info, clock_, settings_, status_, error_);
}

void Viewer::setGroundShaderLit(bool on) {
  groundShaderLit_ = on;
  vtkProperty* p = ground_->GetProperty();
  p->SetLighting(on);
  p->SetAmbient(on ? kGroundAmbient : 0.0);
  p->SetDiffuse(on ? kGroundDiffuse : 1.0);
  if (on) p->SetColor(kGroundColour[0], kGroundColour[1], kGroundColour[2]);
}

void Viewer::lightGround() {
  if (groundShaderLit_) return;
  // The ground is flat (normal +Y) and every light is directional with no specular term, so VTK's
  // per-fragment lighting gives one colour for the whole plane:
  //   ambient * C + diffuse * C * sum_i intensity_i colour_i max(0, n . -dir_i)
  // (vtkOpenGLPolyDataMapper's light loop; seen from below VTK 9.1 keeps n = +Y for this plane, as
  // tests/viewer/ground_lighting_test.cpp checks from four cameras). Computing it
  // here and drawing the plane unlit gives the same picture for ~3.5 ms less llvmpipe fragment
  // work a frame (bench/README.md).
  vtkCamera* cam = renderer_->GetActiveCamera();
  double pos[3], focal[3], up[3];
  cam->GetPosition(pos);
  cam->GetFocalPoint(focal);
  cam->GetViewUp(up);
  const glm::dvec3 back = glm::normalize(glm::dvec3(pos[0] - focal[0], pos[1] - focal[1], pos[2] - focal[2]));
  const glm::dvec3 vup = glm::normalize(glm::dvec3(up[0], up[1], up[2]));
  const glm::dvec3 right = glm::normalize(glm::cross(vup, back));
  const glm::dvec3 camUp = glm::cross(back, right);
  const glm::dvec3 n(0.0, 1.0, 0.0);  // vtkPlaneSource's point normals
  glm::dvec3 sum(0.0);
  vtkLightCollection* lights = renderer_->GetLights();
  lights->InitTraversal();
  while (vtkLight* l = lights->GetNextItem()) {
    if (!l->GetSwitch()) continue;
    glm::dvec3 dir;  // from the light towards its focal point, world coordinates
    if (l->LightTypeIsHeadlight()) {
      dir = -back;
    } else {
      double lp[3], lf[3];
      l->GetPosition(lp);
      l->GetFocalPoint(lf);
      glm::dvec3 d(lf[0] - lp[0], lf[1] - lp[1], lf[2] - lp[2]);
      // a camera light's frame: x right, y up, z towards the viewer
      if (l->LightTypeIsCameraLight()) d = d.x * right + d.y * camUp + d.z * back;
      dir = glm::normalize(d);
    }
    const double df = std::max(0.0, glm::dot(n, -dir));
    double c[3];
    l->GetDiffuseColor(c);
    sum += l->GetIntensity() * df * glm::dvec3(c[0], c[1], c[2]);
  }
  double lit[3];
  for (int k = 0; k < 3; ++k)
    lit[k] = std::clamp(kGroundAmbient * kGroundColour[k] + kGroundDiffuse * kGroundColour[k] * sum[k], 0.0, 1.0);
  ground_->GetProperty()->SetDiffuseColor(lit);  // no change, no Modified()
}

void Viewer::prepareRender() {
  if (relayoutIfResized()) {  // the HUD text wrapped for the new panel
    const std::string text = hudText();
    hud_->SetInput(wrapText(text, hudColumns_).c_str());
    hudShown_ = text;
  }
  renderer_->ResetCameraClippingRange();
  lightGround();
}

void Viewer::render() {
  if (options_.window) {
    prepareRender();  // and again at the window's StartEvent (the same result)
  } else {
    renderer_->ResetCameraClippingRange();
    lightGround();
  }
  const auto t0 = Clock::now();
  const double c0 = cpuMs();
  window_->Render();
  window_->WaitForCompletion();
  times_.render = msSince(t0);
  times_.renderCpu = cpuMs() - c0;
}

void Viewer::tick(double wallSeconds) {
  clock_.advance(wallSeconds);
  sincePoll_ += std::max(0.0, wallSeconds);
  if (sincePoll_ >= 1.0) {
    sincePoll_ = 0.0;
    reloadIfChanged();
  }
  throttleHud_ = true;
  updateFrame();
  throttleHud_ = false;
  render();
}

bool Viewer::handleKey(const std::string& keysym) {
  std::string k = keysym;
  for (char& c : k) c = char(std::tolower(static_cast<unsigned char>(c)));  // "B", "Up", "Prior"
  vtkCamera* cam = renderer_->GetActiveCamera();
  char buf[96];
  if (k == "b") {
    clock_.faster();
    std::snprintf(buf, sizeof buf, "speed x%.3g", clock_.speed());
    status_ = buf;
  } else if (k == "v") {
    clock_.slower();
    std::snprintf(buf, sizeof buf, "speed x%.3g", clock_.speed());
    status_ = buf;
  } else if (k == "p") {
    clock_.togglePause();
    status_ = clock_.paused() ? "paused" : "playing";
  } else if (k == "space" || k == " ") {
    clock_.restart();
    status_ = "restart";
  } else if (k == "r") {
    clock_.toggleDirection();
    status_ = clock_.backwards() ? "playing backwards" : "playing forwards";
  } else if (k == "comma" || k == "," || k == "period" || k == ".") {
    const bool back = k == "comma" || k == ",";
    status_ = clock_.step(back ? -1 : 1, options_.frameSeconds) ? (back ? "one frame back" : "one frame forward")
                                                                : "frame steps need pause (P)";
  } else if (k == "i") {
    PlaySettings s = settings_;
    s.interpolation = s.interpolation.next();
    applySettings(s, "interpolation " + s.interpolation.label());
  } else if (k == "m") {
    PlaySettings s = settings_;
    s.blendMode = s.blendMode % 3 + 1;
    applySettings(s, "blend mode " + std::to_string(s.blendMode));
  } else if (k == "t") {
    PlaySettings s = settings_;
    s.transitions = !s.transitions;
    applySettings(s, s.transitions ? "transitions on" : "transitions off");
  } else if (k == "f") {
    follow_ = !follow_;
    followRef_ = rootCentroid();
    status_ = follow_ ? "camera follows the figures" : "camera fixed";
  } else if (k == "h" || k == "question") {
    helpVisible_ = !helpVisible_;
  } else if (k == "left" || k == "right") {
    cam->Azimuth(k == "left" ? -kOrbitStepDeg : kOrbitStepDeg);
    cam->OrthogonalizeViewUp();
  } else if (k == "up" || k == "down") {
    cam->Dolly(k == "up" ? kDollyFactor : 1.0 / kDollyFactor);
  } else if (k == "prior" || k == "next" || k == "page_up" || k == "page_down") {
    float h = 1.75f;
    if (!figures_.empty()) h = figures_[0]->bindMax().y - figures_[0]->bindMin().y;
    const double d = (k == "prior" || k == "page_up" ? 1.0 : -1.0) * kLiftFraction * h;
    double p[3], f[3];
    cam->GetPosition(p);
    cam->GetFocalPoint(f);
    cam->SetPosition(p[0], p[1] + d, p[2]);
    cam->SetFocalPoint(f[0], f[1] + d, f[2]);
  } else if (k == "j" || k == "l") {
    yaw_ += k == "j" ? kTurnStepDeg : -kTurnStepDeg;
    placeFigures();
  } else if (k == "k" || k == "o") {
    pitch_ += k == "k" ? kTurnStepDeg : -kTurnStepDeg;
    placeFigures();
  } else if (k == "s") {
    std::string path;
    std::error_code ec;
    do {
      std::snprintf(buf, sizeof buf, "-%03d.png", ++screenshotCounter_);
      path = screenshotPrefix_ + buf;
    } while (std::filesystem::exists(path, ec) && screenshotCounter_ < 100000);
    try {
      writeScreenshot(path, false);
      lastScreenshot_ = path;
      status_ = "screenshot " + path;
    } catch (const std::exception& e) {
      status_ = std::string("screenshot failed: ") + e.what();
    }
  } else if (k == "escape" || k == "q") {
    if (!options_.offscreen && !options_.window) interactor_->TerminateApp();
  } else {
    return false;
  }
  renderer_->ResetCameraClippingRange();
  return true;
}

void Viewer::setOverlaysVisible(bool visible) {
  hud_->SetVisibility(visible ? 1 : 0);
  hudPanel_->SetDraw(visible ? 1 : 0);
  strip_.renderer()->SetDraw(visible ? 1 : 0);
}

bool Viewer::clickTimeline(int x, int y) {
  const int* ws = window_->GetSize();
  if (ws[0] <= 0 || ws[1] <= 0) return false;
  const double fy = double(y) / double(ws[1]);
  if (stripHeight_ <= 0.0 || fy < 0.0 || fy > stripHeight_) return false;
  clock_.seek(strip_.timeAt(double(x) / double(ws[0])));
  char buf[64];
  std::snprintf(buf, sizeof buf, "seek %.2f s", clock_.time());
  status_ = buf;
  return true;
}

bool Viewer::reloadIfChanged() {
  if (!factory_ || !watcher_.changed()) return false;
  reload();
  return true;
}

bool Viewer::reload() {
  std::vector<std::unique_ptr<AnimationSource>> fresh;
  try {
    for (auto& f : figures_) fresh.push_back(factory_(*f, settings_));
  } catch (const InputError& e) {
    error_ = e.diagnostic.format();
    return false;
  } catch (const std::exception& e) {
    error_ = e.what();
    return false;
  }
  std::vector<std::string> files;
  for (size_t i = 0; i < figures_.size(); ++i) {
    figures_[i]->setSource(std::move(fresh[i]));
    if (figures_[i]->source())
      for (const std::string& w : figures_[i]->source()->watchedFiles())
        if (std::find(files.begin(), files.end(), w) == files.end()) files.push_back(w);
  }
  // a new file in the program (a new include) is watched from now on; the baseline is its state now
  if (files != watcher_.files()) watcher_.watch(files);
  error_.clear();
  status_ = "reloaded";
  refreshClockLength();  // keeps the time (clamped), so playing continues from the same place
  rebuildTimeline();
  return true;
}

Image Viewer::capture() {
  updateFrame();
  render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window_);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkImageData* img = grab->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  Image out;
  out.width = dims[0];
  out.height = dims[1];
  out.rgb.resize(size_t(dims[0]) * size_t(dims[1]) * 3);
  auto* src = static_cast<const uint8_t*>(img->GetScalarPointer());
  const int comps = img->GetNumberOfScalarComponents();
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      const uint8_t* s = src + (size_t(dims[1] - 1 - y) * size_t(dims[0]) + size_t(x)) * size_t(comps);
      uint8_t* d = &out.rgb[(size_t(y) * size_t(dims[0]) + size_t(x)) * 3];
      d[0] = s[0];
      d[1] = s[1];
      d[2] = s[2];
    }
  return out;
}

std::string Viewer::encodePng(const Image& image) {
  vtkNew<vtkImageData> img;
  img->SetDimensions(image.width, image.height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<uint8_t*>(img->GetScalarPointer());
  for (int y = 0; y < image.height; ++y)
    std::copy_n(image.at(0, image.height - 1 - y), size_t(image.width) * 3, dst + size_t(y) * size_t(image.width) * 3);
  vtkNew<vtkPNGWriter> w;
  w->SetInputData(img);
  w->WriteToMemoryOn();
  w->Write();
  vtkUnsignedCharArray* r = w->GetResult();
  return std::string(reinterpret_cast<const char*>(r->GetPointer(0)), size_t(r->GetNumberOfValues()));
}

void Viewer::writeScreenshot(const std::string& path, bool overwrite) {
  writeFileAtomic(path, encodePng(capture()), overwrite);
}

PixelBox Viewer::projectedFigureBox() {
  render();  // camera aspect and clipping range as drawn
  const int h = window_->GetSize()[1];
  PixelBox b{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), std::numeric_limits<int>::min(),
             std::numeric_limits<int>::min()};
  for (auto& f : figures_)
    for (const glm::vec3& v : f->worldVertices()) {
      renderer_->SetWorldPoint(v.x, v.y, v.z, 1.0);
      renderer_->WorldToDisplay();
      double d[3];
      renderer_->GetDisplayPoint(d);
      const int x = int(std::floor(d[0])), y = h - 1 - int(std::floor(d[1]));
      b.x0 = std::min(b.x0, x);
      b.x1 = std::max(b.x1, x);
      b.y0 = std::min(b.y0, y);
      b.y1 = std::max(b.y1, y);
    }
  return b;
}

PixelBox Viewer::viewBox() const {
  const int* ws = window_->GetSize();
  const int stripPx = int(std::lround(stripHeight_ * ws[1]));
  const int panelPx = int(std::lround(panelFraction_ * ws[0]));
  return {panelPx, 0, ws[0] - 1, ws[1] - 1 - stripPx};
}

PixelBox Viewer::hudPanelBox() const {
  const int* ws = window_->GetSize();
  const int stripPx = int(std::lround(stripHeight_ * ws[1]));
  const int panelPx = int(std::lround(panelFraction_ * ws[0]));
  return {0, 0, panelPx - 1, ws[1] - 1 - stripPx};
}

PixelBox Viewer::hudTextBox() {
  render();
  double b[4];
  hud_->GetBoundingBox(hudPanel_, b);  // x0 x1 y0 y1, pixels from the text's anchor (VTK 9.1)
  const int* anchor = hud_->GetPositionCoordinate()->GetComputedDisplayValue(hudPanel_);  // bottom-left origin
  const int h = window_->GetSize()[1];
  return {anchor[0] + int(std::floor(b[0])), h - 1 - (anchor[1] + int(std::ceil(b[3]))),
          anchor[0] + int(std::ceil(b[1])), h - 1 - (anchor[1] + int(std::floor(b[2])))};
}

std::string Viewer::hudShownText() const { return hud_->GetInput() ? hud_->GetInput() : ""; }

void Viewer::run() {
  if (options_.offscreen || options_.window) return;
  interactor_->Initialize();
  auto last = std::make_shared<Clock::time_point>(Clock::now());
  vtkNew<vtkCallbackCommand> cb;
  struct Ctx {
    Viewer* v;
    std::shared_ptr<Clock::time_point> last;
  };
  auto* ctx = new Ctx{this, last};
  cb->SetClientData(ctx);
  cb->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    auto* c = static_cast<Ctx*>(data);
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - *c->last).count();
    *c->last = now;
    c->v->tick(std::min(dt, 0.25));  // a stalled frame (window drag) must not jump far
  });
  interactor_->AddObserver(vtkCommand::TimerEvent, cb);
  interactor_->CreateRepeatingTimer(unsigned(std::max(1.0, options_.frameSeconds * 1000.0)));
  updateFrame();
  render();
  interactor_->Start();
  interactor_->RemoveObserver(cb);
  delete ctx;
}

}  // namespace hanim::viewer
