#pragma once
// A closed real interval [lo, hi] with sound outward rounding (see rounding.hpp for the rule
// and why it was chosen). The empty interval is [+inf, -inf]; the solver tests emptiness after
// every intersection, but +, -, * and / of two intervals, sqr and sqrt also give an empty result
// (not always the canonical one) for an empty operand, tested only on paths an empty operand
// takes anyway (checked, with unbounded operands, by the IEEE 1788 vectors: test_itf1788.cpp).
// A bound is infinite where the user's domain is unbounded (a tension without a cap starts as
// [0, +inf]) or by overflow; products then follow 0 * inf = 0. Division of a
// non-empty interval by one that contains 0 gives the whole line here (see extended_division.hpp
// for the two-piece result Newton-type contractors use).
#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

#include "cdpr/interval/rounding.hpp"

namespace cdpr::interval {

class Interval {
public:
    constexpr Interval() : lo_(0.0), hi_(0.0) {}
    constexpr Interval(double x) : lo_(x), hi_(x) {}  // NOLINT: a point is an interval
    constexpr Interval(double lo, double hi) : lo_(lo), hi_(hi) {}

    static constexpr Interval empty() {
        return {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    }
    static constexpr Interval entire() {
        return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    }

    constexpr double lo() const { return lo_; }
    constexpr double hi() const { return hi_; }
    constexpr bool is_empty() const { return !(lo_ <= hi_); }
    constexpr double width() const { return hi_ - lo_; }
    // The midpoint, a double inside the interval (not an enclosure of the exact midpoint).
    double mid() const {
        const double m = 0.5 * lo_ + 0.5 * hi_;
        return std::clamp(m, lo_, hi_);
    }
    double mag() const { return std::max(std::fabs(lo_), std::fabs(hi_)); }
    constexpr bool contains(double x) const { return lo_ <= x && x <= hi_; }
    constexpr bool contains_zero() const { return lo_ <= 0.0 && 0.0 <= hi_; }
    // Whether `inner` lies in the interior of this interval.
    constexpr bool interior_contains(const Interval& inner) const {
        return lo_ < inner.lo_ && inner.hi_ < hi_;
    }
    constexpr bool subset_of(const Interval& outer) const {
        return outer.lo_ <= lo_ && hi_ <= outer.hi_;
    }

private:
    double lo_, hi_;
};

inline Interval intersect(const Interval& a, const Interval& b) {
    const double lo = std::max(a.lo(), b.lo()), hi = std::min(a.hi(), b.hi());
    return lo <= hi ? Interval(lo, hi) : Interval::empty();  // one canonical empty interval
}
inline Interval hull(const Interval& a, const Interval& b) {
    if (a.is_empty()) return b;
    if (b.is_empty()) return a;
    return {std::min(a.lo(), b.lo()), std::max(a.hi(), b.hi())};
}

inline Interval operator-(const Interval& a) { return {-a.hi(), -a.lo()}; }  // exact

namespace detail {
// The outward-widened sum or difference [down(lo), up(hi)] of two intervals. A NaN bound
// (inf - inf) needs an empty operand here: a non-empty interval has lo < +inf and hi > -inf, so
// lo + lo and hi + hi (lo - hi, hi - lo) are never inf - inf otherwise. The result is then empty,
// not the whole line down()/up() would make of the NaNs (e.g. empty + entire). The check sits
// in the slow path that down()/up() already take for such bounds, so it costs the data path
// nothing: the fast test is the same two comparisons as theirs.
inline Interval add_bounds(double lo, double hi) {
    const double d = widen_down(lo), u = widen_up(hi);
    if (d < DBL_MAX && u > -DBL_MAX) [[likely]] return {d, u};
    if (lo != lo || hi != hi) return Interval::empty();
    return {down(lo), up(hi)};
}
}  // namespace detail

inline Interval operator+(const Interval& a, const Interval& b) {
    return detail::add_bounds(a.lo() + b.lo(), a.hi() + b.hi());
}
inline Interval operator-(const Interval& a, const Interval& b) {
    return detail::add_bounds(a.lo() - b.hi(), a.hi() - b.lo());
}
namespace detail {
// 0 * inf is 0 in interval arithmetic (a bound is infinite in an unbounded domain or after an overflow).
inline double times(double x, double y) {
    const double p = x * y;
    return p == p ? p : 0.0;
}
}  // namespace detail

namespace detail {
inline Interval mul_min_max(double p1, double p2, double p3, double p4) {
    // RN is monotone, so min/max of the rounded products are the rounded min/max.
    return {down(std::min(std::min(p1, p2), std::min(p3, p4))), up(std::max(std::max(p1, p2), std::max(p3, p4)))};
}
}  // namespace detail

inline Interval operator*(const Interval& a, const Interval& b) {
    const double p1 = a.lo() * b.lo(), p2 = a.lo() * b.hi(), p3 = a.hi() * b.lo(), p4 = a.hi() * b.hi();
    // A NaN product (0 * inf) makes the sum NaN; so can inf - inf, for which the slow path gives
    // the same result as this one. One test off the data path instead of one per product.
    const double s = (p1 + p2) + (p3 + p4);
    if (s != s) [[unlikely]] {
        // An empty operand ([+inf, -inf]) always lands here (its products cancel to NaN); without
        // this test, empty * [-1, 1] would be the whole line and empty * [0, 0] ~[0, 0].
        if (a.is_empty() || b.is_empty()) return Interval::empty();
        return detail::mul_min_max(detail::times(a.lo(), b.lo()), detail::times(a.lo(), b.hi()),
                                   detail::times(a.hi(), b.lo()), detail::times(a.hi(), b.hi()));
    }
    return detail::mul_min_max(p1, p2, p3, p4);
}
// Scaling by a double: one product per bound.
inline Interval operator*(double c, const Interval& a) {
    return c >= 0.0 ? Interval{down(c * a.lo()), up(c * a.hi())}
                    : Interval{down(c * a.hi()), up(c * a.lo())};
}
inline Interval operator/(const Interval& a, const Interval& b) {
    // The sign of b fixes which bound of b each bound of a is divided by: two divisions, not four.
    // Each branch tests b's other bound too (two comparisons, as contains_zero() was): b > 0 with
    // hi < 0 is the empty b = [+inf, -inf], which would otherwise divide a by +-inf into ~[0, 0].
    double lo, hi;
    if (b.lo() > 0.0) {
        if (b.hi() < 0.0) [[unlikely]] return Interval::empty();
        lo = a.lo() / (a.lo() >= 0.0 ? b.hi() : b.lo());
        hi = a.hi() / (a.hi() >= 0.0 ? b.lo() : b.hi());
    } else {
        // b holds 0: the whole line, or nothing for an empty a.
        if (b.hi() >= 0.0) [[unlikely]] return a.is_empty() ? Interval::empty() : Interval::entire();
        lo = a.hi() / (a.hi() >= 0.0 ? b.hi() : b.lo());
        hi = a.lo() / (a.lo() >= 0.0 ? b.lo() : b.hi());
    }
    // inf / inf. The divisor choice above never divides an infinite bound of a non-empty a by an
    // infinite bound of b (b's inner bound is finite), so only an empty a gets here.
    if (!(lo == lo && hi == hi)) [[unlikely]] return a.is_empty() ? Interval::empty() : Interval::entire();
    return {down(lo), up(hi)};
}
inline Interval sqr(const Interval& a) {
    if (a.lo() >= 0.0) {
        const double d = detail::widen_down(a.lo() * a.lo());
        if (d < DBL_MAX) [[likely]] return {std::max(0.0, d), up(a.hi() * a.hi())};
        // down()'s slow path (lo^2 overflowed), which the empty [+inf, -inf] takes too: it would
        // give the non-empty [DBL_MAX, inf] here.
        if (a.is_empty()) return Interval::empty();
        return {DBL_MAX, up(a.hi() * a.hi())};
    }
    if (a.hi() <= 0.0) return {std::max(0.0, down(a.hi() * a.hi())), up(a.lo() * a.lo())};
    return {0.0, up(std::max(a.lo() * a.lo(), a.hi() * a.hi()))};
}
// Square root of the part of `a` that is >= 0 (empty if none is).
inline Interval sqrt(const Interval& a) {
    if (a.hi() < 0.0 || a.is_empty()) return Interval::empty();
    const double lo = a.lo() > 0.0 ? std::max(0.0, down(std::sqrt(a.lo()))) : 0.0;
    return {lo, up(std::sqrt(a.hi()))};
}

inline Interval& operator+=(Interval& a, const Interval& b) { return a = a + b; }
inline Interval& operator-=(Interval& a, const Interval& b) { return a = a - b; }
inline Interval& operator*=(Interval& a, const Interval& b) { return a = a * b; }

inline std::ostream& operator<<(std::ostream& os, const Interval& a) {
    if (a.is_empty()) return os << "[empty]";
    return os << '[' << a.lo() << ", " << a.hi() << ']';
}

}  // namespace cdpr::interval
