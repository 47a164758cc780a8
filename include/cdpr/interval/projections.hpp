#pragma once
// Inverse projections for HC4-revise: given z = op(x[, y]) with z, x, y already known to hold
// every solution, shrink x (and y) to the part that can still satisfy the relation. Each
// function narrows its arguments in place and returns false when one becomes empty (the
// relation has no solution in the box). None removes a point that satisfies the relation.
#include "cdpr/interval/extended_division.hpp"

namespace cdpr::interval {

namespace detail {
inline bool narrow(Interval& x, const Interval& by) {
    x = intersect(x, by);
    return !x.is_empty();
}
}  // namespace detail

// z = x + y
inline bool project_add(const Interval& z, Interval& x, Interval& y) {
    return detail::narrow(x, z - y) && detail::narrow(y, z - x);
}
// z = x - y
inline bool project_sub(const Interval& z, Interval& x, Interval& y) {
    return detail::narrow(x, z + y) && detail::narrow(y, x - z);
}
// z = x * y. If y holds 0 and z holds 0, x is unconstrained (x*0 = 0 is in z).
inline bool project_mul(const Interval& z, Interval& x, Interval& y) {
    return detail::narrow(x, intersect_quotient(x, z, y)) &&
           detail::narrow(y, intersect_quotient(y, z, x));
}
// z = x / y (y != 0 wherever the quotient is defined)
inline bool project_div(const Interval& z, Interval& x, Interval& y) {
    return detail::narrow(x, z * y) && detail::narrow(y, intersect_quotient(y, x, z));
}
// z = x^2
inline bool project_sqr(const Interval& z, Interval& x) {
    const Interval r = sqrt(z);  // sqrt of z's non-negative part
    if (r.is_empty()) return false;
    x = hull(intersect(x, -r), intersect(x, r));
    return !x.is_empty();
}
// z = sqrt(x): x >= 0 and x = z^2 with z >= 0
inline bool project_sqrt(const Interval& z, Interval& x) {
    const Interval zp = intersect(z, Interval(0.0, std::numeric_limits<double>::infinity()));
    if (zp.is_empty()) return false;
    return detail::narrow(x, intersect(sqr(zp), Interval(0.0, std::numeric_limits<double>::infinity())));
}
// z = x + c for an exact scalar c
inline bool project_shift(const Interval& z, Interval& x, double c) { return detail::narrow(x, z - Interval(c)); }
// z = c * x for an exact scalar c
inline bool project_scale(const Interval& z, Interval& x, double c) {
    if (c == 0.0) return z.contains_zero();
    const double lo = z.lo() / c, hi = z.hi() / c;
    return detail::narrow(x, c > 0.0 ? Interval(down(lo), up(hi)) : Interval(down(hi), up(lo)));
}
// z = -x
inline bool project_neg(const Interval& z, Interval& x) { return detail::narrow(x, -z); }

}  // namespace cdpr::interval
