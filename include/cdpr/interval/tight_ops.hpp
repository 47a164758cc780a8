#pragma once
// Arithmetic for constants: like the interval operators, but when both operands are points and
// the round-to-nearest result is exact, the result is that point (a degenerate interval), not a
// widened one. The tape turns a point constant into the cheap AddC/MulC forms (expr/tape.cpp), so
// data like rho = 7.5 keep rho^2 = 56.25 a point. Exactness is checked with the error-free
// transformations (TwoSum; the product's error by fma; the quotient's residual by fma), valid in
// round to nearest (fp_state.hpp) while nothing underflows: a non-zero error term is at least
// about 2^-106 times the operands or the result, so with operands and results between 2^-900 and
// 2^900 in magnitude (or 0) it cannot flush to 0 under FTZ; outside that range the result is
// widened as usual.
#include <cmath>

#include "cdpr/interval/interval.hpp"

namespace cdpr::interval {

namespace detail {
inline bool normal_enough(double r) { return std::fabs(r) >= 0x1p-900 && std::fabs(r) <= 0x1p900; }
inline bool zero_or_normal_enough(double r) { return r == 0.0 || normal_enough(r); }
inline bool point(const Interval& a) { return a.lo() == a.hi(); }
}  // namespace detail

inline Interval tight_add(const Interval& a, const Interval& b) {
    if (detail::point(a) && detail::point(b)) {
        const double x = a.lo(), y = b.lo(), s = x + y;
        const double yv = s - x, xv = s - yv;
        const double e = (x - xv) + (y - yv);  // TwoSum: x + y = s + e exactly
        if (e == 0.0 && detail::zero_or_normal_enough(x) && detail::zero_or_normal_enough(y) &&
            detail::zero_or_normal_enough(s))
            return Interval(s);
    }
    return a + b;
}
inline Interval tight_sub(const Interval& a, const Interval& b) { return tight_add(a, -b); }
inline Interval tight_mul(const Interval& a, const Interval& b) {
    if (detail::point(a) && detail::point(b)) {
        const double x = a.lo(), y = b.lo(), p = x * y;
        if ((p == 0.0 && (x == 0.0 || y == 0.0)) || (detail::normal_enough(p) && std::fma(x, y, -p) == 0.0))
            return Interval(p);
    }
    return a * b;
}
inline Interval tight_sqr(const Interval& a) { return detail::point(a) ? tight_mul(a, a) : sqr(a); }
inline Interval tight_div(const Interval& a, const Interval& b) {
    if (detail::point(a) && detail::point(b) && b.lo() != 0.0) {
        const double x = a.lo(), y = b.lo(), q = x / y;
        if ((q == 0.0 && x == 0.0) ||
            (detail::normal_enough(q) && detail::normal_enough(x) && std::fma(q, y, -x) == 0.0))
            return Interval(q);
    }
    return a / b;
}

}  // namespace cdpr::interval
