// The library panel: the clips of every clip file under ROOT (with each clip's length and the
// joints it moves) and the procedures of every module, searchable; zero, one or several of
// either picked and added to the program.
#pragma once

#include "pha/edit/library.h"

#include <QWidget>

#include <vector>

class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;
class QPushButton;

namespace hanim::studio {

class LibraryPanel : public QWidget {
  Q_OBJECT
 public:
  explicit LibraryPanel(QWidget* parent = nullptr);
  /// Shows `library` (not owned; must outlive the panel or the next call), filtered by the search.
  void setLibrary(const pha::edit::Library* library);
  /// Filters by the words of `query` (Library::findClips / findProcedures).
  void setSearch(const QString& query);
  /// The entries picked, in the list's order.
  std::vector<const pha::edit::LibraryClip*> pickedClips() const;
  std::vector<const pha::edit::LibraryProcedure*> pickedProcedures() const;
  /// Picks the entries whose qualified names are given (others unpicked); returns how many matched.
  int pick(const QStringList& qualifiedNames);
  QTreeWidget* tree() const { return tree_; }
  QLineEdit* searchField() const { return search_; }
  QPushButton* addButton() const { return add_; }

 signals:
  /// "Add" or a double click: the picked entries, to be added after the selection.
  void addRequested();

 private:
  void refill();
  const pha::edit::Library* library_ = nullptr;
  QLineEdit* search_;
  QTreeWidget* tree_;
  QPushButton* add_;
};

}  // namespace hanim::studio
