#pragma once
// Internal to the trajectory area: the segment builder shared by the quadratic planner
// (planner.cpp) and the jerk-limited S-curve (scurve.cpp).

#include <cmath>
#include <vector>

#include "flexteach/trajectory/planner.hpp"

namespace flexteach::trajectory::detail {

// A sample within this fraction of a period of an instant counts as on it (docs/design.md §3).
inline constexpr double kGridTolerance = 1e-9;

// ceil(x) that treats x within kGridTolerance above an integer as that integer.
inline double ceilTol(double x) { return std::ceil(x - kGridTolerance); }

// Builder of contiguous segments; empty (t1 <= t0) segments are dropped.
struct Builder {
  std::vector<Segment> segments;
  void add(double t0, double t1, double p0, double v0, double a, double j = 0.0) {
    if (t1 > t0) segments.push_back(Segment{t0, t1, p0, v0, a, j});
  }
};

// Appends the (up to) seven segments of an S-curve move planned by planSCurveMove. The second
// half is written relative to the end position (the profile is point-symmetric about its
// midpoint), so the final position is exact.
void appendSCurveMove(Builder& b, const MoveProfile& m, double p_start, double T, ProfileMode mode);

}  // namespace flexteach::trajectory::detail
