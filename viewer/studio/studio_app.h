// pha-studio's run, from the command line to the window: settings merged as pha-view merges them
// (the configuration under the options, R11.4), the session on the program (a new one in ROOT
// when none is named), the window, and the automation modes (--resave, --screenshot).
#pragma once

#include "pha/edit/edit_session.h"
#include "viewer/studio/studio_options.h"

#include <memory>
#include <ostream>

namespace hanim::studio {

/// What a run edits: the session and the merged settings (models, play settings) for the preview.
struct StudioInputs {
  std::unique_ptr<pha::edit::EditSession> session;
  viewer::ViewSettings settings;
};

/// Reads the configuration, merges it under the command line and opens the program (or makes a
/// new one). Clip files in X3D or BVH are converted by the suite's converter programs
/// (viewer/x3d_clip_tool.h), their notes written to `err`. Throws viewer::UsageError (a missing
/// model or configuration) and InputError (the program cannot be read or is not XML).
StudioInputs openStudioInputs(const StudioCommandLine& cli, std::ostream& err);

/// The whole program: returns the exit status.
int runStudio(int argc, char** argv);

}  // namespace hanim::studio
