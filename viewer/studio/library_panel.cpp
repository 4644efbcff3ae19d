#include "viewer/studio/library_panel.h"

#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace hanim::studio {

namespace {
enum Role { kClip = Qt::UserRole + 1, kProcedure };
}

LibraryPanel::LibraryPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  search_ = new QLineEdit(this);
  search_->setObjectName("librarySearch");
  search_->setPlaceholderText("Search clips and procedures");
  search_->setClearButtonEnabled(true);
  tree_ = new QTreeWidget(this);
  tree_->setObjectName("libraryTree");
  tree_->setColumnCount(3);
  tree_->setHeaderLabels({"Name", "Length", "Moves"});
  tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  tree_->header()->setStretchLastSection(true);
  tree_->setMinimumWidth(320);
  add_ = new QPushButton("Add to program", this);
  add_->setObjectName("libraryAdd");
  layout->addWidget(search_);
  layout->addWidget(tree_, 1);
  layout->addWidget(add_);
  connect(search_, &QLineEdit::textChanged, this, [this] { refill(); });
  connect(add_, &QPushButton::clicked, this, &LibraryPanel::addRequested);
  connect(tree_, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
    if (!item->data(0, kClip).isValid() && !item->data(0, kProcedure).isValid()) return;
    tree_->clearSelection();
    item->setSelected(true);
    emit addRequested();
  });
}

void LibraryPanel::setLibrary(const pha::edit::Library* library) {
  library_ = library;
  refill();
}

void LibraryPanel::setSearch(const QString& query) { search_->setText(query); }

void LibraryPanel::refill() {
  tree_->clear();
  if (!library_) return;
  const std::string q = search_->text().toStdString();
  auto* clips = new QTreeWidgetItem(tree_, {"Clips"});
  auto* procs = new QTreeWidgetItem(tree_, {"Procedures"});
  clips->setFlags(Qt::ItemIsEnabled);
  procs->setFlags(Qt::ItemIsEnabled);
  for (const pha::edit::LibraryClip* c : library_->findClips(q)) {
    QStringList joints;
    for (const std::string& j : c->joints) joints << QString::fromStdString(j);
    auto* it = new QTreeWidgetItem(
        clips, {QString::fromStdString(c->qualified()), QString::number(c->seconds, 'g', 4) + " s", joints.join(' ')});
    it->setToolTip(2, joints.join('\n'));
    it->setData(0, kClip, QVariant::fromValue<qulonglong>(qulonglong(c - library_->clips.data())));
  }
  for (const pha::edit::LibraryProcedure* p : library_->findProcedures(q)) {
    QStringList params;
    for (const std::string& x : p->params) params << QString::fromStdString(x);
    auto* it = new QTreeWidgetItem(
        procs, {QString::fromStdString(p->qualified()), "", params.isEmpty() ? "" : "params: " + params.join(", ")});
    it->setData(0, kProcedure, QVariant::fromValue<qulonglong>(qulonglong(p - library_->procedures.data())));
  }
  clips->setText(1, QString::number(clips->childCount()));
  procs->setText(1, QString::number(procs->childCount()));
  tree_->expandAll();
  tree_->resizeColumnToContents(0);
}

std::vector<const pha::edit::LibraryClip*> LibraryPanel::pickedClips() const {
  std::vector<const pha::edit::LibraryClip*> r;
  if (!library_) return r;
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    for (int k = 0; k < tree_->topLevelItem(i)->childCount(); ++k) {
      QTreeWidgetItem* it = tree_->topLevelItem(i)->child(k);
      if (it->isSelected() && it->data(0, kClip).isValid())
        r.push_back(&library_->clips[size_t(it->data(0, kClip).toULongLong())]);
    }
  return r;
}

std::vector<const pha::edit::LibraryProcedure*> LibraryPanel::pickedProcedures() const {
  std::vector<const pha::edit::LibraryProcedure*> r;
  if (!library_) return r;
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    for (int k = 0; k < tree_->topLevelItem(i)->childCount(); ++k) {
      QTreeWidgetItem* it = tree_->topLevelItem(i)->child(k);
      if (it->isSelected() && it->data(0, kProcedure).isValid())
        r.push_back(&library_->procedures[size_t(it->data(0, kProcedure).toULongLong())]);
    }
  return r;
}

int LibraryPanel::pick(const QStringList& names) {
  int n = 0;
  tree_->clearSelection();
  for (int i = 0; i < tree_->topLevelItemCount(); ++i)
    for (int k = 0; k < tree_->topLevelItem(i)->childCount(); ++k) {
      QTreeWidgetItem* it = tree_->topLevelItem(i)->child(k);
      if (names.contains(it->text(0))) {
        it->setSelected(true);
        ++n;
      }
    }
  return n;
}

}  // namespace hanim::studio
