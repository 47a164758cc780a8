#pragma once
// The second-order terms of a square system whose equations are polynomials of degree <= 2 (R1's
// are): f_e(m + d) = f_e(m) + J_e(m) d + sum_{j <= l} c_ejl d_j d_l exactly, for every centre m,
// with constant coefficients c_ejl (H_ejj / 2 on the diagonal, H_ejl off it, H_e the Hessian).
// Krawczyk (krawczyk.hpp) bounds its remainder with them after preconditioning: C H cancels
// where |C| |H| does not, and d_j^2 >= 0 is one-sided.
#include <optional>
#include <utility>
#include <vector>

#include "cdpr/expr/tape.hpp"

namespace cdpr::solve {

struct QuadraticTerms {
    // c_ejl lies in [lo, hi]; mid and rad (>= 0) with [mid - rad, mid + rad] ⊇ [lo, hi].
    struct Term {
        int e, j, l;  // j <= l
        double lo, hi, mid, rad;
    };
    std::vector<Term> terms;                 // grouped by pair (j, l), pairs ascending
    std::vector<std::pair<int, int>> pairs;  // the distinct (j, l)
    std::vector<int> pair_begin;             // terms of pair p: [pair_begin[p], pair_begin[p + 1])

    // The terms of the first n equations of the tape (n = its number of unknowns), or nothing
    // when one of them is not a polynomial of degree <= 2 or a coefficient's enclosure is not
    // finite. The coefficients come from interval Jacobians at points, H_e e_l = J_e(e_l) - J_e(0)
    // (J is affine), so each encloses the exact coefficient of the tape's exact polynomial.
    static std::optional<QuadraticTerms> of(const expr::Tape& tape);
};

}  // namespace cdpr::solve
