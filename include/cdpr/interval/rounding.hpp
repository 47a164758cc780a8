#pragma once
// Outward rounding of one round-to-nearest result.
//
// Every interval operation computes its bounds with the processor's default round-to-nearest
// mode and then widens each bound outward with `down`/`up`. Why this rule and not `nextafter`
// or switching the rounding mode: measured by `bench_rounding` (tests/bench) on the 2-core
// development machine, one core, 10^7 interval multiply-adds, median of 7 runs:
//   widen by |r|*2^-51 + 2^-1022:   4.9-5.1 ns per multiply-add
//   std::nextafter on each bound:    25-27 ns (5.2-5.4x slower: a libm call per bound)
// for results on average 1.2e-14 (relative) wider (2026-12-13; on 2026-12-24's slower VM 5.7-6.2
// and 32-35 ns). The rounding mode set upward once per search, lower bounds by negation (under
// -frounding-math, or GCC folds the negations away), is 3x faster in that loop but 7-14 % in
// the solver, and every rule would need a new proof (docs/performance.md, "Interval rounding").
//
// Why it is sound. Let x be the exact result of one operation (+, -, *, /, sqrt) on doubles and
// r = RN(x). Then |x - r| <= 2^-53 |r| + 2^-1075 (relative error u = 2^-53 for normal r, absolute
// error at most half the smallest subnormal below). We compute e = |r|*2^-51 + 2^-1022:
// |r|*2^-51 is exact or, if it underflows, errs by at most 2^-1075 which the 2^-1022 term covers,
// so e >= 4u|r| + 2^-1023. Then d = RN(r - e) <= r - e + u|r - e| <= r - 4u|r| - 2^-1023 + u|r|(1+4u)
// + 2^-1075 < r - u|r| - 2^-1075 <= x. The same argument mirrored gives RN(r + e) >= x. Widening
// therefore never needs to know the operation, and costs one multiply-add and one subtract.
// Under flush-to-zero (fp_state.hpp, which the search turns on for speed) a result below
// 2^-1022 in magnitude becomes +-0: then |x| <= 2^-1022, e = 2^-1022 and down(0) = -2^-1022 <= x.
// For a normal r, |r|*2^-51 may flush to 0 only when |r| < 2^-971, where 2^-1022 >= 4u|r| still
// holds, so the bound above is unchanged; and RN(r - e) can flush to 0 only when r > 0 is within
// 2^-1022 of e, where x >= r(1 - u) > 0 anyway.
// Requirements: IEEE double, round-to-nearest mode (the default), no -ffast-math, and no
// contraction into FMA across these lines (the project compiles with -ffp-contract=off).
// Overflow: if r = +inf, r - e is NaN; it maps to DBL_MAX, a valid lower bound since x > DBL_MAX
// in that case (and symmetrically for `up`). A NaN r (inf - inf, inf / inf: no information)
// maps to -inf (to +inf in `up`), so a NaN never becomes a bound, let alone an empty interval.
#include <cfloat>
#include <cmath>
#include <limits>

namespace cdpr::interval {

inline constexpr double kWidenRelative = 0x1p-51;
inline constexpr double kWidenAbsolute = DBL_MIN;  // 2^-1022, the smallest normal number

namespace detail {
// The widening alone, r -/+ (|r|*2^-51 + 2^-1022): right whenever it is below DBL_MAX (for
// down) or above -DBL_MAX (for up); otherwise the caller must take down()/up()'s slow path.
inline double widen_down(double r) { return r - (std::fabs(r) * kWidenRelative + kWidenAbsolute); }
inline double widen_up(double r) { return r + (std::fabs(r) * kWidenRelative + kWidenAbsolute); }
}  // namespace detail

// A bound that is <= the exact value whose round-to-nearest is r.
inline double down(double r) {
    const double d = detail::widen_down(r);
    if (d < DBL_MAX) [[likely]] return d;
    return r == r ? DBL_MAX : -std::numeric_limits<double>::infinity();
}

// A bound that is >= the exact value whose round-to-nearest is r.
inline double up(double r) {
    const double u = detail::widen_up(r);
    if (u > -DBL_MAX) [[likely]] return u;
    return r == r ? -DBL_MAX : std::numeric_limits<double>::infinity();
}

}  // namespace cdpr::interval
