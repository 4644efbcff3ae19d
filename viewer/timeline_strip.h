// The timeline strip under the 3D view: clip blocks (alternating shades, labelled where they are
// wide enough), transition bands (orange, over the blocks), the play range, and a cursor at the
// current time. Drawn with 2D actors in normalized-viewport coordinates of its own renderer
// (viewers.md §3), so it scales with the window. A click inside it seeks (Viewer::clickTimeline).
#pragma once

#include "viewer/animation_source.h"

#include <vtkSmartPointer.h>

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

  /// Rebuilds blocks and bands for an animation of `length` seconds (> 0).
  void setTimeline(const TimelineView& view, double length, double windowWidthPixels);
  /// Moves the cursor to t and shades the play range [from, to] (seconds).
  void setCursor(double t, double from, double to);
  /// The time under a horizontal position `fraction` in [0, 1] of the strip's width (clamped).
  double timeAt(double fraction) const;
  double length() const { return length_; }
  size_t blockCount() const { return blocks_; }
  size_t bandCount() const { return bands_; }

 private:
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkActor2D> blocksActor_, bandsActor_, cursorActor_, rangeActor_;
  vtkSmartPointer<vtkPoints> cursorPoints_, rangePoints_;
  std::vector<vtkSmartPointer<vtkTextActor>> labels_;
  double length_ = 1.0;
  size_t blocks_ = 0, bands_ = 0;
};

}  // namespace hanim::viewer
