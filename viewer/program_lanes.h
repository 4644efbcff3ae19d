// The lanes of a linked program as the HUD and the timeline strip show them: lane 0 is the main
// sequence, every branch of a `parallel` (pha-spec §9) a lane of its own (pha/timeline.h). Which
// lanes play at a time, which clip each plays, and the strip row of each lane. Uses the times the
// blender laid out (mode 3 moves instances, R7.4).
#pragma once

#include "viewer/pha_source.h"

#include "pha/blender.h"
#include "pha/timeline.h"

#include <cstdint>
#include <vector>

namespace hanim::viewer {

class ProgramLanes {
 public:
  /// `timeline` and `blender` (built from it) must outlive this object.
  ProgramLanes(const pha::Timeline& timeline, const pha::Blender& blender);

  /// The lanes playing at t: lane 0 when no parallel is playing; else every branch of the
  /// innermost parallel(s) playing at t, in lane order. A branch plays from its parallel's start
  /// to its end, also after its last clip (it then holds that clip's end pose).
  std::vector<uint32_t> playingLanes(double t) const;
  /// The clip instance of `lane` at t: the one whose interval [start, start + seconds) holds t
  /// (the last one also holds its end), else the last one that started before t (`held` set),
  /// else the first one; pha::kNone for a lane without instances.
  uint32_t instanceAt(uint32_t lane, double t, bool* held = nullptr) const;
  /// Strip row of each lane: lane 0 on row 0; each branch on the lowest row on which none of its
  /// clips overlaps a clip of a lane placed before it. A program without parallels has one row;
  /// the branches of one parallel are on different rows.
  const std::vector<int>& rows() const { return rows_; }
  /// Program seconds over which a parallel plays (its branches' first start to last end).
  double parallelStart(uint32_t parallel) const { return spans_[parallel].first; }
  double parallelEnd(uint32_t parallel) const { return spans_[parallel].second; }

 private:
  bool spans(uint32_t parallel, double t) const;

  const pha::Timeline& timeline_;
  const pha::Blender& blender_;
  std::vector<std::vector<uint32_t>> instances_;       // by lane, in time order
  std::vector<std::pair<double, double>> spans_;       // by parallel
  std::vector<std::vector<uint32_t>> childParallels_;  // by lane: the parallels that sit in it
  std::vector<int> rows_;                              // by lane
};

}  // namespace hanim::viewer
