#include "pha/analyze_plot.h"

#include "core/quaternion.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>

namespace hanim::pha {

namespace {

const uint32_t kColours[8] = {0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd, 0xff7f0e, 0x8c564b, 0xe377c2, 0x17becf};
constexpr uint32_t kInk = 0x202020, kGreyInk = 0x505050;
constexpr uint32_t kMainWindow = 0x9ecae1, kBranchWindow = 0xffd9a0;
constexpr uint32_t kMainNumber = 0x1f4e79, kBranchNumber = 0x9c4a10;
constexpr uint32_t kJointLine = 0x808080;

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string number(const char* f, double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// Horizontal intervals already taken on one row of labels.
struct Row {
  std::vector<std::pair<int, int>> taken;
  bool free(int x0, int x1) const {
    for (const auto& [a, b] : taken)
      if (x0 <= b && a <= x1) return false;
    return true;
  }
};

}  // namespace

Plot plotProgram(const Timeline& tl, const Skeleton& skeleton, const BlendSettings& settings, const PlotOptions& o) {
  const int W = std::max(200, o.width), H = std::max(200, o.height);
  Blender blended(tl, skeleton, settings);
  BlendSettings off = settings;
  off.transitions = false;
  Blender hard(tl, skeleton, off);
  const double t0 = o.to > o.from ? std::clamp(o.from, 0.0, blended.duration()) : 0.0;
  const double t1 = o.to > o.from ? std::clamp(o.to, t0, blended.duration()) : blended.duration();
  const double fps = o.fps > 0.0 ? o.fps : 120.0;
  const int n = std::max(2, int(std::ceil((t1 - t0) * fps)) + 1);
  const Pose bind = skeleton.bindLocal();
  // Angles of every bone, both blenders.
  std::vector<std::vector<double>> with(skeleton.bones.size(), std::vector<double>(size_t(n))), without = with;
  Pose p;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + (t1 - t0) * k / (n - 1);
    blended.pose(t, p);
    for (size_t b = 0; b < p.size(); ++b)
      with[b][size_t(k)] = angleBetween(bind[b].rotation, p[b].rotation) * 180.0 / 3.14159265358979;
    hard.pose(t, p);
    for (size_t b = 0; b < p.size(); ++b)
      without[b][size_t(k)] = angleBetween(bind[b].rotation, p[b].rotation) * 180.0 / 3.14159265358979;
  }
  // The joints that turn the most (sum of frame-to-frame change), ties by bone order.
  std::vector<std::pair<double, size_t>> motion;
  for (size_t b = 0; b < with.size(); ++b) {
    double m = 0.0;
    for (int k = 1; k < n; ++k) m += std::fabs(with[b][size_t(k)] - with[b][size_t(k - 1)]);
    motion.push_back({-m, b});
  }
  std::sort(motion.begin(), motion.end());
  Plot out;
  std::vector<size_t> chosen;
  for (size_t i = 0; i < motion.size() && int(i) < std::clamp(o.joints, 1, 8); ++i)
    if (motion[i].first < 0.0) chosen.push_back(motion[i].second);
  double maxDeg = 10.0;
  for (size_t b : chosen)
    for (int k = 0; k < n; ++k) maxDeg = std::max({maxDeg, with[b][size_t(k)], without[b][size_t(k)]});
  maxDeg = std::ceil(maxDeg / 10.0) * 10.0;
  for (size_t b : chosen) {
    out.joints.push_back(skeleton.bones[b].name);
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%06x", kColours[out.colours.size()]);
    out.colours.push_back(buf);
  }

  const PlotFont& R = plotRegularFont();
  const PlotFont& B = plotBoldFont();
  const int lineR = R.ascent + R.descent;
  Canvas c(W, H);

  // Horizontal layout: rotated axis label, tick labels, the plot area.
  const int left = 4 + lineR + 6 + textWidth(R, "180") + 6, right = W - 14;
  out.plotLeft = left;
  out.plotRight = right;
  out.t0 = t0;
  out.t1 = t1;
  auto X = [&](double t) { return left + (right - left) * (t - t0) / std::max(1e-9, t1 - t0); };

  // Title: the program (and procedure) and the model; file names only when the paths do not fit.
  const std::string procedure = tl.procedure.empty() ? std::string() : " (procedure " + tl.procedure + ")";
  auto titleOf = [&](const std::string& program, const std::string& model) {
    return "Joint angles of " + (program.empty() ? std::string("the program") : program) + procedure +
           (model.empty() ? std::string() : " on " + model);
  };
  out.title = titleOf(tl.program, o.model);
  if (textWidth(B, out.title) > right - left) out.title = titleOf(fileName(tl.program), fileName(o.model));
  int y = 6 + B.ascent;
  c.text(left, y, out.title, B, kInk, "title");
  y += B.descent + 6 + R.ascent;

  // Legend: one swatch and name per joint, then what the marks mean; wrapped onto more lines.
  bool branchWindows = false;
  for (const TransitionInfo& ti : blended.transitions()) branchWindows = branchWindows || (ti.lane && ti.seconds > 0.0);
  struct Item {
    std::string name;
    int kind;  // 0: joint line, 1: main window, 2: branch window, 3: joint between clips
    uint32_t colour;
  };
  std::vector<Item> items;
  for (size_t i = 0; i < chosen.size(); ++i) items.push_back({out.joints[i], 0, kColours[i]});
  items.push_back({"transition window (number as in the table)", 1, kMainWindow});
  if (branchWindows) items.push_back({"transition of a parallel branch", 2, kBranchWindow});
  items.push_back({"joint between clips", 3, kJointLine});
  int x = left;
  for (const Item& it : items) {
    const int w = 20 + 5 + textWidth(R, it.name);
    if (x > left && x + w > right) {
      x = left;
      y += lineR + 3;
    }
    const int mid = y - R.ascent / 2 + 1;
    if (it.kind == 0) {
      c.rect(x, mid - 1, x + 19, mid + 1, it.colour);
    } else if (it.kind == 3) {
      c.rect(x + 9, y - R.ascent + 2, x + 10, y, it.colour);
    } else {
      c.rect(x, y - R.ascent + 2, x + 19, y, it.colour, 0.8);
    }
    c.text(x + 25, y, it.name, R, kInk, "legend");
    x += w + 18;
  }
  y += R.descent + 8;

  // Vertical layout: for each panel a band for its name and the transition numbers (two rows),
  // then its frame; tick labels under each frame; the time axis label at the bottom.
  const int band = 2 * (lineR + 1), ticks = lineR + 8;
  const int bottomMargin = ticks + lineR + 6;
  const int frameH = std::max(20, (H - y - bottomMargin - 2 * band - ticks) / 2);
  for (int panel = 0; panel < 2; ++panel) {
    out.panelTop[panel] = y + band + panel * (frameH + ticks + band);
    out.panelBottom[panel] = out.panelTop[panel] + frameH;
  }

  // Y ticks: the smallest step whose labels are at least a line apart.
  double degStep = 90.0;
  for (double s : {5.0, 10.0, 15.0, 30.0, 45.0, 60.0, 90.0})
    if (frameH * s / maxDeg >= lineR + 2) {
      degStep = s;
      break;
    }
  // X ticks: the smallest step whose labels do not touch.
  const double span = std::max(1e-9, t1 - t0);
  double timeStep = 600.0;
  for (double s : {0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 60.0, 120.0, 300.0, 600.0}) {
    const std::string widest = number(s < 1.0 ? "%.1f" : "%.0f", t1);
    if ((right - left) * s / span >= textWidth(R, widest) + 14) {
      timeStep = s;
      break;
    }
  }
  const char* timeFormat = timeStep < 0.1 ? "%.2f" : timeStep < 1.0 ? "%.1f" : "%.0f";

  const std::string modeText = "mode " + std::to_string(int(blended.mode()));
  const std::string panelNames[2] = {"blended (" + modeText + ", " + weightFunctionName(settings.weight) + " weights)",
                                     "without transitions"};
  for (int panel = 0; panel < 2; ++panel) {
    const int top = out.panelTop[panel], bottom = out.panelBottom[panel];
    auto Y = [&](double d) { return bottom - (bottom - top) * d / maxDeg; };
    c.rect(left, top, right, bottom, 0xfafafa);
    const auto& transitions = panel == 0 ? blended.transitions() : hard.transitions();
    for (const TransitionInfo& ti : transitions) {  // windows (blended only) and joints
      if (panel == 0 && ti.seconds > 0.0 && ti.end >= t0 && ti.begin <= t1)
        c.rect(int(X(std::max(ti.begin, t0))), top, int(X(std::min(ti.end, t1))), bottom,
               ti.lane ? kBranchWindow : kMainWindow, 0.55);
      if (ti.joint >= t0 && ti.joint <= t1) c.rect(int(X(ti.joint)), top, int(X(ti.joint)), bottom, kJointLine, 0.6);
    }
    for (double d = 0.0; d <= maxDeg + 1e-9; d += degStep) {  // grid and degree labels
      c.rect(left, int(Y(d)), right, int(Y(d)), 0xdddddd);
      const std::string label = number("%.0f", d);
      c.text(left - 6 - textWidth(R, label), int(Y(d)) + R.ascent / 2 - 1, label, R, kGreyInk, "tick");
    }
    for (double t = std::ceil(t0 / timeStep - 1e-9) * timeStep; t <= t1 + 1e-9; t += timeStep) {
      c.rect(int(X(t)), bottom, int(X(t)), bottom + 4, 0x404040);
      const std::string label = number(timeFormat, std::fabs(t) < 1e-9 ? 0.0 : t);  // never "-0.0"
      // centred under its tick, kept within the frame's width (clear of the degree labels)
      const int w = textWidth(R, label);
      const int x = std::clamp(int(X(t)) - w / 2, left, std::max(left, right - w + 1));
      c.text(x, bottom + 5 + R.ascent, label, R, kGreyInk, "tick");
    }
    c.rect(left, top, left, bottom, 0x000000);
    c.rect(left, bottom, right, bottom, 0x000000);
    const auto& data = panel == 0 ? with : without;
    for (size_t i = 0; i < chosen.size(); ++i)
      for (int k = 1; k < n; ++k) {
        const double ta = t0 + (t1 - t0) * (k - 1) / (n - 1), tb = t0 + (t1 - t0) * k / (n - 1);
        c.line(X(ta), Y(data[chosen[i]][size_t(k - 1)]), X(tb), Y(data[chosen[i]][size_t(k)]), kColours[i]);
      }
    // The band above the frame: the panel's name on the upper row, the numbers of the transitions
    // on the lower row where they fit, else on the upper one.
    Row rows[2];
    const int baseline[2] = {top - 3 - R.descent, top - 3 - R.descent - (lineR + 1)};
    const PlotText name = c.text(left, baseline[1], panelNames[panel], R, kInk, "panel");
    rows[1].taken.push_back({name.x0 - 4, name.x1 + 4});
    // y axis label, turned, centred on the frame; shortened when the frame is too low for it
    std::string axis = "angle from bind pose (deg)";
    if (textWidth(R, axis) > frameH) axis = "angle (deg)";
    if (textWidth(R, axis) <= frameH + band)
      c.textUp(4 + R.ascent, (top + bottom) / 2 + textWidth(R, axis) / 2, axis, R, kInk, "axis");
    for (size_t i = 0; i < blended.transitions().size(); ++i) {
      const TransitionInfo& ti = blended.transitions()[i];
      // the same transitions as trimAnalysis keeps: a window that meets the range, or a joint in it
      const bool window = ti.seconds > 0.0;
      if (window ? ti.end < t0 || ti.begin > t1 : ti.joint < t0 || ti.joint > t1) continue;
      const double at = window ? 0.5 * (std::max(ti.begin, t0) + std::min(ti.end, t1)) : ti.joint;
      const std::string label = std::to_string(i + 1);
      const int w = textWidth(R, label), x0 = int(std::lround(X(at))) - w / 2;
      for (int r = 0; r < 2; ++r) {
        if (x0 < left - w / 2 || x0 + w > W - 1 || !rows[r].free(x0 - 2, x0 + w + 2)) continue;
        rows[r].taken.push_back({x0, x0 + w});
        PlotTransitionMark m;
        m.number = int(i + 1);
        m.time = at;
        m.panel = panel;
        m.label = c.text(x0, baseline[r], label, R, ti.lane ? kBranchNumber : kMainNumber, "transition");
        out.marks.push_back(m);
        break;
      }
    }
  }
  const std::string timeAxis = "program time (s)";
  c.text((left + right - textWidth(R, timeAxis)) / 2, H - 6 - R.descent, timeAxis, R, kInk, "axis");
  out.texts = c.texts();
  out.png = encodePng(W, H, c.pixels());
  return out;
}

}  // namespace hanim::pha
