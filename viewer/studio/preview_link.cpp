#include "viewer/studio/preview_link.h"

namespace hanim::studio {

bool PanelPreview::showProgram(const pha::edit::EditSession& session) {
  viewer::PhaProgramSpec spec;
  spec.file = session.linkedPath();
  spec.root = session.root();
  spec.procedure = session.procedure().empty() ? "main" : session.procedure();
  spec.limits = session.options().choice.limits;
  spec.arguments = session.arguments();
  return panel_->setProgram(spec, session.loadOptions().files);
}

std::unique_ptr<PreviewLink> makePanelPreview(const viewer::ViewSettings& settings, const viewer::CommandLine& cli) {
  if (settings.models.empty()) return nullptr;
  PreviewOptions o = previewOptions(settings);
  o.skinning = cli.skinning;
  o.shading = cli.shading;
  return std::make_unique<PanelPreview>(std::make_unique<PreviewPanel>(o));
}

}  // namespace hanim::studio
