// The studio window's preview (studio_window.h PreviewLink) played by a PreviewPanel: the
// session's document as linked after every edit, read through the session's overlay (its unsaved
// text over the disk).
#pragma once

#include "viewer/studio/preview_panel.h"
#include "viewer/studio/studio_window.h"
#include "viewer/view_options.h"

#include <memory>

namespace hanim::studio {

class PanelPreview final : public PreviewLink {
 public:
  explicit PanelPreview(std::unique_ptr<PreviewPanel> panel) : panel_(std::move(panel)) {}

  QWidget* widget() override { return panel_.get(); }
  /// PreviewPanel::setProgram on the session's linked file (its path, or ROOT/Untitled.pha), ROOT,
  /// entry procedure, limits and entry arguments, read through the session's files.
  bool showProgram(const pha::edit::EditSession& session) override;
  void seek(double seconds) override { panel_->seek(seconds); }
  double time() const override { return panel_->time(); }
  viewer::TimelineView played() const override { return panel_->timelineView(); }

  PreviewPanel& panel() { return *panel_; }

 private:
  std::unique_ptr<PreviewPanel> panel_;
};

/// The preview of pha-studio's merged settings and command line: a PanelPreview on their models
/// (previewOptions), skinned and lit as `--skinning` and `--shading` say; null when they name no
/// model. Throws what PreviewPanel's constructor throws.
std::unique_ptr<PreviewLink> makePanelPreview(const viewer::ViewSettings& settings, const viewer::CommandLine& cli);

}  // namespace hanim::studio
