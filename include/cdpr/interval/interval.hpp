#pragma once
// A closed real interval [lo, hi] with sound outward rounding (see rounding.hpp for the rule
// and why it was chosen). The empty interval is [+inf, -inf]; operations take non-empty
// operands (the solver tests emptiness after every intersection). A bound may become infinite
// only by overflow; products then follow 0 * inf = 0. Division by an interval that contains 0
// gives the whole line here (see extended_division.hpp for the two-piece result Newton-type
// contractors use).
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

inline Interval operator+(const Interval& a, const Interval& b) {
    return {down(a.lo() + b.lo()), up(a.hi() + b.hi())};
}
inline Interval operator-(const Interval& a, const Interval& b) {
    return {down(a.lo() - b.hi()), up(a.hi() - b.lo())};
}
namespace detail {
// 0 * inf is 0 in interval arithmetic (a bound can be infinite after an overflow).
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
    if (s != s) [[unlikely]]
        return detail::mul_min_max(detail::times(a.lo(), b.lo()), detail::times(a.lo(), b.hi()),
                                   detail::times(a.hi(), b.lo()), detail::times(a.hi(), b.hi()));
    return detail::mul_min_max(p1, p2, p3, p4);
}
// Scaling by a double: one product per bound.
inline Interval operator*(double c, const Interval& a) {
    return c >= 0.0 ? Interval{down(c * a.lo()), up(c * a.hi())}
                    : Interval{down(c * a.hi()), up(c * a.lo())};
}
inline Interval operator/(const Interval& a, const Interval& b) {
    if (b.contains_zero()) return Interval::entire();
    // The sign of b fixes which bound of b each bound of a is divided by: two divisions, not four.
    double lo, hi;
    if (b.lo() > 0.0) {
        lo = a.lo() / (a.lo() >= 0.0 ? b.hi() : b.lo());
        hi = a.hi() / (a.hi() >= 0.0 ? b.lo() : b.hi());
    } else {
        lo = a.hi() / (a.hi() >= 0.0 ? b.hi() : b.lo());
        hi = a.lo() / (a.lo() >= 0.0 ? b.lo() : b.hi());
    }
    if (!(lo == lo && hi == hi)) return Interval::entire();  // inf / inf
    return {down(lo), up(hi)};
}
inline Interval sqr(const Interval& a) {
    if (a.lo() >= 0.0) return {std::max(0.0, down(a.lo() * a.lo())), up(a.hi() * a.hi())};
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
