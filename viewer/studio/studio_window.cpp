#include "viewer/studio/studio_window.h"

#include "pha/edit/program_edits.h"
#include "pha/edit/program_layout.h"
#include "viewer/studio/block_form.h"
#include "viewer/studio/library_panel.h"
#include "viewer/studio/timeline_widget.h"

#include <QAction>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>

namespace hanim::studio {

using pha::edit::ElementPath;
using pha::edit::ProgramDocument;

namespace {

bool isContainer(const std::string& kind) {
  return kind == "parallel" || kind == "sequence" || kind == "repeat" || kind == "if" || kind == "else";
}

}  // namespace

StudioWindow::StudioWindow(std::unique_ptr<pha::edit::EditSession> session, std::unique_ptr<PreviewLink> preview)
    : session_(std::move(session)), preview_(std::move(preview)) {
  setObjectName("studioWindow");
  resize(1280, 800);
  // centre: the preview
  if (preview_) {
    setCentralWidget(preview_->widget());
  } else {
    placeholder_ = new QLabel("(no preview: no model)", this);
    placeholder_->setAlignment(Qt::AlignCenter);
    setCentralWidget(placeholder_);
  }
  // left: the library
  library_ = new LibraryPanel(this);
  auto* libDock = new QDockWidget("Library", this);
  libDock->setObjectName("libraryDock");
  libDock->setWidget(library_);
  addDockWidget(Qt::LeftDockWidgetArea, libDock);
  library_->setLibrary(&session_->library());
  connect(library_, &LibraryPanel::addRequested, this, [this] { addPicked(); });
  // right: the form
  form_ = new BlockForm(
      *session_, [this](const std::function<void(ProgramDocument&)>& e) { apply(e); }, this);
  auto* formDock = new QDockWidget("Properties", this);
  formDock->setObjectName("formDock");
  formDock->setWidget(form_);
  addDockWidget(Qt::RightDockWidgetArea, formDock);
  // bottom: procedure, timeline, diagnostics
  auto* bottom = new QWidget(this);
  auto* v = new QVBoxLayout(bottom);
  procedures_ = new QComboBox(bottom);
  procedures_->setObjectName("procedureChooser");
  timeline_ = new TimelineWidget(bottom);
  diagnostics_ = new QListWidget(bottom);
  diagnostics_->setObjectName("diagnostics");
  diagnostics_->setMaximumHeight(90);
  v->addWidget(procedures_);
  v->addWidget(timeline_, 1);
  v->addWidget(diagnostics_);
  auto* timeDock = new QDockWidget("Timeline", this);
  timeDock->setObjectName("timelineDock");
  timeDock->setWidget(bottom);
  addDockWidget(Qt::BottomDockWidgetArea, timeDock);
  connect(procedures_, qOverload<int>(&QComboBox::activated), this,
          [this](int) { editProcedure(procedures_->currentText().toStdString()); });
  connect(timeline_, &TimelineWidget::selectionChanged, this, [this] {
    const auto& sel = timeline_->selection();
    form_->show(sel.size() == 1 ? sel[0] : ElementPath{}, procedure_);
  });
  connect(timeline_, &TimelineWidget::seekRequested, this, [this](double s) { seek(s); });
  connect(timeline_, &TimelineWidget::durationRequested, this, [this](ElementPath p, double ticks) {
    apply([p, ticks](ProgramDocument& d) { pha::edit::setDuration(d, p, ticks); });
  });
  connect(timeline_, &TimelineWidget::transitionRequested, this, [this](ElementPath p, double ticks) {
    apply([p, ticks](ProgramDocument& d) { pha::edit::setTransition(d, p, ticks); });
  });
  connect(timeline_, &TimelineWidget::moveRequested, this, [this](ElementPath from, ElementPath parent, uint32_t i) {
    ElementPath moved;
    if (apply([&](ProgramDocument& d) { moved = d.moveElement(from, parent, i); })) timeline_->setSelection({moved});
  });
  connect(diagnostics_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
    const int line = item->data(Qt::UserRole).toInt(), column = item->data(Qt::UserRole + 1).toInt();
    if (auto p = session_->document().pathAt(line, column)) timeline_->setSelection({*p});
  });
  // menus and palette
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction(
      "&Save", this, [this] { save(); }, QKeySequence::Save);
  file->addAction("Save &As...", this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, "Save program", QString::fromStdString(session_->root()),
                                                   "PHA programs (*.pha)");
    if (!f.isEmpty()) saveAs(f);
  });
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);
  QMenu* edit = menuBar()->addMenu("&Edit");
  undo_ = edit->addAction(
      "&Undo", this, [this] { undo(); }, QKeySequence::Undo);
  redo_ = edit->addAction(
      "&Redo", this, [this] { redo(); }, QKeySequence::Redo);
  edit->addAction(
      "&Delete", this, [this] { deleteSelected(); }, QKeySequence::Delete);
  QToolBar* palette = addToolBar("Blocks");
  palette->setObjectName("palette");
  palette->addAction("Parallel", this, [this] { makeParallel(); })->setObjectName("makeParallel");
  palette->addAction("Equalise", this, [this] { equaliseSelected(); })->setObjectName("equalise");
  palette->addAction("Sequence", this, [this] { wrapSelection("sequence"); })->setObjectName("wrapSequence");
  palette->addAction("Repeat", this, [this] { wrapSelection("repeat"); })->setObjectName("wrapRepeat");
  palette->addAction("If", this, [this] { wrapSelection("if"); })->setObjectName("wrapIf");
  palette
      ->addAction("Parameter", this,
                  [this] {
                    bool ok = false;
                    const QString name =
                        QInputDialog::getText(this, "New parameter", "name", QLineEdit::Normal, "", &ok);
                    if (ok && !name.isEmpty()) addParameter(name.toStdString(), "1");
                  })
      ->setObjectName("addParameter");
  palette->addSeparator();
  palette->addAction(undo_);
  palette->addAction(redo_);

  // the entry procedure first, else the document's first
  const auto layouts = pha::edit::layoutProcedures(session_->document());
  editProcedure(session_->procedure());
  if (procedure_.empty() && !layouts.empty()) editProcedure(layouts.front().name);
}

StudioWindow::~StudioWindow() = default;

void StudioWindow::editProcedure(const std::string& name) {
  for (const auto& l : pha::edit::layoutProcedures(session_->document()))
    if (l.name == name) procedure_ = l.path;
  timeline_->setSelection({});
  refresh();
}

bool StudioWindow::apply(const std::function<void(ProgramDocument&)>& edit) {
  try {
    session_->apply(edit);
  } catch (const pha::edit::EditError& e) {
    showMessage(QString::fromStdString(e.what()));
    refresh();
    return false;
  } catch (const InputError& e) {
    showMessage(QString::fromStdString(e.what()));
    refresh();
    return false;
  }
  showMessage(QString::fromStdString(session_->document().undoLabel()));
  refresh();
  return true;
}

void StudioWindow::showMessage(const QString& text) {
  message_ = text;
  statusBar()->showMessage(text);
}

void StudioWindow::refresh() {
  const ProgramDocument& d = session_->document();
  // the procedure being edited may have moved (an include or load added before it)
  const std::string current =
      procedure_.empty() ? session_->procedure() : d.attribute(procedure_, "name").value_or(session_->procedure());
  const auto layouts = pha::edit::layoutProcedures(d);
  procedures_->clear();
  const pha::edit::ProcedureLayout* shown = nullptr;
  for (const auto& l : layouts) {
    procedures_->addItem(QString::fromStdString(l.name));
    if (l.name == current || (!shown && l.path == procedure_)) shown = &l;
  }
  if (shown) {
    procedure_ = shown->path;
    procedures_->setCurrentText(QString::fromStdString(shown->name));
    if (preview_) preview_->showProgram(*session_);
    timeline_->setProcedure(*shown, session_->tickLength(), shown->name == session_->procedure());
    if (preview_) {
      timeline_->setPlayed(preview_->played());
      timeline_->setPlayCursor(preview_->time());
    }
  }
  diagnostics_->clear();
  for (const Diagnostic& x : session_->diagnostics().items) {
    auto* item = new QListWidgetItem(QString::fromStdString(x.format()).trimmed(), diagnostics_);
    item->setData(Qt::UserRole, x.line);
    item->setData(Qt::UserRole + 1, x.column);
  }
  const auto& sel = timeline_->selection();
  form_->show(sel.size() == 1 ? sel[0] : ElementPath{}, procedure_);
  undo_->setEnabled(d.canUndo());
  redo_->setEnabled(d.canRedo());
  undo_->setText(d.canUndo() ? "&Undo " + QString::fromStdString(d.undoLabel()) : "&Undo");
  redo_->setText(d.canRedo() ? "&Redo " + QString::fromStdString(d.redoLabel()) : "&Redo");
  refreshTitle();
}

void StudioWindow::refreshTitle() {
  const ProgramDocument& d = session_->document();
  setWindowTitle(QString::fromStdString((d.path().empty() ? std::string("Untitled.pha") : d.path()) +
                                        (d.modified() ? " *" : "") + " — pha-studio"));
}

ElementPath StudioWindow::insertionParent(uint32_t* index) const {
  const ProgramDocument& d = session_->document();
  const auto& sel = timeline_->selection();
  if (!sel.empty()) {
    const ElementPath last = *std::max_element(sel.begin(), sel.end());
    const pha::edit::OutlineElement* e = d.element(last);
    if (e && isContainer(e->name)) {
      *index = uint32_t(e->children.size());
      return last;
    }
    if (e && !last.empty()) {
      *index = last.back() + 1;
      return ElementPath(last.begin(), last.end() - 1);
    }
  }
  const pha::edit::OutlineElement* p = d.element(procedure_);
  *index = p ? uint32_t(p->children.size()) : 0;
  return procedure_;
}

void StudioWindow::addPicked() {
  const auto clips = library_->pickedClips();
  const auto procs = library_->pickedProcedures();
  if (clips.empty() && procs.empty()) return;
  uint32_t index = 0;
  ElementPath parent = insertionParent(&index);
  ElementPath last;
  const double tick = session_->tickLength();
  const std::string self = session_->moduleName();
  const bool ok = apply([&](ProgramDocument& d) {
    d.beginGroup(clips.size() + procs.size() == 1 ? "add " + (clips.empty() ? procs[0]->name : clips[0]->name)
                                                  : "add " + std::to_string(clips.size() + procs.size()) + " calls");
    try {
      for (const auto* c : clips) {
        last = pha::edit::addClipCall(d, parent, index, *c, tick);
        parent.assign(last.begin(), last.end() - 1);  // a load added before it moves the procedure
        index = last.back() + 1;
      }
      for (const auto* p : procs) {
        last = pha::edit::addProcedureCall(d, parent, index, *p, self, 1.0);
        parent.assign(last.begin(), last.end() - 1);
        index = last.back() + 1;
      }
    } catch (...) {
      d.endGroup();
      throw;
    }
    d.endGroup();
  });
  if (ok) timeline_->setSelection({last});
}

void StudioWindow::makeParallel() {
  auto sel = timeline_->selection();
  if (sel.empty()) return showMessage("select the steps to play side by side");
  std::sort(sel.begin(), sel.end());
  const ElementPath parent(sel[0].begin(), sel[0].end() - 1);
  for (size_t i = 0; i < sel.size(); ++i)
    if (sel[i].size() != sel[0].size() || !std::equal(parent.begin(), parent.end(), sel[i].begin()) ||
        sel[i].back() != sel[0].back() + i)
      return showMessage("a parallel is made of consecutive steps of one sequence");
  ElementPath made;
  if (apply(
          [&](ProgramDocument& d) { made = pha::edit::makeParallel(d, parent, sel[0].back(), uint32_t(sel.size())); }))
    timeline_->setSelection({made});
}

void StudioWindow::wrapSelection(const std::string& kind) {
  auto sel = timeline_->selection();
  if (sel.empty()) return showMessage("select the steps the block holds");
  std::sort(sel.begin(), sel.end());
  const ElementPath parent(sel[0].begin(), sel[0].end() - 1);
  for (size_t i = 0; i < sel.size(); ++i)
    if (sel[i].size() != sel[0].size() || !std::equal(parent.begin(), parent.end(), sel[i].begin()) ||
        sel[i].back() != sel[0].back() + i)
      return showMessage("a block holds consecutive steps of one sequence");
  ElementPath made;
  if (apply([&](ProgramDocument& d) {
        made = pha::edit::wrapInBlock(d, parent, sel[0].back(), uint32_t(sel.size()), kind);
      }))
    timeline_->setSelection({made});
}

void StudioWindow::equaliseSelected() {
  const auto& sel = timeline_->selection();
  if (sel.size() != 1 || !session_->document().element(sel[0]) ||
      session_->document().element(sel[0])->name != "parallel")
    return showMessage("select a parallel to equalise its branches");
  const ElementPath p = sel[0];
  apply([p](ProgramDocument& d) { pha::edit::equaliseBranches(d, p); });
}

void StudioWindow::deleteSelected() {
  auto sel = timeline_->selection();
  if (sel.empty()) return;
  std::sort(sel.begin(), sel.end());
  if (apply([&](ProgramDocument& d) {
        d.beginGroup(sel.size() == 1 ? "delete " + d.element(sel[0])->name : "delete " + std::to_string(sel.size()));
        try {
          for (auto it = sel.rbegin(); it != sel.rend(); ++it) d.removeElement(*it);  // last first: paths stay valid
        } catch (...) {
          d.endGroup();
          throw;
        }
        d.endGroup();
      }))
    timeline_->setSelection({});
}

void StudioWindow::addParameter(const std::string& name, const std::string& defaultValue) {
  const ElementPath p = procedure_;
  apply([&](ProgramDocument& d) { pha::edit::addParam(d, p, name, defaultValue); });
}

void StudioWindow::undo() {
  session_->undo();
  timeline_->setSelection({});
  showMessage("undone");
  refresh();
}

void StudioWindow::redo() {
  session_->redo();
  timeline_->setSelection({});
  showMessage("redone");
  refresh();
}

bool StudioWindow::save() {
  if (session_->document().path().empty()) {
    const QString f = QFileDialog::getSaveFileName(this, "Save program", QString::fromStdString(session_->root()),
                                                   "PHA programs (*.pha)");
    return !f.isEmpty() && saveAs(f);
  }
  try {
    session_->save();
  } catch (const InputError& e) {
    showMessage(QString::fromStdString(e.what()));
    return false;
  }
  showMessage("saved " + QString::fromStdString(session_->document().path()));
  refreshTitle();
  return true;
}

bool StudioWindow::saveAs(const QString& path) {
  try {
    session_->saveAs(path.toStdString(), true);
  } catch (const InputError& e) {
    showMessage(QString::fromStdString(e.what()));
    return false;
  }
  showMessage("saved " + path);
  refresh();
  return true;
}

void StudioWindow::seek(double seconds) {
  if (preview_) {
    preview_->seek(seconds);
    timeline_->setPlayCursor(preview_->time());
  } else {
    timeline_->setPlayCursor(seconds);
  }
}

void StudioWindow::closeEvent(QCloseEvent* e) {
  if (!session_->document().modified()) return e->accept();
  const int answer =
      ask_ ? ask_()
           : QMessageBox::warning(this, "pha-studio", "The program has unsaved changes.",
                                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && !save())) return e->ignore();
  e->accept();
}

}  // namespace hanim::studio
