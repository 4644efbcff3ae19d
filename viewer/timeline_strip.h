// The timeline strip under the 3D view: clip blocks in rows (the main sequence on the top row,
// the branches of a parallel on rows of their own, TimelineBlock::row), in alternating shades of
// one colour per row, labelled where they are wide and tall enough; transition bands (orange,
// over the blocks of their row), the play range, and a cursor at the current time. Drawn with 2D actors in
// normalized-viewport coordinates of its own renderer (viewers.md §3), so it scales with the window. A click inside it
// seeks (Viewer::clickTimeline).
#pragma once

#include "viewer/animation_source.h"

#include <vtkSmartPointer.h>

#include <string>
#include <utility>
#include <vector>

class vtkActor2D;
class vtkPoints;
class vtkRenderer;
class vtkTextActor;

namespace hanim::viewer {

class TimelineStrip {
 public:
  /// Height of the strip as a fraction of the window (the 3D view gets the rest).
  static constexpr double kHeight = 0.12;

  TimelineStrip();
  ~TimelineStrip();
  vtkRenderer* renderer() const { return renderer_; }

  /// Rebuilds blocks and bands for an animation of `length` seconds (> 0); the window size (in
  /// pixels) decides which blocks are wide and tall enough for a label.
  void setTimeline(const TimelineView& view, double length, double windowWidthPixels, double windowHeightPixels);
  /// Moves the cursor to t and shades the play range [from, to] (seconds).
  void setCursor(double t, double from, double to);
  /// The time under a horizontal position `fraction` in [0, 1] of the strip's width (clamped).
  double timeAt(double fraction) const;
  double length() const { return length_; }
  size_t blockCount() const { return view_.clips.size(); }
  size_t bandCount() const { return view_.transitions.size(); }
  /// What the strip shows (as given to setTimeline).
  const TimelineView& view() const { return view_; }
  int rows() const { return view_.rows(); }
  /// The blocks under time t (start <= t < end; the last block of a row also holds its end), by row.
  std::vector<TimelineBlock> blocksAt(double t) const;
  /// The vertical extent [y0, y1] of a row in the strip's normalized coordinates (0 = bottom).
  static std::pair<double, double> rowSpan(int row, int rows);
  /// The strip x in [0, 1] of a time.
  double xOf(double t) const;
  /// The labels drawn (texts as shown), for tests.
  std::vector<std::string> labels() const;

 private:
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkActor2D> blocksActor_, bandsActor_, cursorActor_, rangeActor_;
  vtkSmartPointer<vtkPoints> cursorPoints_, rangePoints_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
  double length_ = 1.0;
  TimelineView view_;
};

}  // namespace hanim::viewer
