// pha-studio driven through its widgets as a user drives it (Qt Test): the original's walk built
// from two steps picked in the library, made a parallel of the steps and the arm swings with equal
// branches (pha-spec §9), a duration dragged on the timeline, a transition set in the form
// (R4.8), undo, save; the saved file is the program worked out below by hand, its timeline (pha
// timeline --json) the one worked out from R6.1, R6.2 and R9. Also: the round trip of every
// sample and test program through the studio, and the unsaved-changes question.
#include "core/atomic_file.h"
#include "pha/edit/program_layout.h"
#include "tests/support/test_util.h"
#include "tests/viewer/studio/driving.h"
#include "tests/viewer/studio/pictures.h"
#include "tests/viewer/studio/studio_test_main.h"
#include "tests/viewer/viewer_fixture.h"
#include "viewer/studio/block_form.h"
#include "viewer/studio/library_panel.h"
#include "viewer/studio/preview_panel.h"
#include "viewer/studio/studio_app.h"
#include "viewer/studio/studio_window.h"
#include "viewer/studio/timeline_widget.h"

#include <nlohmann/json.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPushButton>
#include <QToolBar>
#include <QTreeWidget>

#include <filesystem>
#include <iostream>
#include <sstream>

using hanim::pha::edit::ElementPath;
using hanim::studio::StudioWindow;
using namespace hanim::studio::test;

namespace {

namespace fs = std::filesystem;
const std::string kPrograms = std::string(HANIM_SOURCE_DIR) + "/samples/programs";

/// The window on `args` (pha-studio's command line); with `model`, a preview of it that draws
/// pha-view's timeline strip too, so that its picture is pha-view's.
std::unique_ptr<StudioWindow> openWindow(std::vector<std::string> args, const std::string& model = {}) {
  std::vector<const char*> argv{"pha-studio"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  const hanim::studio::StudioCommandLine cli = hanim::studio::parseStudioCommandLine(int(argv.size()), argv.data());
  hanim::studio::StudioInputs in = hanim::studio::openStudioInputs(cli, std::cerr);
  std::unique_ptr<hanim::studio::PreviewPanel> preview;
  if (!model.empty()) {
    hanim::studio::PreviewOptions o;
    o.models = {model};
    o.timelineStrip = true;
    preview = std::make_unique<hanim::studio::PreviewPanel>(o);
  }
  auto w = std::make_unique<StudioWindow>(std::move(in.session), std::move(preview));
  w->resize(1280, 800);
  w->show();
  if (!QTest::qWaitForWindowExposed(w.get())) std::cerr << "the window was not exposed\n";
  return w;
}

/// Searches the library, picks the one entry found and presses "Add to program".
void addFromLibrary(StudioWindow& w, const QString& query) {
  QLineEdit* search = w.library()->searchField();
  search->clear();
  QTest::keyClicks(search, query);
  QTreeWidget* tree = w.library()->tree();
  QTreeWidgetItem* clips = tree->topLevelItem(0);
  QCOMPARE(clips->childCount(), 1);
  const QRect r = tree->visualItemRect(clips->child(0));
  QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, QPoint(r.left() + 20, r.center().y()));
  QVERIFY(clips->child(0)->isSelected());
  QTest::mouseClick(w.library()->addButton(), Qt::LeftButton);
}

std::string timelineJson(const std::string& file) {
  const hanim::test::RunResult r =
      hanim::test::run({std::string(HANIM_BINARY_DIR) + "/pha/pha", "timeline", "--json", "--root", kPrograms, file});
  if (r.exitCode != 0) return "exit " + std::to_string(r.exitCode) + ": " + r.err;
  return r.out;
}

}  // namespace

class StudioWalk : public QObject {
  Q_OBJECT
 private slots:
  void buildTheWalkFromTheLibraryAndSaveIt() {
    const hanim::test::TempDir tmp;
    const hanim::viewer::test::WalkingMira mira = hanim::viewer::test::convertMira(tmp.path());
    if (!mira.skip.empty()) QSKIP(mira.skip.c_str());
    QVERIFY2(mira.error.empty(), mira.error.c_str());
    auto w = openWindow({"--root", kPrograms}, mira.mesh);
    QVERIFY(w->preview());
    addFromLibrary(*w, "movements1.Steps.left_step");
    // the new call is selected: the next one goes after it
    QCOMPARE(w->timeline()->selection(), (std::vector<ElementPath>{{1, 0}}));
    addFromLibrary(*w, "movements1.Steps.right_step");
    const ElementPath proc = w->editedProcedure();
    QCOMPARE(proc, (ElementPath{1}));
    // 0.55 s clips at 0.8 s per tick: 0.6875 ticks, snapped to 0.75 (R4.8)
    QCOMPARE(w->session().document().attribute({1, 1}, "duration").value_or(""), std::string("0.75"));
    QVERIFY(w->session().timeline());
    QCOMPARE(w->session().timeline()->seconds, 1.5 * 0.8);

    // the two steps: one sequence, then a parallel holding it
    clickBlock(*w, {1, 0});
    clickBlock(*w, {1, 1}, Qt::ControlModifier);
    palette(*w, "wrapSequence");
    QCOMPARE(w->session().document().element({1, 0})->name, std::string("sequence"));
    palette(*w, "makeParallel");
    QCOMPARE(w->session().document().element({1, 0})->name, std::string("parallel"));
    // the arm swings: added inside the parallel (it is selected), as a second sequence
    addFromLibrary(*w, "left_arm_swing");
    const ElementPath proc2 = w->editedProcedure();  // the Arms load went in before the procedure
    QCOMPARE(proc2, (ElementPath{2}));
    addFromLibrary(*w, "right_arm_swing");
    clickBlock(*w, {2, 0, 1});
    clickBlock(*w, {2, 0, 2}, Qt::ControlModifier);
    palette(*w, "wrapSequence");
    // the arms' branch drives the arms (§9 preset "arms"): chosen in the form's body-part list
    clickBlock(*w, {2, 0, 1});
    auto* parts = w->form()->findChild<QComboBox*>("jointsPreset");
    QVERIFY(parts);
    parts->setCurrentIndex(parts->findText("arms"));
    emit parts->activated(parts->currentIndex());
    QCOMPARE(w->session().document().attribute({2, 0, 1}, "joints").value_or(""), std::string("l_shoulder r_shoulder"));
    // equal branches: the longest is the arm swings, 2 + 2 ticks
    clickBlock(*w, {2, 0});
    palette(*w, "equalise");
    QCOMPARE(w->session().document().attribute({2, 0}, "duration").value_or(""), std::string("4"));
    const auto& lanes = w->timeline()->procedure().laneNames;
    QVERIFY(lanes.size() >= 3);
    QCOMPARE(lanes[1], std::string("whole body"));
    QCOMPARE(lanes[2], std::string("arms"));

    // a transition after the left step, in the form: automatic off, 0.25 ticks
    const ElementPath left{2, 0, 0, 0};
    clickBlock(*w, left);
    auto* automatic = w->form()->findChild<QCheckBox*>("automaticTransition");
    QVERIFY(automatic && automatic->isChecked());
    QTest::mouseClick(automatic, Qt::LeftButton);
    auto* length = w->form()->findChild<QDoubleSpinBox*>("field_transition");
    QVERIFY(length && length->isEnabled());
    length->setValue(0.25);
    QCOMPARE(w->session().document().attribute(left, "transition").value_or(""), std::string("0.25"));
    // a duration, dragged: the left step's right edge 1.5 ticks (of the procedure) further
    const QRect r = w->timeline()->blockRect(left);
    const int dx = w->timeline()->xOfTicks(1.5) - w->timeline()->xOfTicks(0.0);
    const QPoint edge(r.right(), r.top() + 2);  // the upper half of the edge: the duration
    drag(w->timeline(), edge, edge + QPoint(dx, 0));
    // the branch is stretched by 4 / 1.5 (R9), so 1.5 ticks of the procedure are 0.5625 of the
    // call's own: 0.75 + 0.5625 = 1.3125, snapped to 1.25
    QCOMPARE(QString::fromStdString(w->session().document().attribute(left, "duration").value_or("")), QString("1.25"));
    // undo the drag
    QCOMPARE(w->session().document().undoLabel(), std::string("change duration"));
    w->undo();
    QCOMPARE(w->session().document().attribute(left, "duration").value_or(""), std::string("0.75"));
    QCOMPARE(w->session().document().attribute(left, "transition").value_or(""), std::string("0.25"));

    // a transition dragged: the lower half of the right step's edge, 0.8 ticks (of the procedure)
    // out: the window straddles the edge, so twice that in the stretched call's ticks, snapped:
    // 2 x 0.8 x 1.5 / 4 = 0.6 -> 0.5
    const ElementPath right{2, 0, 0, 1};
    const QRect rr = w->timeline()->blockRect(right);
    const int half = w->timeline()->xOfTicks(0.8) - w->timeline()->xOfTicks(0.0);
    const QPoint lower(rr.right(), rr.bottom() - 1);
    drag(w->timeline(), lower, lower + QPoint(half, 0));
    QCOMPARE(QString::fromStdString(w->session().document().attribute(right, "transition").value_or("")),
             QString("0.5"));
    w->undo();
    QVERIFY(!w->session().document().attribute(right, "transition"));

    const std::string file = tmp.file("Walk.pha");
    QVERIFY(w->saveAs(QString::fromStdString(file)));
    QVERIFY(!w->session().document().modified());
    const std::string expected =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<pha tickLength=\"0.8\">\n"
        "  <load src=\"feet_movements1.Steps\"/>\n"
        "  <load src=\"arm_movements.Arms\"/>\n"
        "  <procedure name=\"main\">\n"
        "    <parallel duration=\"4\">\n"
        "      <sequence>\n"
        "        <call name=\"feet_movements1.Steps.left_step\" duration=\"0.75\" transition=\"0.25\"/>\n"
        "        <call name=\"feet_movements1.Steps.right_step\" duration=\"0.75\"/>\n"
        "      </sequence>\n"
        "      <sequence joints=\"l_shoulder r_shoulder\">\n"
        "        <call name=\"arm_movements.Arms.left_arm_swing\" duration=\"2\"/>\n"
        "        <call name=\"arm_movements.Arms.right_arm_swing\" duration=\"2\"/>\n"
        "      </sequence>\n"
        "    </parallel>\n"
        "  </procedure>\n"
        "</pha>\n";
    QCOMPARE(hanim::readFile(file), expected);
    // the linked timeline, worked out by hand: 4 ticks of 0.8 s; the steps' branch (1.5 ticks)
    // stretched to 4 (R9, R6.2): each step 2 ticks = 1.6 s, the transition 0.25 x 8/3 ticks
    const nlohmann::json t = nlohmann::json::parse(timelineJson(file));
    QCOMPARE(t["seconds"].get<double>(), 3.2);
    std::map<std::string, std::pair<double, double>> clips;  // clip -> (start, seconds)
    for (const auto& c : t["clips"]) clips[c["clip"].get<std::string>()] = {c["start"], c["seconds"]};
    QCOMPARE(clips.size(), size_t(4));
    QVERIFY(std::abs(clips["feet_movements1.Steps.right_step"].first - 1.6) < 1e-9);
    QVERIFY(std::abs(clips["feet_movements1.Steps.right_step"].second - 1.6) < 1e-9);
    QVERIFY(std::abs(clips["arm_movements.Arms.right_arm_swing"].first - 1.6) < 1e-9);
    for (const auto& c : t["clips"])
      if (c["clip"] == "feet_movements1.Steps.left_step")
        QVERIFY(std::abs(c["transition"]["seconds"].get<double>() - 0.25 * 8.0 / 3.0 * 0.8) < 1e-9);
    // and the file passes `pha check`
    const hanim::test::RunResult check =
        hanim::test::run({std::string(HANIM_BINARY_DIR) + "/pha/pha", "check", "--root", kPrograms, file});
    QCOMPARE(check.exitCode, 0);
    // and the schema (xmllint, libxml2's own RELAX NG validator)
    const hanim::test::RunResult schema = hanim::test::run(
        {"xmllint", "--noout", "--relaxng", std::string(HANIM_SOURCE_DIR) + "/pha/schema/pha.rng", file});
    QVERIFY2(schema.exitCode == 0, schema.err.c_str());

    // the preview plays the saved program as pha-view plays it: the same picture at two times
    hanim::studio::PreviewPanel& preview = *w->preview();
    preview.setPlaying(false);
    const QSize size = preview.view()->size();
    std::vector<hanim::studio::test::RgbImage> pictures;
    for (const double t : {0.8, 2.4}) {
      w->seek(t);
      QCOMPARE(preview.time(), t);
      QCOMPARE(w->timeline()->playCursor(), t);
      const auto mine = hanim::studio::test::rgbOf(preview.picture());
      const std::string png = tmp.file("pha-view-" + std::to_string(int(t * 10)) + ".png");
      const auto r = hanim::test::run({HANIM_BINARY_DIR "/viewer/pha-view", file, "--root", kPrograms, "--model",
                                       mira.mesh, "--offscreen", "--time", std::to_string(t), "--screenshot", png,
                                       "--size", std::to_string(size.width()) + "x" + std::to_string(size.height())});
      QVERIFY2(r.exitCode == 0, r.err.c_str());
      const auto theirs = hanim::test::decodePng(hanim::test::readText(png));
      QCOMPARE(theirs.width, mine.width);
      QCOMPARE(theirs.height, mine.height);
      const auto boxes = hanim::studio::test::comparedBoxes(preview.viewer());
      const long off = hanim::studio::test::differing(mine, theirs, boxes, 8);
      QVERIFY2(off * 1000 < hanim::studio::test::area(boxes), (std::to_string(off) + " pixels differ").c_str());
      pictures.push_back(mine);
    }
    // a click on the as-played strip seeks there (to the pixel: 0.8 s per tick)
    const double tick = 2.0;
    QTest::mouseClick(w->timeline(), Qt::LeftButton, {},
                      QPoint(w->timeline()->xOfTicks(tick), w->timeline()->playedY()));
    const double perPixel = 0.8 / double(w->timeline()->xOfTicks(1.0) - w->timeline()->xOfTicks(0.0));
    QVERIFY2(std::abs(preview.time() - tick * 0.8) <= perPixel, std::to_string(preview.time()).c_str());
    QCOMPARE(w->timeline()->playCursor(), preview.time());
    // and the figure moved between them (the comparison can fail)
    QVERIFY(hanim::studio::test::differingPixels(pictures[0], pictures[1], preview.viewer().viewBox(), 30) > 500);
    w->close();
  }

  void everySampleAndTestProgramSavedUnchangedIsByteIdentical() {
    const hanim::test::TempDir tmp;
    int n = 0;
    for (const char* top : {"samples", "tests"}) {
      for (const auto& f : fs::recursive_directory_iterator(std::string(HANIM_SOURCE_DIR) + "/" + top)) {
        if (!f.is_regular_file() || f.path().extension() != ".pha") continue;
        const std::string original = hanim::readFile(f.path().string());
        if (original.find("<pha") == std::string::npos) continue;
        const std::string out = tmp.file(std::to_string(n++) + ".pha");
        const hanim::test::RunResult r = hanim::test::run(
            {std::string(HANIM_BINARY_DIR) + "/viewer/pha-studio", f.path().string(), "--resave", out});
        if (r.exitCode == 2) {  // not XML: the studio refuses it and writes nothing
          QVERIFY2(!hanim::test::fileExists(out), f.path().c_str());
          continue;
        }
        QVERIFY2(hanim::test::fileExists(out), (f.path().string() + ": " + r.err).c_str());
        QVERIFY2(hanim::readFile(out) == original, f.path().c_str());
      }
    }
    QVERIFY(n > 40);
  }

  void closingWithUnsavedChangesAsks() {
    const hanim::test::TempDir tmp;
    const std::string file = tmp.file("Walks.pha");
    hanim::writeFileAtomic(file, hanim::readFile(kPrograms + "/Walks.pha"), false);
    auto w = openWindow({file, "--root", kPrograms});
    int asked = 0;
    w->setCloseQuestion([&] {
      ++asked;
      return int(QMessageBox::Cancel);
    });
    QVERIFY(w->close());  // nothing changed: no question
    QCOMPARE(asked, 0);
    w->show();
    clickBlock(*w, {7, 0});  // main's first call
    w->deleteSelected();
    QVERIFY(w->session().document().modified());
    QVERIFY(!w->close());  // cancelled: stays open, nothing written
    QCOMPARE(asked, 1);
    QCOMPARE(hanim::readFile(file), hanim::readFile(kPrograms + "/Walks.pha"));
    w->setCloseQuestion([] { return int(QMessageBox::Save); });
    QVERIFY(w->close());
    QVERIFY(hanim::readFile(file) != hanim::readFile(kPrograms + "/Walks.pha"));
  }
};

HANIM_STUDIO_TEST_MAIN(StudioWalk)
#include "studio_walk_test.moc"
