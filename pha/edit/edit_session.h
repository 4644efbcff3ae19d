// One program being edited: the document, where it lives (ROOT, its dotted name D4.9), the
// library under ROOT, and the program linked after every edit — from the document's text as it
// is, saved or not, with every other module and clip file read from disk — so the timeline, the
// preview and the diagnostics always show the edited program.
#pragma once

#include "pha/edit/library.h"
#include "pha/edit/program_document.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "pha/play_options.h"
#include "pha/root_files.h"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace hanim::pha::edit {

struct SessionOptions {
  ProgramChoice choice;    ///< --root, --procedure, --arg, --mode, limits (the shared program options)
  Config config;           ///< the pha.config.xml read for the program (rootDir, transition, args)
  X3dClipLoader x3dClips;  ///< converts X3D and BVH clip files (wrapped in cachingClipLoader here)
};

class EditSession {
 public:
  /// Edits `document`. Its path decides ROOT (chooseRoot: --root, the configuration, else the
  /// file's folder) and its dotted name; a document without a path is linked as ROOT/Untitled.pha.
  /// Links once.
  EditSession(ProgramDocument document, SessionOptions options);

  ProgramDocument& document() { return doc_; }
  const ProgramDocument& document() const { return doc_; }
  const std::string& root() const { return root_; }
  /// The module's dotted name under ROOT (what other modules include it by).
  const std::string& moduleName() const { return moduleName_; }
  /// The file the document is linked as (its path, or ROOT/Untitled.pha).
  const std::string& linkedPath() const { return linkedPath_; }
  /// The entry procedure linked (--procedure, default main).
  const std::string& procedure() const { return options_.choice.procedure; }
  const SessionOptions& options() const { return options_; }
  /// How the studio loads programs and clip files: ROOT, the overlay holding the document's text,
  /// the caching clip converter (valid while the session lives).
  const LoadOptions& loadOptions() const { return load_; }
  /// The entry arguments (the configuration's `<arg>`s under --arg).
  std::vector<std::pair<std::string, std::string>> arguments() const;

  /// The library under ROOT (scanned on first use and by rescanLibrary()).
  const Library& library();
  void rescanLibrary();

  /// Loads and links the document's current text. Returns whether it linked without errors.
  bool relink();
  /// The last link: the timeline (nullopt when it failed), every diagnostic of loading and
  /// linking, and the document revision it was made from.
  const std::optional<Timeline>& timeline() const { return timeline_; }
  const Program& program() const { return program_; }
  const Diagnostics& diagnostics() const { return diagnostics_; }
  uint64_t linkedRevision() const { return linkedRevision_; }
  /// The length the blending stage computes for the automatic transition (R4.10, R7.3) after the
  /// call at (line, column) of the edited file, seconds (its first instance's); nullopt when the
  /// call decides no automatic transition or the program does not link. Computed on first use
  /// after each link, as `pha timeline --json` computes them (fillTransitionLengths on the first
  /// clip file's skeleton).
  std::optional<double> automaticTransition(int line, int column);

  /// The `pha` root's tickLength (seconds per tick; 1 when it is missing or not a number).
  double tickLength() const;

  /// Makes an edit (which changes the document) and relinks. An edit after which the program
  /// would call itself (pha-spec R5.3 recursion, directly or through the modules it includes) is
  /// undone and refused: throws EditError with the linker's message, which shows the chain.
  /// Returns whether the program links without errors afterwards.
  bool apply(const std::function<void(ProgramDocument&)>& edit);

  /// Undo / redo, then relink.
  void undo();
  void redo();

  /// Saves (or saves as `path`); the saved file is the one linked from then on.
  void save();
  void saveAs(const std::string& path, bool overwrite);

 private:
  void place();

  ProgramDocument doc_;
  SessionOptions options_;
  std::string root_, rootOrigin_, moduleName_, linkedPath_;
  std::shared_ptr<OverlayFiles> files_;
  LoadOptions load_;
  std::optional<Library> library_;
  Program program_;
  std::optional<Timeline> timeline_;
  Diagnostics diagnostics_;
  uint64_t linkedRevision_ = 0;
  std::optional<std::map<std::pair<int, int>, double>> automatic_;  ///< by call place, after a link
};

}  // namespace hanim::pha::edit
