#include "viewer/studio/studio_options.h"

#include "pha/play_options.h"

namespace hanim::studio {

hanim::cli::OptionTable studioOptions(StudioCommandLine& c) {
  hanim::cli::OptionTable t;
  viewer::addModelInputOptions(t, c.view);
  pha::addProgramOptions(t, c.view.choice);
  pha::addBlendOptions(t, c.view.blend);
  t.group("display");
  viewer::addDisplayOptions(t, c.view);
  t.group("automation");
  viewer::addPictureOptions(t, c.view);
  t.value("--resave", "OUT.pha", "open the program and save it to OUT.pha unchanged, then exit",
          [&c](const std::string& v) { c.resave = v; });
  viewer::addForceOption(t, c.view);
  viewer::addGeneralOptions(t, c.view);
  return t;
}

StudioCommandLine parseStudioCommandLine(int argc, const char* const* argv) {
  StudioCommandLine c;
  viewer::takePositionalArguments(studioOptions(c).parse(std::vector<std::string>(argv + 1, argv + argc)), c.view);
  viewer::CommandLine& v = c.view;
  if (v.help || v.version) return c;
  if (v.time && v.screenshot.empty()) throw viewer::UsageError("--time needs --screenshot");
  if (!v.screenshot.empty()) v.offscreen = true;
  if (!c.resave.empty() && !v.screenshot.empty())
    throw viewer::UsageError("--resave and --screenshot exclude each other");
  return c;
}

std::string studioUsageText() {
  StudioCommandLine scratch;
  return "usage: pha-studio [PROGRAM.pha | CONFIG.xml] [--model MODEL]... [--root DIR] [options]\n\n"
         "Edits a PHA program visually: the clips and procedures under ROOT in a library, the procedure\n"
         "on a timeline with lanes for the branches of parallels, the selected call's duration, repeat\n"
         "count and transition in a form, and the program playing on the model as pha-view plays it,\n"
         "following every edit. Saving writes the program back with every unedited byte as it was.\n"
         "CONFIG.xml is pha.config.xml (R11.4), by default the nearest one beside PROGRAM.pha or above it.\n"
         "Without a program, a new one is made in ROOT (saved where Save As says).\n\n" +
         studioOptions(scratch).help() +
         "\nIn the preview, the keys of pha-view (docs/viewer.md). See docs/pha-studio.md.\n"
         "Exit status: 0 ok, 1 the program has problems (--resave), 2 usage error, unreadable input or\n"
         "unwritable output.\n";
}

}  // namespace hanim::studio
