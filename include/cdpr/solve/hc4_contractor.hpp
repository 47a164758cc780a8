#pragma once
// Filter F1 (2B consistency): HC4-revise of each selected equation in turn, repeated while some
// variable still shrinks by more than a ratio of its width.
#include <vector>

#include "cdpr/expr/tape.hpp"
#include "cdpr/interval/box.hpp"

namespace cdpr::solve {

// The ratio of the model's filters' own HC4 passes (R3's minors and the tension directions on
// boxes with an unbounded tension, the homogeneous step, R2's and R3's pose filter), apart from
// the search's `solver.hc4_ratio`: on the robot population (docs/performance.md) 0.1 there and
// 0.3 in the search took fewer boxes and less time than 0.3 in both.
inline constexpr double kFilterHc4Ratio = 0.1;

class Hc4Contractor {
public:
    Hc4Contractor(const expr::Tape& tape, std::vector<int> equations, double ratio, int max_rounds = 30);
    // Narrows the box; false when it holds no solution. `rounds` counts the passes made.
    bool contract(interval::Box& box, expr::Workspace& w, int& rounds) const;

private:
    const expr::Tape* tape_;
    std::vector<int> equations_;
    double ratio_;
    int max_rounds_;
};

}  // namespace cdpr::solve
