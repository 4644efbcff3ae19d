#include "viewer/program_lanes.h"

#include <algorithm>

namespace hanim::viewer {

namespace {
constexpr double kEps = 1e-9;
}

ProgramLanes::ProgramLanes(const pha::Timeline& timeline, const pha::Blender& blender)
    : timeline_(timeline), blender_(blender) {
  const size_t lanes = std::max<size_t>(1, timeline_.lanes.size());
  instances_.resize(lanes);
  childParallels_.resize(lanes);
  for (uint32_t i = 0; i < timeline_.instances.size(); ++i)
    if (timeline_.instances[i].lane < lanes) instances_[timeline_.instances[i].lane].push_back(i);
  for (std::vector<uint32_t>& v : instances_)
    std::stable_sort(v.begin(), v.end(),
                     [&](uint32_t a, uint32_t b) { return blender_.instanceStart(a) < blender_.instanceStart(b); });
  // A parallel's span: from the first start to the last end of the clips played inside it (in its
  // branches, or in parallels nested in them).
  spans_.assign(timeline_.parallels.size(), {0.0, 0.0});
  std::vector<bool> seen(timeline_.parallels.size(), false);
  for (uint32_t i = 0; i < timeline_.instances.size(); ++i) {
    const double s = blender_.instanceStart(i), e = s + blender_.instanceSeconds(i);
    for (uint32_t lane = timeline_.instances[i].lane; lane < timeline_.lanes.size() && lane != 0;
         lane = timeline_.lanes[lane].parent) {
      const uint32_t p = timeline_.lanes[lane].parallel;
      if (p >= spans_.size()) break;
      spans_[p] =
          seen[p] ? std::make_pair(std::min(spans_[p].first, s), std::max(spans_[p].second, e)) : std::make_pair(s, e);
      seen[p] = true;
    }
  }
  for (uint32_t p = 0; p < timeline_.parallels.size(); ++p) {
    const pha::Parallel& par = timeline_.parallels[p];
    if (!seen[p]) spans_[p] = {par.start, par.start + par.seconds};
    if (!par.lanes.empty()) {
      const uint32_t parent = timeline_.lanes[par.lanes[0]].parent;
      if (parent < lanes) childParallels_[parent].push_back(p);
    }
  }
  // Rows: greedy, lane by lane, the lowest row none of whose clips overlaps this lane's.
  rows_.assign(lanes, 0);
  std::vector<std::vector<std::pair<double, double>>> taken;
  for (uint32_t lane = 0; lane < lanes; ++lane) {
    int row = 0;
    for (;; ++row) {
      if (size_t(row) >= taken.size()) break;
      bool clash = false;
      for (uint32_t i : instances_[lane]) {
        const double s = blender_.instanceStart(i), e = s + blender_.instanceSeconds(i);
        for (const auto& [ts, te] : taken[size_t(row)])
          if (s < te - kEps && ts < e - kEps) clash = true;
      }
      if (!clash) break;
    }
    if (size_t(row) >= taken.size()) taken.resize(size_t(row) + 1);
    for (uint32_t i : instances_[lane])
      taken[size_t(row)].push_back(
          {blender_.instanceStart(i), blender_.instanceStart(i) + blender_.instanceSeconds(i)});
    rows_[lane] = row;
  }
}

bool ProgramLanes::spans(uint32_t parallel, double t) const {
  const auto& [s, e] = spans_[parallel];
  // half open, except at the very end of the program
  return t >= s - kEps && (t < e - kEps || (e >= blender_.duration() - kEps && t <= e + kEps));
}

std::vector<uint32_t> ProgramLanes::playingLanes(double t) const {
  t = std::clamp(t, 0.0, blender_.duration());
  // Walk down from lane 0: a lane plays unless one of the parallels in it spans t; then that
  // parallel's branches play instead (and so on down).
  std::vector<uint32_t> out, todo{0};
  while (!todo.empty()) {
    const uint32_t lane = todo.back();
    todo.pop_back();
    bool replaced = false;
    for (uint32_t p : childParallels_[lane])
      if (spans(p, t)) {
        const std::vector<uint32_t>& branches = timeline_.parallels[p].lanes;
        todo.insert(todo.end(), branches.rbegin(), branches.rend());
        replaced = true;
        break;
      }
    if (!replaced) out.push_back(lane);
  }
  std::sort(out.begin(), out.end());
  return out;
}

uint32_t ProgramLanes::instanceAt(uint32_t lane, double t, bool* held) const {
  if (held) *held = false;
  if (lane >= instances_.size() || instances_[lane].empty()) return pha::kNone;
  const std::vector<uint32_t>& v = instances_[lane];
  uint32_t before = pha::kNone;
  for (size_t k = 0; k < v.size(); ++k) {
    const double s = blender_.instanceStart(v[k]), e = s + blender_.instanceSeconds(v[k]);
    if (t + kEps < s) break;
    before = v[k];
    if (t < e - kEps || (k + 1 == v.size() && t <= e + kEps)) return v[k];
  }
  if (before == pha::kNone) return v.front();
  if (held) *held = true;
  return before;
}

}  // namespace hanim::viewer
