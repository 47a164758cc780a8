#pragma once
// The ratio of the model's filters' own HC4 passes (R3's minors and the tension directions on
// boxes with an unbounded tension, the homogeneous step, R2's and R3's pose filter), apart from
// the search's `solver.hc4_ratio`: on the robot population (docs/performance.md) 0.1 there and
// 0.3 in the search took fewer boxes and less time than 0.3 in both.
namespace cdpr::model {

inline constexpr double kFilterHc4Ratio = 0.1;

}  // namespace cdpr::model
