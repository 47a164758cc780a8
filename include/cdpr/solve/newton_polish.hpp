#pragma once
// Newton's method in double precision, to polish a solution inside its enclosure.
#include <vector>

#include "cdpr/expr/tape.hpp"
#include "cdpr/interval/box.hpp"

namespace cdpr::solve {

// Starts from x and iterates while it converges and stays in `region`; on failure x is left at
// the best point found inside region. Returns max |f_e(x)| at the result.
double newton_polish(const expr::Tape& tape, const interval::Box& region, std::vector<double>& x,
                     expr::Workspace& w, int max_iterations = 12);

// max |f_e(x)| over the square system (the first num_vars equations); +inf where some f_e(x) is
// not a number (an infinite coordinate, an undefined operation).
double max_residual(const expr::Tape& tape, const std::vector<double>& x, expr::Workspace& w);

}  // namespace cdpr::solve
