#include "pha/edit/edit_session.h"

#include "pha/blender.h"
#include "pha/config.h"
#include "pha/parser.h"

namespace hanim::pha::edit {

EditSession::EditSession(ProgramDocument document, SessionOptions options)
    : doc_(std::move(document)),
      options_(std::move(options)),
      files_(std::make_shared<OverlayFiles>()),
      clipCache_(std::make_shared<ClipFileCache>()) {
  if (options_.choice.procedure.empty()) options_.choice.procedure = "main";
  place();
  relink();
}

void EditSession::place() {
  const RootChoice rc = chooseRoot(options_.choice.root, options_.config, doc_.path().empty() ? "." : doc_.path());
  root_ = rc.root.empty() ? "." : rc.root;
  rootOrigin_ = rc.origin;
  linkedPath_ = doc_.path().empty() ? root_ + "/Untitled.pha" : doc_.path();
  moduleName_ = dottedNameOf(linkedPath_, root_);
  load_ = LoadOptions{};
  load_.root = root_;
  load_.config = options_.config;
  load_.x3dClips = options_.x3dClips;
  load_.files = files_.get();
  load_.clipCache = clipCache_.get();
}

std::vector<std::pair<std::string, std::string>> EditSession::arguments() const {
  return entryArguments(options_.config, options_.choice);
}

const Library& EditSession::library() {
  if (!library_) rescanLibrary();
  return *library_;
}

void EditSession::rescanLibrary() {
  LoadOptions o = load_;
  o.files = nullptr;  // the library is what is on disk
  library_ = scanLibrary(root_, o);
}

double EditSession::tickLength() const {
  const auto t = doc_.attribute({}, "tickLength");
  const auto v = t ? parseDouble(*t) : std::nullopt;
  return v && *v > 0 ? *v : 1.0;
}

bool EditSession::relink() {
  automatic_.reset();
  diagnostics_ = Diagnostics{};
  timeline_.reset();
  linkedRevision_ = doc_.revision();
  try {
    files_->set(linkedPath_, doc_.text());
    program_ = loadProgram(linkedPath_, load_, diagnostics_);
  } catch (const UnreadableInput& e) {
    diagnostics_.error(linkedPath_, 0, 0, e.what(), "io");
    return false;
  } catch (const InputError& e) {
    diagnostics_.items.push_back(e.diagnostic);
    return false;
  }
  if (diagnostics_.hasErrors()) return false;
  LinkOptions l;
  l.procedure = options_.choice.procedure;
  l.mode = options_.choice.mode ? options_.choice.mode : (options_.config.transition ? options_.config.transition : 2);
  l.limits = options_.choice.limits;
  l.arguments = arguments();
  timeline_ = link(program_, l, diagnostics_);
  if (diagnostics_.hasErrors()) timeline_.reset();
  return timeline_.has_value();
}

std::optional<double> EditSession::automaticTransition(int line, int column) {
  if (!timeline_) return std::nullopt;
  if (!automatic_) {
    automatic_.emplace();
    Timeline annotated = *timeline_;
    try {
      fillTransitionLengths(annotated);
    } catch (const std::exception&) {
      return std::nullopt;  // the player reports what cannot be blended
    }
    for (const ClipInstance& c : annotated.instances) {
      if (!c.hasTransition || c.transition.origin != TransitionOrigin::Auto || !c.transition.known) continue;
      if (c.transition.call >= annotated.calls.size()) continue;
      const CallSite& site = annotated.calls[c.transition.call];
      if (site.file == linkedPath_) automatic_->emplace(std::make_pair(site.line, site.column), c.transition.seconds);
    }
  }
  const auto it = automatic_->find({line, column});
  if (it == automatic_->end()) return std::nullopt;
  return it->second;
}

bool EditSession::apply(const std::function<void(ProgramDocument&)>& edit) {
  const uint64_t before = doc_.revision();
  edit(doc_);
  if (doc_.revision() == before) return timeline_.has_value();
  const bool ok = relink();
  for (const Diagnostic& d : diagnostics_.items) {
    if (d.severity != Severity::Error || d.rule != "R5.3") continue;
    const std::string why = d.message;
    doc_.undo();
    relink();
    throw EditError("refused: the program would call itself — " + why);
  }
  return ok;
}

void EditSession::undo() {
  doc_.undo();
  relink();
}

void EditSession::redo() {
  doc_.redo();
  relink();
}

void EditSession::save() { doc_.save(); }

void EditSession::saveAs(const std::string& path, bool overwrite) {
  doc_.saveAs(path, overwrite);
  files_->restore(linkedPath_);  // the old name is read from disk again
  place();
  relink();
}

}  // namespace hanim::pha::edit
