#pragma once
// The second-order terms of a square system whose equations are polynomials of degree <= 2 (R1's
// are): f_e(m + d) = f_e(m) + J_e(m) d + sum_{j <= l} c_ejl d_j d_l exactly, for every centre m,
// with constant coefficients c_ejl (H_ejj / 2 on the diagonal, H_ejl off it, H_e the Hessian).
// Krawczyk (krawczyk.hpp) bounds its remainder with them after preconditioning: C H cancels
// where |C| |H| does not, and d_j^2 >= 0 is one-sided. With f(0) and J(0) kept too, f and J at
// any point m follow from the coefficients (at()), f(m) = f(0) + J(0) m + sum c_ejl m_j m_l,
// without a pass over the tape.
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
        int slot_j = 0, slot_l = 0;  // J_ej's and J_el's slots (at())
        double weight = 0.0;         // rad + g |mid|, g = sum_bound of its row (at())
    };
    std::vector<Term> terms;                 // grouped by pair (j, l), pairs ascending
    std::vector<std::pair<int, int>> pairs;  // the distinct (j, l)
    std::vector<int> pair_begin;             // terms of pair p: [pair_begin[p], pair_begin[p + 1])

    // The affine part: f_e(0) in f0_mid[e] ± f0_rad[e], and J(0)'s entries that are not exactly 0.
    struct Linear {
        int e, j;
        double mid, rad;
        int slot = 0;         // J_ej's slot
        double weight = 0.0;  // rad + g |mid|
    };
    int n = 0;
    std::vector<double> f0_mid, f0_weight;  // f0_weight: rad + g |mid|
    std::vector<Linear> linear;
    // Per equation: its rounding factor g (sum_bound of its summands: 1 + its linear entries +
    // its terms) and the absolute part of its bound, tiny and the flushed products' (at()).
    std::vector<double> row_g, row_tiny, row_flush;
    // The entries of J that some term reaches (the others are exactly 0), one slot each:
    // slot_entry[s] = e n + j, in ascending order, and slot_row[s] = e.
    std::vector<int> slot_entry, slot_row;

    // Whether every coefficient is known to within rounding (radius <= 2^-40 of its row's largest
    // coefficient): then at()'s enclosures are a few rounding errors of the expansion's terms
    // wide (the terms about 0, sum |c| |m_j m_l|, which are larger than the tape's centred ones,
    // (m - a)^2 against m^2 + 2 |a m| + a^2). A wider interval constant c in c (x - p) would widen
    // at()'s result by its width times |x| + |p| where the tape's pass has |x - p|, unbounded in
    // relative terms near a root: Krawczyk takes the tape's pass then.
    bool thin = true;

    // Enclosures of f(m), and of J(m) in midpoint-radius form (row-major, n x n: J_ej(m) lies in
    // [J_mid - J_rad, J_mid + J_rad], both exactly 0 where no term reaches it), at the point m,
    // computed in floating point from the coefficients' midpoints with a rigorous bound on the
    // rounding and the coefficients' radii (as Krawczyk's matrix products, krawczyk.cpp, which
    // take J in that form): a few hundred operations where the tape's interval pass with
    // derivatives costs several times more. False when one is not finite. Needs the search's
    // floating-point state (fp_state.hpp).
    bool at(const double* m, interval::Interval* f, double* J_mid, double* J_rad) const;

    // The terms of the first n equations of the tape (n = its number of unknowns), or nothing
    // when one of them is not a polynomial of degree <= 2 or a coefficient's enclosure is not
    // finite. The coefficients come from interval Jacobians at points,
    // H_e e_l = (J_e(t e_l) - J_e(0)) / t with t = 2^20 (J is affine), so each encloses the
    // exact coefficient of the tape's exact polynomial.
    static std::optional<QuadraticTerms> of(const expr::Tape& tape);
};

}  // namespace cdpr::solve
