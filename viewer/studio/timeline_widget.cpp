#include "viewer/studio/timeline_widget.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace hanim::studio {

using pha::edit::ElementPath;
using pha::edit::LayoutBlock;

namespace {

QColor kindColour(const std::string& kind) {
  if (kind == "call") return QColor(110, 150, 215);
  if (kind == "parallel") return QColor(150, 190, 120);
  if (kind == "sequence") return QColor(180, 205, 160);
  if (kind == "repeat") return QColor(230, 180, 90);
  if (kind == "if" || kind == "else") return QColor(200, 140, 200);
  return QColor(170, 170, 170);
}

bool isFrame(const std::string& kind) {
  return kind == "parallel" || kind == "sequence" || kind == "repeat" || kind == "if" || kind == "else";
}

}  // namespace

TimelineWidget::TimelineWidget(QWidget* parent) : QWidget(parent) {
  setObjectName("timeline");
  setMouseTracking(true);
  setFocusPolicy(Qt::ClickFocus);
}

QSize TimelineWidget::sizeHint() const { return {900, playedTop() + 2 * kRowHeight + 8}; }
QSize TimelineWidget::minimumSizeHint() const { return {400, playedTop() + kRowHeight + 8}; }

void TimelineWidget::setProcedure(const pha::edit::ProcedureLayout& layout, double secondsPerTick, bool isEntry) {
  layout_ = layout;
  secondsPerTick_ = secondsPerTick > 0 ? secondsPerTick : 1.0;
  isEntry_ = isEntry;
  selection_.erase(std::remove_if(selection_.begin(), selection_.end(),
                                  [&](const ElementPath& p) { return blockRect(p).isEmpty(); }),
                   selection_.end());
  updateGeometry();
  update();
}

void TimelineWidget::setPlayed(const viewer::TimelineView& played) {
  played_ = played;
  updateGeometry();
  update();
}

void TimelineWidget::setPlayCursor(double seconds) {
  cursor_ = seconds;
  update();
}

void TimelineWidget::setSelection(const std::vector<ElementPath>& paths) {
  selection_ = paths;
  update();
  emit selectionChanged();
}

double TimelineWidget::pixelsPerTick() const {
  double ticks = std::max(layout_.length, 1.0);
  if (isEntry_ && !played_.clips.empty()) {
    double end = 0.0;
    for (const auto& c : played_.clips) end = std::max(end, c.end);
    ticks = std::max(ticks, end / secondsPerTick_);
  }
  return std::max(2.0, double(width() - kLaneLabel - 12) / ticks);
}

int TimelineWidget::xOfTicks(double ticks) const { return kLaneLabel + int(std::lround(ticks * pixelsPerTick())); }
double TimelineWidget::ticksAtX(int x) const { return double(x - kLaneLabel) / pixelsPerTick(); }
int TimelineWidget::playedTop() const { return rowY(std::max(layout_.rows, 1)) + 10; }
int TimelineWidget::playedY() const { return playedTop() + kRowHeight / 2; }

QRect TimelineWidget::blockRect(const ElementPath& path) const {
  for (const LayoutBlock& b : layout_.blocks) {
    if (b.path != path) continue;
    if (b.kind == "let" || b.kind == "param") return {};
    const int x0 = xOfTicks(b.start), x1 = std::max(x0 + 4, xOfTicks(b.start + b.length));
    const int inset = isFrame(b.kind) ? 1 : 3 + std::min(b.depth, 2);
    return QRect(QPoint(x0, rowY(b.row) + inset), QPoint(x1 - 1, rowY(b.row) + kRowHeight - inset - 1));
  }
  return {};
}

const LayoutBlock* TimelineWidget::blockAt(QPoint p) const {
  const LayoutBlock* best = nullptr;
  for (const LayoutBlock& b : layout_.blocks) {  // the innermost block under the point
    const QRect r = blockRect(b.path);
    if (!r.isEmpty() && r.adjusted(0, 0, kEdge, 0).contains(p) && (!best || b.depth >= best->depth)) best = &b;
  }
  return best;
}

void TimelineWidget::paintEvent(QPaintEvent*) {
  QPainter g(this);
  g.fillRect(rect(), QColor(250, 250, 248));
  const double ppt = pixelsPerTick();
  // ruler: whole ticks, quarter ticks when there is room
  g.setPen(QColor(120, 120, 120));
  const double step = ppt >= 40 ? 0.25 : ppt >= 12 ? 1 : 5;
  for (double t = 0; xOfTicks(t) < width(); t += step) {
    const int x = xOfTicks(t);
    const bool whole = std::fabs(t - std::round(t)) < 1e-9;
    g.drawLine(x, kRuler - (whole ? 8 : 4), x, kRuler);
    if (whole && (int(std::lround(t)) % (ppt >= 12 ? 1 : 5) == 0)) g.drawText(x + 2, 11, QString::number(t));
  }
  // lanes
  for (int r = 0; r < std::max(layout_.rows, 1); ++r) {
    g.fillRect(QRect(0, rowY(r), width(), kRowHeight), r % 2 ? QColor(242, 242, 238) : QColor(248, 248, 245));
    const std::string name = r < int(layout_.laneNames.size()) ? layout_.laneNames[size_t(r)] : "";
    g.setPen(QColor(60, 60, 60));
    g.drawText(QRect(4, rowY(r), kLaneLabel - 8, kRowHeight), Qt::AlignVCenter | Qt::AlignLeft,
               QString::fromStdString(r == 0 ? layout_.name : name));
  }
  // blocks: frames first, then calls on top
  for (int pass = 0; pass < 2; ++pass)
    for (const LayoutBlock& b : layout_.blocks) {
      if (isFrame(b.kind) != (pass == 0)) continue;
      QRect r = blockRect(b.path);
      if (r.isEmpty()) continue;
      const bool selected = std::find(selection_.begin(), selection_.end(), b.path) != selection_.end();
      double len = b.length;
      if (drag_ == Drag::Duration && b.path == dragPath_) {
        len = dragTicks_ * double(b.repeat);
        r.setRight(xOfTicks(b.start + len) - 1);
      }
      QColor c = kindColour(b.kind);
      if (!b.known) c = c.lighter(125);
      g.setPen(selected ? QPen(QColor(20, 20, 20), 2) : QPen(c.darker(150)));
      g.setBrush(isFrame(b.kind) ? QBrush(c.lighter(150), Qt::SolidPattern) : QBrush(c));
      g.drawRoundedRect(r, 3, 3);
      if (b.kind == "call" && b.repeat > 1)  // repetitions
        for (uint64_t k = 1; k < b.repeat && k < 64; ++k) {
          const int x = r.left() + int(double(r.width()) * double(k) / double(b.repeat));
          g.setPen(QPen(c.darker(140), 1, Qt::DotLine));
          g.drawLine(x, r.top() + 2, x, r.bottom() - 2);
        }
      if (b.kind == "call") {  // the transition out of the call, when given
        std::optional<double> tr = b.transition;
        if (drag_ == Drag::Transition && b.path == dragPath_) tr = dragTicks_;
        if (tr && *tr > 0) {
          const int w = std::max(2, int(*tr * ppt));
          g.setPen(Qt::NoPen);
          g.setBrush(QBrush(QColor(60, 60, 60, 90), Qt::BDiagPattern));
          g.drawRect(QRect(r.right() - w / 2, r.bottom() - 6, w, 6));
        }
      }
      g.setPen(QColor(20, 20, 20));
      QString label = QString::fromStdString(b.label);
      if (b.kind == "call" && b.repeat > 1) label += QString(" ×%1").arg(b.repeat);
      if (!b.known) label += " {…}";
      g.drawText(r.adjusted(4, 0, -2, 0), Qt::AlignVCenter | Qt::AlignLeft,
                 g.fontMetrics().elidedText(label, Qt::ElideRight, std::max(0, r.width() - 6)));
    }
  // the program as played: clips, transition windows, the cursor
  const int top = playedTop();
  int playedRows = 1;
  for (const auto& c : played_.clips) playedRows = std::max(playedRows, c.row + 1);
  g.setPen(QColor(60, 60, 60));
  g.drawText(QRect(4, top, kLaneLabel - 8, kRowHeight), Qt::AlignVCenter, "as played");
  auto xOfSeconds = [&](double s) { return xOfTicks(s / secondsPerTick_); };
  if (isEntry_) {
    for (const auto& c : played_.clips) {
      const QRect r(QPoint(xOfSeconds(c.start), top + c.row * kRowHeight / playedRows + 2),
                    QPoint(std::max(xOfSeconds(c.start) + 2, xOfSeconds(c.end)) - 1,
                           top + (c.row + 1) * kRowHeight / playedRows - 2));
      g.setPen(QColor(90, 110, 140));
      g.setBrush(QColor(200, 212, 232));
      g.drawRect(r);
    }
    for (const auto& t : played_.transitions) {
      const QRect r(QPoint(xOfSeconds(t.start), top + t.row * kRowHeight / playedRows + 2),
                    QPoint(std::max(xOfSeconds(t.start) + 1, xOfSeconds(t.end)),
                           top + (t.row + 1) * kRowHeight / playedRows - 2));
      g.setPen(Qt::NoPen);
      g.setBrush(QColor(230, 120, 40, 150));
      g.drawRect(r);
    }
    g.setPen(QPen(QColor(210, 30, 30), 2));
    const int x = xOfSeconds(cursor_);
    g.drawLine(x, 0, x, height());
  }
  if (drag_ == Drag::Move) {
    g.setPen(QPen(QColor(20, 20, 20), 2, Qt::DashLine));
    g.drawLine(dragNow_.x(), kRuler, dragNow_.x(), top - 4);
  }
}

void TimelineWidget::mousePressEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton) return;
  const QPoint p = e->pos();
  if (p.y() >= playedTop() && isEntry_) {
    emit seekRequested(std::max(0.0, ticksAtX(p.x()) * secondsPerTick_));
    return;
  }
  const LayoutBlock* b = blockAt(p);
  if (!b) {
    if (isEntry_ && p.x() >= kLaneLabel) emit seekRequested(std::max(0.0, ticksAtX(p.x()) * secondsPerTick_));
    setSelection({});
    return;
  }
  const QRect r = blockRect(b->path);
  if (e->modifiers() & (Qt::ControlModifier | Qt::ShiftModifier)) {
    auto sel = selection_;
    auto it = std::find(sel.begin(), sel.end(), b->path);
    if (it == sel.end())
      sel.push_back(b->path);
    else
      sel.erase(it);
    setSelection(sel);
    return;
  }
  setSelection({b->path});
  if (isEntry_) emit seekRequested(b->start * secondsPerTick_);
  dragPath_ = b->path;
  dragStart_ = dragNow_ = p;
  if (b->kind == "call" && std::abs(p.x() - r.right()) <= kEdge) {
    if (p.y() > r.center().y()) {  // the lower half of the edge: the transition out of the call
      drag_ = Drag::Transition;
      dragTicks_ = b->transition.value_or(0.0);
    } else {
      drag_ = Drag::Duration;
      dragTicks_ = b->duration.value_or(b->length / double(std::max<uint64_t>(b->repeat, 1)));
    }
  } else {
    drag_ = Drag::Move;
  }
}

void TimelineWidget::mouseMoveEvent(QMouseEvent* e) {
  if (drag_ == Drag::None) {
    const LayoutBlock* b = blockAt(e->pos());
    const bool edge = b && b->kind == "call" && std::abs(e->pos().x() - blockRect(b->path).right()) <= kEdge;
    setCursor(edge ? Qt::SizeHorCursor : Qt::ArrowCursor);
    return;
  }
  dragNow_ = e->pos();
  for (const LayoutBlock& b : layout_.blocks) {
    if (b.path != dragPath_) continue;
    // the block's layout length is in the procedure's ticks; the call's own ticks differ from it
    // by the scale of the frames around it (a parallel's duration)
    const double scale = b.duration && *b.duration > 0 ? b.length / (*b.duration * double(b.repeat)) : 1.0;
    const double dt = ticksAtX(dragNow_.x()) - ticksAtX(dragStart_.x());
    if (drag_ == Drag::Duration) {
      const double own = b.duration.value_or(1.0) + dt / scale / double(b.repeat);
      dragTicks_ = pha::edit::snapTicks(own);
    } else if (drag_ == Drag::Transition) {
      dragTicks_ = std::max(0.0, std::round((b.transition.value_or(0.0) + 2 * dt / scale) * 4.0) / 4.0);
    }
  }
  update();
}

void TimelineWidget::mouseReleaseEvent(QMouseEvent* e) {
  if (e->button() != Qt::LeftButton || drag_ == Drag::None) return;
  const Drag d = drag_;
  drag_ = Drag::None;
  const ElementPath path = dragPath_;
  update();
  if ((e->pos() - dragStart_).manhattanLength() < 3) return;  // a click
  if (d == Drag::Duration) {
    emit durationRequested(path, dragTicks_);
  } else if (d == Drag::Transition) {
    emit transitionRequested(path, dragTicks_);
  } else if (d == Drag::Move && !path.empty()) {
    // the new place among its siblings: before the first sibling whose middle is right of the drop
    ElementPath parent(path.begin(), path.end() - 1);
    uint32_t index = 0;
    for (const LayoutBlock& b : layout_.blocks) {
      if (b.path.size() != path.size() || !std::equal(parent.begin(), parent.end(), b.path.begin()) || b.path == path)
        continue;
      if (b.kind == "param" || b.kind == "let") {
        ++index;
        continue;
      }
      const QRect r = blockRect(b.path);
      if (r.center().x() < e->pos().x()) ++index;
    }
    uint32_t own = path.back();
    if (index != own) emit moveRequested(path, parent, index);
  }
}

}  // namespace hanim::studio
