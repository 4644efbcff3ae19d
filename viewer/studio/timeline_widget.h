// The studio's timeline: the procedure being edited as written, one row per lane (row 0 its
// sequence of calls, below it the branches of parallels named by body part, pha-spec §9), with
// language-2 blocks as frames (R10.6-R10.8); under it the program as the player plays it — every
// clip instance and every transition window (R7.4), automatic ones with their computed length —
// and the play cursor. Mouse: click selects (Ctrl/Shift adds) and, on the played strip, seeks;
// dragging a block reorders it among its siblings; dragging a call's right edge changes its
// duration, snapping to quarter ticks; dragging the lower half of its right edge changes its
// transition (R4.8: from the call into what follows).
#pragma once

#include "pha/edit/program_layout.h"
#include "viewer/animation_source.h"

#include <QWidget>

#include <optional>
#include <vector>

namespace hanim::studio {

class TimelineWidget : public QWidget {
  Q_OBJECT
 public:
  explicit TimelineWidget(QWidget* parent = nullptr);

  /// The procedure to draw (copied), in ticks of `secondsPerTick` seconds each. `isEntry`: the
  /// played strip and the cursor line up with it (the procedure is the entry procedure).
  void setProcedure(const pha::edit::ProcedureLayout& layout, double secondsPerTick, bool isEntry);
  /// The program as played (the preview's clips and transition windows, seconds).
  void setPlayed(const viewer::TimelineView& played);
  /// The play cursor, seconds.
  void setPlayCursor(double seconds);
  double playCursor() const { return cursor_; }

  const std::vector<pha::edit::ElementPath>& selection() const { return selection_; }
  void setSelection(const std::vector<pha::edit::ElementPath>& paths);
  const pha::edit::ProcedureLayout& procedure() const { return layout_; }
  const viewer::TimelineView& played() const { return played_; }

  // Geometry, widget pixels (what the tests click and drag).
  /// The block of the element at `path`; empty when it is not drawn.
  QRect blockRect(const pha::edit::ElementPath& path) const;
  /// The x of `ticks` from the procedure's start.
  int xOfTicks(double ticks) const;
  double ticksAtX(int x) const;
  /// The played strip's vertical middle.
  int playedY() const;
  static constexpr int kRowHeight = 26, kLaneLabel = 96, kRuler = 18, kEdge = 5;

 signals:
  void selectionChanged();
  void seekRequested(double seconds);
  /// Move `from` to child `index` (counted without it) of `parent`.
  void moveRequested(pha::edit::ElementPath from, pha::edit::ElementPath parent, uint32_t index);
  void durationRequested(pha::edit::ElementPath call, double ticks);
  void transitionRequested(pha::edit::ElementPath call, double ticks);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 private:
  enum class Drag { None, Move, Duration, Transition };
  const pha::edit::LayoutBlock* blockAt(QPoint p) const;
  double pixelsPerTick() const;
  int rowY(int row) const { return kRuler + row * kRowHeight; }
  int playedTop() const;

  pha::edit::ProcedureLayout layout_;
  double secondsPerTick_ = 1.0;
  bool isEntry_ = true;
  viewer::TimelineView played_;
  double cursor_ = 0.0;
  std::vector<pha::edit::ElementPath> selection_;
  Drag drag_ = Drag::None;
  pha::edit::ElementPath dragPath_;
  QPoint dragStart_, dragNow_;
  double dragTicks_ = 0.0;  ///< the length being dragged (duration or transition), ticks
};

}  // namespace hanim::studio
