// Driving pha-studio's window as a user does, for the studio's Qt Test suites: the palette's
// actions, clicks on the timeline's blocks, and mouse drags.
#pragma once

#include "pha/edit/program_document.h"
#include "viewer/studio/studio_window.h"
#include "viewer/studio/timeline_widget.h"

#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <QToolBar>

namespace hanim::studio::test {

/// Clicks the palette's action named `name`.
inline void palette(StudioWindow& w, const char* name) {
  auto* bar = w.findChild<QToolBar*>("palette");
  QVERIFY(bar);
  for (QAction* a : bar->actions())
    if (a->objectName() == name) return a->trigger();
  QFAIL(name);
}

/// Clicks the block of `path` on the timeline (with `mods`), near its top edge: a frame (a parallel,
/// sequence or block) is clicked there, above the steps drawn inside it.
inline void clickBlock(StudioWindow& w, const pha::edit::ElementPath& path, Qt::KeyboardModifiers mods = {}) {
  const QRect r = w.timeline()->blockRect(path);
  QVERIFY2(!r.isEmpty(), "block not drawn");
  QTest::mouseClick(w.timeline(), Qt::LeftButton, mods, QPoint(r.center().x(), r.top() + 2));
}

/// A left-button drag from `from` to `to` in `w`, in four moves (Qt 5's QTest::mouseMove moves the
/// pointer without the button held, so the moves are sent as the events a drag makes).
inline void drag(QWidget* w, QPoint from, QPoint to) {
  QTest::mousePress(w, Qt::LeftButton, {}, from);
  for (int i = 1; i <= 4; ++i) {
    const QPoint p = from + (to - from) * i / 4;
    QMouseEvent move(QEvent::MouseMove, p, w->mapToGlobal(p), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(w, &move);
  }
  QTest::mouseRelease(w, Qt::LeftButton, {}, to);
}

}  // namespace hanim::studio::test
