#include "viewer/studio/studio_app.h"

#include "core/atomic_file.h"
#include "core/output_policy.h"
#include "pha/config.h"
#include "viewer/headless_display.h"
#include "viewer/studio/studio_window.h"
#include "viewer/x3d_clip_tool.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QBuffer>
#include <QSurfaceFormat>

#include <filesystem>
#include <iostream>

namespace hanim::studio {

namespace fs = std::filesystem;

namespace {

const char* kNewProgram =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<pha tickLength=\"0.8\">\n"
    "  <procedure name=\"main\"/>\n"
    "</pha>\n";

}  // namespace

StudioInputs openStudioInputs(const StudioCommandLine& cli, std::ostream& err) {
  StudioInputs in;
  pha::edit::SessionOptions so;
  std::optional<pha::Config> config;
  if (const std::string path = viewer::configFor(cli.view); !path.empty()) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw viewer::UsageError("cannot read the configuration file '" + path + "'");
    Diagnostics d;
    config = pha::readConfig(path, d);
    err << d.format();
    if (d.hasErrors()) throw InputError(path, 0, 0, "the configuration has errors", "R11.4");
    so.config = *config;
  }
  in.settings = viewer::mergeSettings(cli.view, config ? &*config : nullptr);
  so.choice = cli.view.choice;
  so.choice.root = in.settings.root;
  so.x3dClips = viewer::x3dClipTool(err);
  pha::edit::ProgramDocument doc = in.settings.program.empty() ? pha::edit::ProgramDocument("", kNewProgram)
                                                               : pha::edit::ProgramDocument::open(in.settings.program);
  in.session = std::make_unique<pha::edit::EditSession>(std::move(doc), std::move(so));
  return in;
}

namespace {

std::unique_ptr<PreviewLink> makePreview(const viewer::ViewSettings&, const viewer::CommandLine&) { return nullptr; }

int resave(const StudioCommandLine& cli) {
  try {
    if (!cli.view.program && viewer::configFor(cli.view).empty())
      throw viewer::UsageError("--resave needs a program to open");
    prepareOutputFile(cli.resave, cli.view.force);
    StudioInputs in = openStudioInputs(cli, std::cerr);
    in.session->saveAs(cli.resave, true);
    std::cerr << in.session->diagnostics().format();
    std::cout << "wrote " << cli.resave << "\n";
    return in.session->diagnostics().hasErrors() ? 1 : 0;
  } catch (const viewer::UsageError& e) {
    std::cerr << "pha-studio: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << e.diagnostic.format();
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pha-studio: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

int runStudio(int argc, char** argv) {
  StudioCommandLine cli;
  try {
    cli = parseStudioCommandLine(argc, argv);
  } catch (const viewer::UsageError& e) {
    std::cerr << "pha-studio: " << e.what() << "\n" << studioUsageText();
    return 2;
  }
  if (cli.view.help) {
    std::cout << studioUsageText();
    return 0;
  }
  if (cli.view.version) {
    std::cout << versionLine("pha-studio") << "\n";
    return 0;
  }
  if (!cli.resave.empty()) return resave(cli);
  if (!cli.view.screenshot.empty()) {
    try {
      outputFormatOf(cli.view.screenshot, "png", {{"png", {".png"}}}, "--screenshot");
      prepareOutputFile(cli.view.screenshot, cli.view.force);
    } catch (const InputError& e) {
      std::cerr << e.diagnostic.format();
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "pha-studio: " << e.what() << "\n";
      return 2;
    }
  }
  if (cli.view.offscreen || std::getenv("DISPLAY") == nullptr) {
    if (const std::string why = viewer::ensureDisplay(); !why.empty()) {
      std::cerr << "pha-studio: " << why << "\n";
      return 2;
    }
  }
  QSurfaceFormat format = QVTKOpenGLNativeWidget::defaultFormat();
  format.setSamples(0);  // MSAA off: the same pictures as pha-view (viewers.md)
  QSurfaceFormat::setDefaultFormat(format);
  int qargc = 1;
  QApplication app(qargc, argv);
  StudioInputs in;
  try {
    in = openStudioInputs(cli, std::cerr);
  } catch (const viewer::UsageError& e) {
    std::cerr << "pha-studio: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << e.diagnostic.format();
    return 2;
  }
  std::cerr << in.session->diagnostics().format();
  StudioWindow window(std::move(in.session), makePreview(in.settings, cli.view));
  window.resize(cli.view.sizeGiven ? cli.view.width : 1280, cli.view.sizeGiven ? cli.view.height : 800);
  window.show();
  if (cli.view.screenshot.empty()) return app.exec();
  for (int i = 0; i < 5; ++i) app.processEvents();
  window.seek(cli.view.time.value_or(0.0));
  for (int i = 0; i < 5; ++i) app.processEvents();
  const QImage picture = window.grab().toImage();
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!picture.save(&buffer, "PNG")) {
    std::cerr << "pha-studio: cannot encode the screenshot\n";
    return 2;
  }
  try {
    writeFileAtomic(cli.view.screenshot, std::string_view(png.constData(), size_t(png.size())), true);
  } catch (const std::exception& e) {
    std::cerr << "pha-studio: " << e.what() << "\n";
    return 2;
  }
  std::cout << "wrote " << cli.view.screenshot << "\n";
  return 0;
}

}  // namespace hanim::studio
