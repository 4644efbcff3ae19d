// The studio's preview (viewer/studio/preview_panel.h) driven as the studio drives it: its
// picture against pha-view's screenshot of the same program, an edit from unsaved text, a broken
// edit, and the viewer's keys through Qt key events.
#include "viewer/studio/preview_panel.h"
#include "pha/edit/edit_session.h"
#include "pha/linker.h"
#include "pha/loader.h"
#include "tests/support/png_image.h"
#include "tests/viewer/studio/pictures.h"
#include "tests/viewer/studio/studio_test_main.h"
#include "tests/viewer/viewer_fixture.h"
#include "viewer/studio/studio_window.h"
#include "viewer/studio/timeline_widget.h"
#include "viewer/viewer.h"
#include "viewer/x3d_clip_tool.h"

#include <QVTKOpenGLNativeWidget.h>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTest>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

using namespace hanim;
using hanim::studio::PreviewOptions;
using hanim::studio::PreviewPanel;
using hanim::test::RgbImage;
using namespace hanim::studio::test;

namespace {

constexpr int kWidth = 480, kHeight = 360;

// Walks.pha with main replaced by `body`.
std::string walksWithMain(const std::string& walks, const std::string& body) {
  std::string text = walks;
  const size_t from = text.find("<procedure name=\"main\">");
  const size_t to = text.find("</procedure>", from);
  return text.replace(from, to - from, "<procedure name=\"main\">\n" + body + "  ");
}

}  // namespace

class PreviewPanelTest : public QObject {
  Q_OBJECT

  hanim::test::TempDir dir_;
  viewer::test::WalkingMira mira_;

  std::unique_ptr<PreviewPanel> panel(bool strip) {
    PreviewOptions o;
    o.models = {mira_.mesh};
    o.size = QSize(kWidth, kHeight);
    o.timelineStrip = strip;
    auto p = std::make_unique<PreviewPanel>(o);
    p->resize(kWidth, kHeight);
    p->show();
    if (!QTest::qWaitForWindowExposed(p.get())) return nullptr;
    return p;
  }
  viewer::PhaProgramSpec walks() const {
    return {mira_.program, std::filesystem::path(mira_.program).parent_path().string(), "main"};
  }

 private slots:
  void initTestCase() {
    // the viewer converts the samples' .x3d clip files with this build's x3d2ogre (ctest sets it too)
    ::setenv("HANIM_X3D2OGRE", HANIM_BINARY_DIR "/converters/x3d2ogre", 0);
    mira_ = viewer::test::convertMira(dir_.path());
    if (!mira_.skip.empty()) QSKIP(mira_.skip.c_str());
    QVERIFY2(mira_.error.empty(), mira_.error.c_str());
  }

  // The panel draws what pha-view draws: the same program, model, size and time give the same
  // picture (MSAA is off in both), at two times whose poses differ.
  void pictureEqualsPhaViewScreenshot() {
    auto p = panel(true);
    QVERIFY(p);
    QVERIFY2(p->setProgram(walks()), p->diagnostics().format().c_str());
    QCOMPARE(p->view()->size(), QSize(kWidth, kHeight));
    p->setPlaying(false);
    std::vector<RgbImage> pictures;
    for (const double t : {1.0, 3.2}) {
      p->seek(t);
      QCOMPARE(p->time(), t);
      const RgbImage mine = rgbOf(p->picture());
      QCOMPARE(mine.width, kWidth);
      QCOMPARE(mine.height, kHeight);
      const std::string png = dir_.file("pha-view-" + std::to_string(int(t * 10)) + ".png");
      const auto r = hanim::test::run({HANIM_BINARY_DIR "/viewer/pha-view", mira_.program, "--model", mira_.mesh,
                                       "--offscreen", "--time", std::to_string(t), "--screenshot", png, "--size",
                                       std::to_string(kWidth) + "x" + std::to_string(kHeight), "--force"});
      QVERIFY2(r.exitCode == 0, r.err.c_str());
      const RgbImage theirs = hanim::test::decodePng(hanim::test::readText(png));
      QCOMPARE(theirs.width, kWidth);
      QCOMPARE(theirs.height, kHeight);
      const auto boxes = comparedBoxes(p->viewer());
      const long off = differing(mine, theirs, boxes, 8);
      QVERIFY2(off * 1000 < area(boxes), (std::to_string(off) + " pixels differ at t = " + std::to_string(t)).c_str());
      qInfo("t = %g: %ld of %ld pixels differ from pha-view's", t, off, area(boxes));
      // the viewer's own read-back (key S, Viewer::capture) gives the same picture in the widget
      const viewer::Image captured = p->viewer().capture();
      QCOMPARE(captured.width, kWidth);
      QCOMPARE(captured.height, kHeight);
      RgbImage viaVtk;
      viaVtk.width = captured.width;
      viaVtk.height = captured.height;
      viaVtk.rgb = captured.rgb;
      QCOMPARE(differing(mine, viaVtk, {{0, 0, kWidth - 1, kHeight - 1}}, 0), 0L);
      pictures.push_back(mine);
    }
    // the figure moved between the two times: the pictures differ where it is
    const long moved = differingPixels(pictures[0], pictures[1], p->viewer().viewBox(), 30);
    qInfo("%ld pixels differ between the two times", moved);
    QVERIFY2(moved > 500, std::to_string(moved).c_str());
  }

  // Resized, the view lays the HUD out and frames the camera again for its new shape: what
  // pha-view draws at that size.
  void aResizedViewDrawsAsPhaViewAtThatSize() {
    auto p = panel(true);
    QVERIFY(p);
    QVERIFY2(p->setProgram(walks()), p->diagnostics().format().c_str());
    p->setPlaying(false);
    p->seek(3.2);
    const RgbImage small = rgbOf(p->picture());
    const QSize bigger(600, 420);
    p->resize(bigger);
    QTRY_COMPARE(p->view()->size(), bigger);
    const RgbImage mine = rgbOf(p->picture());
    QCOMPARE(mine.width, bigger.width());
    QCOMPARE(mine.height, bigger.height());
    QVERIFY(small.width != mine.width);
    const std::string png = dir_.file("pha-view-resized.png");
    const auto r =
        hanim::test::run({HANIM_BINARY_DIR "/viewer/pha-view", mira_.program, "--model", mira_.mesh, "--offscreen",
                          "--time", "3.2", "--screenshot", png, "--size", "600x420", "--force"});
    QVERIFY2(r.exitCode == 0, r.err.c_str());
    const RgbImage theirs = hanim::test::decodePng(hanim::test::readText(png));
    const auto boxes = comparedBoxes(p->viewer());
    const long off = differing(mine, theirs, boxes, 8);
    qInfo("resized: %ld of %ld pixels differ from pha-view's", off, area(boxes));
    QVERIFY2(off * 1000 < area(boxes), std::to_string(off).c_str());
  }

  // pha-view's options make the panel's options (previewOptions of mergeSettings): a model found
  // by name in --resources, blend mode 1, SLERP, no transitions; the picture is still pha-view's,
  // and differs from the one with the default options.
  void phaViewOptionsGiveThePhaViewPicture() {
    const std::vector<std::string> options{"--model", "Mira.mesh.xml", "--resources",     dir_.path(), "--mode",
                                           "1",       "--slerp",       "--no-transitions"};
    std::vector<std::string> args{"pha-view", mira_.program};
    args.insert(args.end(), options.begin(), options.end());
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    const viewer::ViewSettings settings =
        viewer::mergeSettings(viewer::parseCommandLine(int(argv.size()), argv.data()), nullptr);
    PreviewOptions o = studio::previewOptions(settings);
    QCOMPARE(o.models, std::vector<std::string>{dir_.file("Mira.mesh.xml")});
    QCOMPARE(o.play.blendMode, 1);
    QVERIFY(o.play.interpolation.slerp && !o.play.transitions);
    o.size = QSize(kWidth, kHeight);
    o.timelineStrip = true;
    PreviewPanel p(o);
    p.show();
    QVERIFY(QTest::qWaitForWindowExposed(&p));
    QVERIFY2(p.setProgram(walks()), p.diagnostics().format().c_str());
    p.setPlaying(false);
    // just after the walk turns left (at 14.1 ticks of 0.8 s = 11.28 s): inside the transition
    // into the turn in mode 2, after it in mode 1, and turning at once without transitions
    const double t = 11.32;
    p.seek(t);
    const RgbImage mine = rgbOf(p.picture());
    const std::string png = dir_.file("pha-view-options.png");
    args.insert(args.end(), {"--offscreen", "--time", std::to_string(t), "--screenshot", png, "--size",
                             std::to_string(kWidth) + "x" + std::to_string(kHeight), "--force"});
    args[0] = HANIM_BINARY_DIR "/viewer/pha-view";
    const auto r = hanim::test::run(args);
    QVERIFY2(r.exitCode == 0, r.err.c_str());
    const RgbImage theirs = hanim::test::decodePng(hanim::test::readText(png));
    const auto boxes = comparedBoxes(p.viewer());
    const long off = differing(mine, theirs, boxes, 8);
    QVERIFY2(off * 1000 < area(boxes), std::to_string(off).c_str());

    p.setPlaySettings(viewer::PlaySettings{});  // the defaults: mode 2, NLERP, transitions
    QCOMPARE(p.viewer().settings().blendMode, 2);
    const RgbImage defaults = rgbOf(p.picture());
    const long changed = differingPixels(mine, defaults, p.viewer().viewBox(), 30);
    qInfo("%ld pixels differ from the default options' picture", changed);
    QVERIFY2(changed > 50, std::to_string(changed).c_str());
  }

  // An edit in unsaved text (an overlay over the disk) plays at once; a broken one keeps the last
  // good program and says where it is broken.
  void editsFromUnsavedTextAndBrokenEdits() {
    auto p = panel(false);
    QVERIFY(p);
    QVERIFY2(p->setProgram(walks()), p->diagnostics().format().c_str());
    const size_t readOnce = p->cache().clipFiles.misses();
    QVERIFY(readOnce >= 2);  // Steps and Cool_Steps at least
    p->setPlaying(false);
    p->seek(2.0);
    const RgbImage before = rgbOf(p->picture());
    const double walkLength = p->length();

    const std::string onDisk = hanim::test::readText(mira_.program);
    pha::OverlayFiles edited;
    edited.set(mira_.program, walksWithMain(onDisk, "    <call name=\"turn_left\" duration=\"4\"/>\n"));
    QSignalSpy moved(p.get(), &PreviewPanel::timeChanged);
    QVERIFY2(p->setProgram(walks(), &edited), p->diagnostics().format().c_str());
    QCOMPARE(p->time(), 2.0);                     // the time is kept
    QVERIFY(std::abs(p->length() - 3.2) < 1e-9);  // 4 ticks of 0.8 s
    QVERIFY(p->length() < walkLength);
    QCOMPARE(hanim::test::readText(mira_.program), onDisk);  // the file on disk is untouched
    // no clip file was read again for the edit
    QCOMPARE(p->cache().clipFiles.misses(), readOnce);
    QVERIFY(p->cache().clipFiles.hits() >= 2);
    const RgbImage turned = rgbOf(p->picture());
    const auto view = p->viewer().viewBox();
    const long changed = differingPixels(before, turned, view, 30);
    QVERIFY2(changed > 500, std::to_string(changed).c_str());

    // line 23 calls a procedure that does not exist
    std::string broken = walksWithMain(onDisk, "    <call name=\"no_such_walk\" duration=\"2\"/>\n");
    const int brokenLine = 1 + int(std::count(broken.begin(), broken.begin() + broken.find("no_such_walk"), '\n'));
    edited.set(mira_.program, broken);
    QVERIFY(!p->setProgram(walks(), &edited));
    QVERIFY(p->hasProgram());
    bool found = false;
    for (const Diagnostic& d : p->diagnostics().items)
      if (d.severity == Severity::Error && d.line == brokenLine && d.file == mira_.program) found = true;
    QVERIFY2(found, (std::to_string(brokenLine) + ": " + p->diagnostics().format()).c_str());
    QVERIFY(p->viewer().errorText().find("no_such_walk") != std::string::npos);
    // the turn keeps playing, at the same time
    QCOMPARE(p->time(), 2.0);
    QVERIFY(std::abs(p->length() - 3.2) < 1e-9);
    const RgbImage still = rgbOf(p->picture());
    QCOMPARE(differingPixels(turned, still, view, 8), 0L);
    QVERIFY(moved.isEmpty());  // nothing moved the time
  }

  // The viewer's keys (docs/viewer.md) as Qt key events on the panel and on its view.
  void keysAreThePhaViewKeys() {
    auto p = panel(false);
    QVERIFY(p);
    QVERIFY2(p->setProgram(walks()), p->diagnostics().format().c_str());
    p->setPlaying(false);
    p->seek(1.0);
    QSignalSpy times(p.get(), &PreviewPanel::timeChanged);
    QSignalSpy plays(p.get(), &PreviewPanel::playingChanged);
    const double frame = p->viewer().options().frameSeconds;

    QTest::keyClick(p.get(), Qt::Key_Period);  // one frame forward (paused)
    QVERIFY(std::abs(p->time() - (1.0 + frame)) < 1e-12);
    QTest::keyClick(p.get(), Qt::Key_Comma);
    QTest::keyClick(p.get(), Qt::Key_Comma);  // two back
    QVERIFY(std::abs(p->time() - (1.0 - frame)) < 1e-12);
    QCOMPARE(times.count(), 3);
    QCOMPARE(times.last().at(0).toDouble(), p->time());

    // Left / Right: the camera goes round the figures by 10 degrees; the clock stays
    vtkCamera* cam = p->viewer().renderer()->GetActiveCamera();
    double before[3], after[3], focal[3];
    cam->GetPosition(before);
    cam->GetFocalPoint(focal);
    QTest::keyClick(p->view(), Qt::Key_Right);
    cam->GetPosition(after);
    // about the view-up axis through the focal point, which is at right angles to the line of sight
    double dot = 0.0, n0 = 0.0, n1 = 0.0;
    for (int k = 0; k < 3; ++k) {
      dot += (before[k] - focal[k]) * (after[k] - focal[k]);
      n0 += (before[k] - focal[k]) * (before[k] - focal[k]);
      n1 += (after[k] - focal[k]) * (after[k] - focal[k]);
    }
    const double turned = std::acos(std::clamp(dot / std::sqrt(n0 * n1), -1.0, 1.0)) * 180.0 / M_PI;
    QVERIFY2(std::abs(turned - 10.0) < 1e-6, std::to_string(turned).c_str());
    QTest::keyClick(p.get(), Qt::Key_Left);
    cam->GetPosition(after);
    QVERIFY(std::abs(after[0] - before[0]) < 1e-9 && std::abs(after[2] - before[2]) < 1e-9);
    QVERIFY(std::abs(p->time() - (1.0 - frame)) < 1e-12);

    // P plays (the timer moves the time) and pauses again; Space restarts
    QVERIFY(!p->playing());
    QTest::keyClick(p.get(), Qt::Key_P);
    QVERIFY(p->playing());
    QCOMPARE(plays.count(), 1);
    const double started = p->time();
    QTRY_VERIFY_WITH_TIMEOUT(p->time() > started + 0.1, 5000);
    QTest::keyClick(p->view(), Qt::Key_P);
    QVERIFY(!p->playing());
    QCOMPARE(plays.count(), 2);
    const double stopped = p->time();
    QTest::qWait(200);
    QCOMPARE(p->time(), stopped);
    QTest::keyClick(p.get(), Qt::Key_Space);
    QCOMPARE(p->time(), 0.0);
    QCOMPARE(times.last().at(0).toDouble(), 0.0);
    QVERIFY(p->viewer().statusText() == "restart");
  }

  // The timer moves the time while the panel plays and is shown, and only then.
  void playsWhileShown() {
    auto p = panel(false);
    QVERIFY(p);
    QVERIFY2(p->setProgram(walks()), p->diagnostics().format().c_str());
    p->seek(1.0);
    QSignalSpy times(p.get(), &PreviewPanel::timeChanged);
    p->setPlaying(true);
    QTRY_VERIFY_WITH_TIMEOUT(times.count() >= 3, 5000);
    QVERIFY(p->time() > 1.0);
    p->hide();
    const double hidden = p->time();
    QTest::qWait(200);
    QCOMPARE(p->time(), hidden);
    QVERIFY(p->playing());  // still playing, only not ticking
    p->show();
    QTRY_VERIFY_WITH_TIMEOUT(p->time() > hidden, 5000);
  }

  // The timeline the studio draws from: one block per clip instance of the linked program (linked
  // here by the pha library itself), and the transition into the turn across its joint.
  void timelineViewIsTheLinkedProgram() {
    auto p = panel(false);
    QVERIFY(p);
    QVERIFY(p->timelineView().clips.empty());  // no program yet
    QVERIFY2(p->setProgram(walks()), p->diagnostics().format().c_str());
    pha::LoadOptions lo;
    lo.x3dClips = viewer::x3dClipTool(std::cerr);
    Diagnostics d;
    const auto tl = pha::link(pha::loadProgram(mira_.program, lo, d), {}, d);
    QVERIFY2(tl, d.format().c_str());
    const viewer::TimelineView v = p->timelineView();
    QCOMPARE(v.clips.size(), tl->instances.size());
    for (size_t i = 0; i < v.clips.size(); ++i) QVERIFY(std::abs(v.clips[i].start - tl->instances[i].start) < 1e-9);
    QVERIFY(std::abs(v.clips.back().end - p->length()) < 1e-9);
    // the walk turns left at 14.1 ticks of 0.8 s (pha-spec §12); mode 2 blends across the joint
    const double joint = 14.1 * 0.8;
    bool across = false;
    for (const viewer::TimelineBand& b : v.transitions)
      if (b.start < joint && joint < b.end) across = true;
    QVERIFY(across);
  }

  // A panel not shown yet loads, plays and draws (the studio builds it before its window shows).
  void worksBeforeItIsShown() {
    PreviewOptions o;
    o.models = {mira_.mesh};
    o.size = QSize(kWidth, kHeight);
    PreviewPanel hidden(o);
    QVERIFY(!hidden.isVisible());
    QVERIFY2(hidden.setProgram(walks()), hidden.diagnostics().format().c_str());
    hidden.seek(3.2);
    const RgbImage before = rgbOf(hidden.picture());
    QCOMPARE(before.width, kWidth);
    auto shown = panel(false);
    QVERIFY(shown);
    QVERIFY2(shown->setProgram(walks()), shown->diagnostics().format().c_str());
    shown->setPlaying(false);
    shown->seek(3.2);
    const RgbImage after = rgbOf(shown->picture());
    QCOMPARE(differingPixels(before, after, shown->viewer().viewBox(), 8), 0L);
  }

  // The studio window's preview: the session's document as linked, an edit not yet saved
  // included, and the as-played strip of the window's timeline from it.
  void theWindowsPreviewPlaysTheEditSession() {
    pha::edit::SessionOptions so;
    so.x3dClips = viewer::x3dClipTool(std::cerr);
    auto session = std::make_unique<pha::edit::EditSession>(pha::edit::ProgramDocument::open(mira_.program), so);
    QVERIFY2(session->timeline(), session->diagnostics().format().c_str());
    const size_t instances = session->timeline()->instances.size();
    PreviewOptions o;
    o.models = {mira_.mesh};
    o.size = QSize(kWidth, kHeight);
    studio::StudioWindow w(std::move(session), std::make_unique<PreviewPanel>(o));
    PreviewPanel& preview = *w.preview();
    QVERIFY2(preview.hasProgram(), preview.diagnostics().format().c_str());
    QCOMPARE(w.timeline()->played().clips.size(), instances);
    const double before = preview.length();
    QVERIFY(std::abs(before - 32.1 * 0.8) < 1e-9);  // pha-spec §12: 32.1 ticks

    // the last call, turn_right, from 4 to 8 ticks
    const std::string onDisk = hanim::test::readText(mira_.program);
    const size_t at = onDisk.find("<call name=\"turn_right\"");
    const int line = 1 + int(std::count(onDisk.begin(), onDisk.begin() + long(at), '\n'));
    const int column = int(at - onDisk.rfind('\n', at));
    const auto call = w.session().document().pathAt(line, column);
    QVERIFY(call);
    QVERIFY(w.apply([&](pha::edit::ProgramDocument& d) { d.setAttribute(*call, "duration", "8"); }));
    QVERIFY2(std::abs(preview.length() - (before + 4 * 0.8)) < 1e-9, std::to_string(preview.length()).c_str());
    QCOMPARE(w.timeline()->played().clips.size(), w.session().timeline()->instances.size());
    QCOMPARE(hanim::test::readText(mira_.program), onDisk);  // not saved
    w.seek(27.0);                                            // in the longer turn, past the old end (25.68 s)
    QCOMPARE(preview.time(), 27.0);
    QCOMPARE(w.timeline()->playCursor(), 27.0);
    w.setCloseQuestion([] { return int(QMessageBox::Discard); });
  }

  // A redraw renders the window once: the paint Qt does after it shows the frame VTK drew.
  void aRedrawRendersOnce() {
    auto p = panel(false);
    QVERIFY(p);
    QVERIFY2(p->setProgram(walks()), p->diagnostics().format().c_str());
    p->setPlaying(false);
    QTest::qWait(100);
    int renders = 0;
    vtkNew<vtkCallbackCommand> count;
    count->SetClientData(&renders);
    count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
    const unsigned long tag = p->viewer().window()->AddObserver(vtkCommand::StartEvent, count);
    p->seek(2.0);
    QTest::qWait(200);
    qInfo("renders after a seek: %d", renders);
    p->viewer().window()->RemoveObserver(tag);
    QCOMPARE(renders, 1);
  }

  // Without the viewer's strip the 3D view and the HUD reach the bottom; with it a click on the
  // strip seeks, as in pha-view.
  void stripHiddenOrClickedToSeek() {
    auto bare = panel(false);
    QVERIFY(bare);
    QVERIFY2(bare->setProgram(walks()), bare->diagnostics().format().c_str());
    QCOMPARE(bare->viewer().stripHeight(), 0.0);
    QCOMPARE(bare->viewer().viewBox().y1, kHeight - 1);
    QCOMPARE(bare->viewer().hudPanelBox().y1, kHeight - 1);
    for (const int y : {0, 5, kHeight / 2}) QVERIFY(!bare->viewer().clickTimeline(kWidth / 2, y));
    bare.reset();

    auto p = panel(true);
    QVERIFY(p);
    QVERIFY2(p->setProgram(walks()), p->diagnostics().format().c_str());
    p->setPlaying(false);
    QSignalSpy times(p.get(), &PreviewPanel::timeChanged);
    QTest::mouseClick(p->view(), Qt::LeftButton, {}, QPoint(kWidth / 2, kHeight - 8));
    QCOMPARE(times.count(), 1);
    QVERIFY2(std::abs(p->time() - p->length() / 2) < 0.02 * p->length(), std::to_string(p->time()).c_str());
  }
};

HANIM_STUDIO_TEST_MAIN(PreviewPanelTest)
#include "preview_panel_test.moc"
