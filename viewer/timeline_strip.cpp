#include "viewer/timeline_strip.h"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace hanim::viewer {

namespace {

// x in [0, 1] of the strip for a time; blocks occupy y in [kY0, kY1]
constexpr double kY0 = 0.22, kY1 = 0.92, kMargin = 0.01;

vtkSmartPointer<vtkActor2D> actorFor(vtkPolyData* pd) {
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToNormalizedViewport();
  vtkNew<vtkPolyDataMapper2D> m;
  m->SetInputData(pd);
  m->SetTransformCoordinate(c);
  auto a = vtkSmartPointer<vtkActor2D>::New();
  a->SetMapper(m);
  return a;
}

void addQuad(vtkPoints* pts, vtkCellArray* cells, double x0, double x1, double y0, double y1) {
  const vtkIdType b = pts->GetNumberOfPoints();
  pts->InsertNextPoint(x0, y0, 0);
  pts->InsertNextPoint(x1, y0, 0);
  pts->InsertNextPoint(x1, y1, 0);
  pts->InsertNextPoint(x0, y1, 0);
  const vtkIdType q[4] = {b, b + 1, b + 2, b + 3};
  cells->InsertNextCell(4, q);
}

}  // namespace

TimelineStrip::TimelineStrip() {
  renderer_ = vtkSmartPointer<vtkRenderer>::New();
  renderer_->SetViewport(0.0, 0.0, 1.0, kHeight);
  renderer_->SetBackground(0.12, 0.12, 0.14);
  renderer_->InteractiveOff();
  vtkNew<vtkPolyData> empty;
  blocksActor_ = actorFor(empty);
  bandsActor_ = actorFor(empty);
  bandsActor_->GetProperty()->SetColor(1.0, 0.55, 0.1);
  bandsActor_->GetProperty()->SetOpacity(0.75);

  rangePoints_ = vtkSmartPointer<vtkPoints>::New();
  vtkNew<vtkCellArray> rc;
  addQuad(rangePoints_, rc, 0, 1, 0.05, 0.15);
  vtkNew<vtkPolyData> rpd;
  rpd->SetPoints(rangePoints_);
  rpd->SetPolys(rc);
  rangeActor_ = actorFor(rpd);
  rangeActor_->GetProperty()->SetColor(0.45, 0.75, 0.45);

  cursorPoints_ = vtkSmartPointer<vtkPoints>::New();
  vtkNew<vtkCellArray> cc;
  addQuad(cursorPoints_, cc, 0, 0.003, 0.0, 1.0);
  vtkNew<vtkPolyData> cpd;
  cpd->SetPoints(cursorPoints_);
  cpd->SetPolys(cc);
  cursorActor_ = actorFor(cpd);
  cursorActor_->GetProperty()->SetColor(1.0, 1.0, 1.0);

  renderer_->AddActor2D(blocksActor_);
  renderer_->AddActor2D(bandsActor_);
  renderer_->AddActor2D(rangeActor_);
  renderer_->AddActor2D(cursorActor_);
}

TimelineStrip::~TimelineStrip() = default;

double TimelineStrip::timeAt(double fraction) const {
  const double x = (std::clamp(fraction, 0.0, 1.0) - kMargin) / (1.0 - 2 * kMargin);
  return std::clamp(x, 0.0, 1.0) * length_;
}

double TimelineStrip::xOf(double t) const { return kMargin + (1.0 - 2 * kMargin) * std::clamp(t / length_, 0.0, 1.0); }

std::pair<double, double> TimelineStrip::rowSpan(int row, int rows) {
  rows = std::max(rows, 1);
  const double h = (kY1 - kY0) / rows, top = kY1 - row * h;
  return {top - h + (rows > 1 ? 0.02 : 0.0), top};  // a thin gap between rows
}

std::vector<TimelineBlock> TimelineStrip::blocksAt(double t) const {
  std::vector<TimelineBlock> out;
  for (size_t i = 0; i < view_.clips.size(); ++i) {
    const TimelineBlock& b = view_.clips[i];
    bool lastOfRow = true;
    for (size_t k = 0; k < view_.clips.size() && lastOfRow; ++k)
      if (k != i && view_.clips[k].row == b.row && view_.clips[k].start >= b.end - 1e-9) lastOfRow = false;
    if (t >= b.start - 1e-9 && (t < b.end - 1e-9 || (lastOfRow && t <= b.end + 1e-9))) out.push_back(b);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const TimelineBlock& a, const TimelineBlock& b) { return a.row < b.row; });
  return out;
}

std::vector<std::string> TimelineStrip::labels() const {
  std::vector<std::string> out;
  for (const auto& l : labels_) out.push_back(l->GetInput() ? l->GetInput() : "");
  return out;
}

void TimelineStrip::setTimeline(const TimelineView& view, double length, double windowWidthPixels,
                                double windowHeightPixels) {
  length_ = length > 0.0 ? length : 1.0;
  view_ = view;
  const int rows = view.rows();
  // one colour per row, two shades alternating along it
  const unsigned char shade[4][2][3] = {{{70, 110, 170}, {95, 140, 200}},
                                        {{60, 135, 110}, {85, 165, 135}},
                                        {{125, 90, 165}, {150, 115, 195}},
                                        {{150, 120, 60}, {180, 150, 85}}};
  {
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> cells;
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    std::vector<int> perRow(size_t(rows), 0);
    for (const TimelineBlock& b : view.clips) {
      const auto [y0, y1] = rowSpan(b.row, rows);
      addQuad(pts, cells, xOf(b.start), xOf(b.end), y0, y1);
      colours->InsertNextTypedTuple(shade[b.row % 4][perRow[size_t(b.row)]++ % 2]);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    pd->SetPolys(cells);
    pd->GetCellData()->SetScalars(colours);
    static_cast<vtkPolyDataMapper2D*>(blocksActor_->GetMapper())->SetInputData(pd);
  }
  {
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> cells;
    for (const TimelineBand& b : view.transitions) {
      // a zero-length band still shows as a thin mark
      double x0 = xOf(b.start), x1 = xOf(b.end);
      if (x1 - x0 < 0.002) x1 = x0 + 0.002;
      const auto [y0, y1] = rowSpan(b.row, rows);
      const double inset = 0.15 * (y1 - y0);
      addQuad(pts, cells, x0, x1, y0 + inset, y1 - inset);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    pd->SetPolys(cells);
    static_cast<vtkPolyDataMapper2D*>(bandsActor_->GetMapper())->SetInputData(pd);
  }
  for (auto& l : labels_) renderer_->RemoveActor2D(l);
  labels_.clear();
  const double fontPx = 11.0;
  const double rowPx = (rowSpan(0, rows).second - rowSpan(0, rows).first) * kHeight * windowHeightPixels;
  if (rowPx < fontPx + 2) return;  // rows too low for text
  for (const TimelineBlock& b : view.clips) {
    if (labels_.size() >= 400) break;
    // the last component of a dotted clip name is what distinguishes blocks
    const size_t dot = b.label.rfind('.');
    const std::string text = dot == std::string::npos ? b.label : b.label.substr(dot + 1);
    const double widthPx = (xOf(b.end) - xOf(b.start)) * windowWidthPixels;
    if (widthPx < 0.6 * fontPx * double(text.size()) + 4) continue;
    auto t = vtkSmartPointer<vtkTextActor>::New();
    t->SetInput(text.c_str());
    t->GetTextProperty()->SetFontSize(int(fontPx));
    t->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
    t->GetTextProperty()->SetVerticalJustificationToCentered();
    t->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    const auto [y0, y1] = rowSpan(b.row, rows);
    t->SetPosition(xOf(b.start) + 0.003, 0.5 * (y0 + y1));
    renderer_->AddActor2D(t);
    labels_.push_back(t);
  }
}

void TimelineStrip::setCursor(double t, double from, double to) {
  const double x = xOf(t);
  cursorPoints_->SetPoint(0, x - 0.0015, 0.0, 0);
  cursorPoints_->SetPoint(1, x + 0.0015, 0.0, 0);
  cursorPoints_->SetPoint(2, x + 0.0015, 1.0, 0);
  cursorPoints_->SetPoint(3, x - 0.0015, 1.0, 0);
  cursorPoints_->Modified();
  rangePoints_->SetPoint(0, xOf(from), 0.05, 0);
  rangePoints_->SetPoint(1, xOf(to), 0.05, 0);
  rangePoints_->SetPoint(2, xOf(to), 0.15, 0);
  rangePoints_->SetPoint(3, xOf(from), 0.15, 0);
  rangePoints_->Modified();
}

}  // namespace hanim::viewer
