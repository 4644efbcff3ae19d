// pha-studio's main window: the library (left), the preview (centre), the form of the selected
// element (right), the timeline of the procedure being edited and the diagnostics (bottom); the
// File and Edit menus and a palette of blocks. Every edit goes through the session (one undo step,
// the program relinked), and the timeline, form, preview and diagnostics follow it at once.
#pragma once

#include "pha/edit/edit_session.h"
#include "viewer/animation_source.h"
#include "viewer/studio/preview_panel.h"

#include <QMainWindow>

#include <functional>
#include <memory>

class QComboBox;
class QListWidget;
class QLabel;

namespace hanim::studio {

class LibraryPanel;
class TimelineWidget;
class BlockForm;

class StudioWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// `preview` null: the window has no preview (the centre says so); the rest works the same.
  StudioWindow(std::unique_ptr<pha::edit::EditSession> session, std::unique_ptr<PreviewPanel> preview = nullptr);
  ~StudioWindow() override;

  pha::edit::EditSession& session() { return *session_; }
  LibraryPanel* library() const { return library_; }
  TimelineWidget* timeline() const { return timeline_; }
  BlockForm* form() const { return form_; }
  PreviewPanel* preview() const { return preview_.get(); }
  QListWidget* diagnostics() const { return diagnostics_; }
  QComboBox* procedureChooser() const { return procedures_; }
  /// The procedure being edited (its element).
  const pha::edit::ElementPath& editedProcedure() const { return procedure_; }
  void editProcedure(const std::string& name);

  /// Makes an edit (one undo step) and refreshes every view; a refused edit (it would make the
  /// program call itself, or it cannot be made) changes nothing and its reason is shown in the
  /// status bar and lastMessage(). Returns whether it was made.
  bool apply(const std::function<void(pha::edit::ProgramDocument&)>& edit);
  /// The last message shown in the status bar.
  const QString& lastMessage() const { return message_; }

  // The actions of the menus and the palette, callable as the buttons call them.
  /// Adds the library's picked entries after the selection (inside it when it is a parallel,
  /// sequence or block), else at the end of the procedure.
  void addPicked();
  void makeParallel();
  void wrapSelection(const std::string& kind);
  void equaliseSelected();
  void deleteSelected();
  void addParameter(const std::string& name, const std::string& defaultValue);
  void undo();
  void redo();
  bool save();
  bool saveAs(const QString& path);
  /// Seeks the preview and the cursor.
  void seek(double seconds);

  /// Asks what to do with unsaved changes when closing: QMessageBox::Save, Discard or Cancel.
  /// Replaceable for tests (the default shows a question box).
  void setCloseQuestion(std::function<int()> ask) { ask_ = std::move(ask); }

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void refresh();
  /// Plays the session's program in the preview as linked now (its unsaved text).
  void showInPreview();
  void refreshTitle();
  void showMessage(const QString& text);
  pha::edit::ElementPath insertionParent(uint32_t* index) const;

  std::unique_ptr<pha::edit::EditSession> session_;
  std::unique_ptr<PreviewPanel> preview_;
  LibraryPanel* library_;
  TimelineWidget* timeline_;
  BlockForm* form_;
  QListWidget* diagnostics_;
  QComboBox* procedures_;
  QLabel* placeholder_ = nullptr;
  pha::edit::ElementPath procedure_;
  QString message_;
  std::function<int()> ask_;
  QAction *undo_ = nullptr, *redo_ = nullptr;
};

}  // namespace hanim::studio
