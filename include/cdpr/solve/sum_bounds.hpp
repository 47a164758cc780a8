#pragma once
// Rigorous bounds on the rounding of floating-point sums of products (round to nearest, flush to
// zero: fp_state.hpp), for the midpoint-radius products of Krawczyk (krawczyk.cpp) and the
// point evaluation of quadratic systems (quadratic_terms.cpp).
#include <cfloat>

namespace cdpr::solve {

// Relative bound for the rounding of a floating-point sum of `terms` non-negative terms, each
// with up to three roundings of its own (a product of three factors, or of a rounded sum):
// (terms + 4) 2^-52 >= 2 gamma_{terms + 3}, so a factor (1 + sum_bound) covers the sum's
// rounding and that of the bound's own few operations.
inline double sum_bound(int terms) { return (terms + 4) * 0x1p-52; }
// Under flush-to-zero each product and each partial sum may lose up to 2^-1022: an absolute
// term covering `terms` products of three factors and their sum, and a few more operations.
inline double flush_bound(int terms) { return (3 * terms + 8) * DBL_MIN; }

}  // namespace cdpr::solve
