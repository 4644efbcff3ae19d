// pha-studio's library, reordering and language-2 blocks driven through the widgets (Qt Test): a
// choice that would make the program call itself through a module it includes is refused with the
// chain (R5.3); dragging a block reorders its sequence (R6.1); blocks from the palette — repeat,
// if, a param and its use — link to the timeline worked out by hand (R10.1, R10.7, R10.8).
#include "core/atomic_file.h"
#include "core/ogre_xml.h"
#include "tests/support/test_util.h"
#include "tests/viewer/studio/driving.h"
#include "tests/viewer/studio/studio_test_main.h"
#include "viewer/studio/block_form.h"
#include "viewer/studio/library_panel.h"
#include "viewer/studio/studio_app.h"
#include "viewer/studio/studio_window.h"
#include "viewer/studio/timeline_widget.h"

#include <QLineEdit>
#include <QMouseEvent>
#include <QPushButton>
#include <QToolBar>
#include <QTreeWidget>

#include <filesystem>
#include <iostream>

using hanim::pha::edit::ElementPath;
using hanim::studio::StudioWindow;
using namespace hanim::studio::test;

namespace {

/// ROOT with a one-clip file (clips.Moves.step, 1 s) and two modules: A includes B and its walk
/// calls B.x; B loads the clip and its x plays it.
void writeRoot(const std::string& root) {
  std::filesystem::create_directories(root + "/clips");
  hanim::Skeleton s;
  s.bones.push_back({"humanoid_root", -1, {}});
  hanim::Clip c;
  c.name = "step";
  c.length = 1.0f;
  hanim::Track t;
  t.bone = "humanoid_root";
  t.keys.push_back({0.0f, {}});
  t.keys.push_back({1.0f, {}});
  c.tracks.push_back(t);
  hanim::writeFileAtomic(root + "/clips/Moves.skeleton.xml", hanim::writeSkeletonXml(s, {c}), false);
  hanim::writeFileAtomic(root + "/A.pha",
                         "<pha tickLength=\"1\">\n  <include src=\"B\"/>\n  <procedure name=\"walk\">\n"
                         "    <call name=\"B.x\" duration=\"1\"/>\n  </procedure>\n</pha>\n",
                         false);
  hanim::writeFileAtomic(root + "/B.pha",
                         "<pha tickLength=\"0.5\">\n  <load src=\"clips.Moves\"/>\n  <procedure name=\"x\">\n"
                         "    <call name=\"clips.Moves.step\" duration=\"1\"/>\n  </procedure>\n"
                         "  <procedure name=\"main\">\n    <call name=\"x\" duration=\"2\"/>\n  </procedure>\n</pha>\n",
                         false);
}

std::unique_ptr<StudioWindow> openWindow(const std::string& file, const std::string& root) {
  std::vector<const char*> argv{"pha-studio", file.c_str(), "--root", root.c_str()};
  const auto cli = hanim::studio::parseStudioCommandLine(int(argv.size()), argv.data());
  auto in = hanim::studio::openStudioInputs(cli, std::cerr);
  auto w = std::make_unique<StudioWindow>(std::move(in.session));
  w->resize(1280, 800);
  w->show();
  if (!QTest::qWaitForWindowExposed(w.get())) std::cerr << "the window was not exposed\n";
  return w;
}

void pickInLibrary(StudioWindow& w, const QString& query, int expected = 1) {
  QLineEdit* search = w.library()->searchField();
  search->clear();
  QTest::keyClicks(search, query);
  QTreeWidget* tree = w.library()->tree();
  int found = 0;
  for (int i = 0; i < tree->topLevelItemCount(); ++i) found += tree->topLevelItem(i)->childCount();
  QCOMPARE(found, expected);
  for (int i = 0; i < tree->topLevelItemCount(); ++i)
    if (tree->topLevelItem(i)->childCount() > 0) {
      const QRect r = tree->visualItemRect(tree->topLevelItem(i)->child(0));
      QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, QPoint(r.left() + 20, r.center().y()));
    }
}

/// Types `text` into the form's field `name` and finishes the edit (Enter).
void typeInForm(StudioWindow& w, const char* name, const QString& text) {
  auto* f = w.form()->findChild<QLineEdit*>(name);
  QVERIFY2(f, name);
  f->selectAll();
  QTest::keyClicks(f, text);
  QTest::keyClick(f, Qt::Key_Return);
}

double seconds(StudioWindow& w) { return w.session().timeline() ? w.session().timeline()->seconds : -1.0; }

}  // namespace

class StudioBlocks : public QObject {
  Q_OBJECT
 private slots:
  void aCallThatWouldMakeTheProgramCallItselfIsRefusedWithTheChain() {
    const hanim::test::TempDir tmp;
    writeRoot(tmp.path());
    auto w = openWindow(tmp.file("B.pha"), tmp.path());
    QCOMPARE(seconds(*w), 2 * 0.5);
    w->editProcedure("x");
    const std::string before = w->session().document().text();
    pickInLibrary(*w, "A.walk");
    QTest::mouseClick(w->library()->addButton(), Qt::LeftButton);
    QCOMPARE(w->session().document().text(), before);  // refused: nothing changed
    QVERIFY2(w->lastMessage().contains("B.x -> A.walk -> B.x"), qPrintable(w->lastMessage()));
    QVERIFY(!w->session().document().canUndo());
    QCOMPARE(seconds(*w), 1.0);  // still links
  }

  void dragReordersAndPaletteBlocksLinkAsWorkedOut() {
    const hanim::test::TempDir tmp;
    writeRoot(tmp.path());
    auto w = openWindow(tmp.file("B.pha"), tmp.path());
    const ElementPath main{2};
    QCOMPARE(w->editedProcedure(), main);
    // two steps after x, each as long as the clip (1 s = 2 ticks of 0.5 s): 2 + 2 + 2 ticks
    pickInLibrary(*w, "Moves.step");
    QTest::mouseClick(w->library()->addButton(), Qt::LeftButton);
    QTest::mouseClick(w->library()->addButton(), Qt::LeftButton);
    QCOMPARE(seconds(*w), 6 * 0.5);
    QCOMPARE(w->session().document().attribute({2, 2}, "name").value_or(""), std::string("clips.Moves.step"));
    // drag the last step to the front: step, x, step
    const QRect last = w->timeline()->blockRect({2, 2});
    drag(w->timeline(), QPoint(last.center().x(), last.top() + 2),
         QPoint(w->timeline()->xOfTicks(0.2), last.top() + 2));
    QCOMPARE(w->session().document().attribute({2, 0}, "name").value_or(""), std::string("clips.Moves.step"));
    QCOMPARE(w->session().document().attribute({2, 1}, "name").value_or(""), std::string("x"));
    QCOMPARE(w->session().document().undoLabel(), std::string("move call"));
    // x in a repeat block, 3 times (R10.8): 2 + 3 x 2 + 2 = 10 ticks
    clickBlock(*w, {2, 1});
    palette(*w, "wrapRepeat");
    QCOMPARE(w->session().document().element({2, 1})->name, std::string("repeat"));
    typeInForm(*w, "field_count", "3");
    QCOMPARE(seconds(*w), 10 * 0.5);
    // a param n (default 2) as the count (R10.1, R10.4): 2 + 2 x 2 + 2 = 8 ticks
    w->timeline()->setSelection({});
    w->addParameter("n", "2");
    QCOMPARE(w->session().document().element({2, 0})->name, std::string("param"));
    clickBlock(*w, {2, 2});
    typeInForm(*w, "field_count", "{n}");
    QCOMPARE(seconds(*w), 8 * 0.5);
    // the param's default in the procedure's form: 4 -> 2 + 8 + 2 = 12 ticks
    w->timeline()->setSelection({});
    typeInForm(*w, "param_n", "4");
    QCOMPARE(seconds(*w), 12 * 0.5);
    // the last step only when n > 4 (R10.7): false, so 10 ticks
    clickBlock(*w, {2, 3});
    palette(*w, "wrapIf");
    typeInForm(*w, "field_test", "{n > 4}");
    QCOMPARE(seconds(*w), 10 * 0.5);
    QVERIFY2(w->session().diagnostics().items.empty(), w->session().diagnostics().format().c_str());
    // undo all of it, one edit at a time, back to the file as read
    while (w->session().document().canUndo()) w->undo();
    QCOMPARE(w->session().document().text(), hanim::readFile(tmp.file("B.pha")));
    QCOMPARE(seconds(*w), 2 * 0.5);
  }
};

HANIM_STUDIO_TEST_MAIN(StudioBlocks)
#include "studio_blocks_test.moc"
