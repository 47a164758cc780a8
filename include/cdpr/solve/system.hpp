#pragma once
// A system of equations f(x) = 0 to solve over a domain: the equations on a tape (the first
// num_vars of them form the square system Newton and the certificate use; any further ones are
// redundant consequences that HC4 uses to prune), the
// names of the unknowns, the box to search, which equations the contractors use, and an
// optional problem-specific box filter (e.g. a tension test). The search knows nothing more.
#include <functional>
#include <string>
#include <vector>

#include "cdpr/expr/tape.hpp"
#include "cdpr/interval/box.hpp"

namespace cdpr::solve {

// What a box filter concluded. EmptyBeyondCap: no solution in the box, and only because of a cap
// the user put on the domain (R1: search.tension_max); counted apart (SearchStats::beyond_cap)
// so the user learns that solutions may lie beyond it.
enum class FilterResult { Kept, Empty, EmptyBeyondCap };

struct System {
    expr::Tape tape;
    std::vector<std::string> names;       // one per unknown
    interval::Box domain;                 // the box searched
    std::vector<int> hc4_equations;       // equations HC4 (2B) revises; empty = all
    std::vector<int> shaving_equations;   // equations 3B shaving propagates with; empty = all
    // Extra filter run with the contractors: narrows the box, Empty when it holds no solution.
    // Must keep every solution (sound). Called once per contraction round, so no per-node cost.
    std::function<FilterResult(interval::Box&)> box_filter;
    // Bisection splits the first `split_first` unknowns while one of them is still worth
    // splitting (at least epsilon wide, above the resolution of doubles), the others only after (R1: the pose before the tensions, which the pose determines
    // through the box filter, so a generous tension bound costs no extra splits); 0: all alike.
    int split_first = 0;

    int num_vars() const { return tape.num_vars(); }
};

}  // namespace cdpr::solve
