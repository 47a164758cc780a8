#pragma once
// Newton's method in double precision, to polish a solution inside its enclosure.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "cdpr/expr/tape.hpp"
#include "cdpr/interval/box.hpp"

namespace cdpr::solve {

// Starts from x and iterates while it converges and stays in `region`; on failure x is left at
// the best point found inside region. Returns max |f_e(x)| at the result.
double newton_polish(const expr::Tape& tape, const interval::Box& region, std::vector<double>& x,
                     expr::Workspace& w, int max_iterations = 12);

// max |f_i| over f[0 .. n); +inf where some f_i is not a number (an infinite coordinate, an
// undefined operation), which std::max would drop.
inline double max_magnitude(const double* f, std::size_t n) {
    double r = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (std::isnan(f[i])) return std::numeric_limits<double>::infinity();
        r = std::max(r, std::fabs(f[i]));
    }
    return r;
}

// max_magnitude of the square system (the first num_vars equations) at x.
double max_residual(const expr::Tape& tape, const std::vector<double>& x, expr::Workspace& w);

}  // namespace cdpr::solve
