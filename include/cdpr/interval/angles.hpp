#pragma once
// Enclosures of acos, atan2 and of 2 pi, for the arcs of the one-cable families
// (model/one_taut_families.hpp). Computed with libm and widened outward by 4 ulps plus the
// smallest normal number: glibc documents acos and atan2 on x86-64 as within 1 ulp of the exact
// result (its manual, "Known Maximum Errors in Math Functions"), so 4 ulps covers them with room.
// This is the only place the interval core trusts libm's error bound; tests/interval checks it
// against long double results on random arguments.
#include <cmath>
#include <numbers>

#include "cdpr/interval/interval.hpp"

namespace cdpr::interval {

namespace detail {
inline double ulps_down(double r) { return std::nextafter(std::nextafter(std::nextafter(std::nextafter(r, -INFINITY), -INFINITY), -INFINITY), -INFINITY) - DBL_MIN; }
inline double ulps_up(double r) { return std::nextafter(std::nextafter(std::nextafter(std::nextafter(r, INFINITY), INFINITY), INFINITY), INFINITY) + DBL_MIN; }
}  // namespace detail

// [down(pi), up(pi)] and twice that.
inline Interval pi_enclosure() { return {detail::ulps_down(std::numbers::pi), detail::ulps_up(std::numbers::pi)}; }
inline Interval two_pi_enclosure() { return pi_enclosure() * Interval(2.0); }

// acos over the part of `x` in [-1, 1] (empty if none is): decreasing, so [acos(hi), acos(lo)].
inline Interval acos(const Interval& x) {
    const Interval d = intersect(x, Interval(-1.0, 1.0));
    if (d.is_empty()) return Interval::empty();
    return {std::max(0.0, detail::ulps_down(std::acos(d.hi()))), std::min(pi_enclosure().hi(), detail::ulps_up(std::acos(d.lo())))};
}

// The angles of the points of the box (x, y) (x along the first axis), in radians, as an
// interval of width below pi around the angle of its centre (so it may leave [-pi, pi]); entire
// when the box holds the origin or is not bounded (the angle is then anything).
inline Interval atan2(const Interval& y, const Interval& x) {
    if (y.is_empty() || x.is_empty()) return Interval::empty();
    if (!(std::isfinite(y.lo()) && std::isfinite(y.hi()) && std::isfinite(x.lo()) && std::isfinite(x.hi())) ||
        (x.lo() <= 0.0 && x.hi() >= 0.0 && y.lo() <= 0.0 && y.hi() >= 0.0))
        return Interval::entire();
    // The extreme angles of a box that misses the origin are at its corners; measured from the
    // centre's angle they lie in (-pi, pi), and a box that spans pi or more around the origin
    // holds it.
    const double centre = std::atan2(y.mid(), x.mid());
    double lo = INFINITY, hi = -INFINITY;
    for (const double cy : {y.lo(), y.hi()})
        for (const double cx : {x.lo(), x.hi()}) {
            double a = std::atan2(cy, cx);
            while (a - centre > std::numbers::pi) a -= 2 * std::numbers::pi;
            while (a - centre < -std::numbers::pi) a += 2 * std::numbers::pi;
            lo = std::min(lo, a), hi = std::max(hi, a);
        }
    // The unwrapping above adds or subtracts a rounded 2 pi: widen by its error too (1e-15).
    return {detail::ulps_down(lo) - 1e-15, detail::ulps_up(hi) + 1e-15};
}

}  // namespace cdpr::interval
