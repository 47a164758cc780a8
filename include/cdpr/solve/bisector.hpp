#pragma once
// Which variable to split. LargestFirst: the widest variable (paper, Sec. 4.1). Smear: the
// variable with the largest smear sum_e |J_ej| w_j, i.e. whose width moves the equations most.
#include "cdpr/interval/box.hpp"
#include "cdpr/solve/search_options.hpp"

namespace cdpr::solve {

// J: the interval Jacobian over the box (row-major, m rows), or nullptr when unavailable, in
// which case Smear falls back to LargestFirst. `candidate[j]`: whether variable j may be split
// (nullptr: every one); at least one must be.
std::size_t choose_bisection_variable(Bisector rule, const interval::Box& box, const interval::Interval* J, int m,
                                      const bool* candidate = nullptr);

}  // namespace cdpr::solve
