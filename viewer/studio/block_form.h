// The form beside the timeline: the attributes of the selected element, editable — a call's
// name, duration (ticks), repeat count, transition (a length, or automatic with the length the
// player computed), a branch's body part (the §9 presets or any joints), the arguments of a
// procedure's params (R10.2); a parallel's duration and "equalise branches"; a language-2 block's
// count, test or value (R10.1-R10.8). Values written with `{EXPR}` are edited as text.
#pragma once

#include "pha/edit/edit_session.h"

#include <QWidget>

#include <functional>

class QFormLayout;
class QLabel;

namespace hanim::studio {

class BlockForm : public QWidget {
  Q_OBJECT
 public:
  /// `apply` makes an edit through the session (it reports refusals itself) and refreshes views.
  using Apply = std::function<void(const std::function<void(pha::edit::ProgramDocument&)>&)>;
  BlockForm(pha::edit::EditSession& session, Apply apply, QWidget* parent = nullptr);

  /// Shows the element at `path` ({} = nothing selected: the procedure `procedure`'s params).
  void show(const pha::edit::ElementPath& path, const pha::edit::ElementPath& procedure);
  const pha::edit::ElementPath& shown() const { return path_; }

 private:
  void clear();
  void addText(const char* attribute, const QString& label);
  void addCallFields();
  void addJoints();
  void addArgs();
  void addParams();

  pha::edit::EditSession& session_;
  Apply apply_;
  pha::edit::ElementPath path_, procedure_;
  QFormLayout* form_;
  QLabel* title_;
};

}  // namespace hanim::studio
