#pragma once
// Extended division a / b for b containing 0: an enclosure of {x : x * y in a for some y in b},
// the union of at most two (possibly unbounded) intervals (the whole line when a and b both hold
// 0, empty when b = [0, 0] and a does not hold 0). Interval Newton and the HC4 projection
// of products use it and intersect the pieces with the current domain at once, so unbounded
// bounds never leave this file's callers.
#include "cdpr/interval/interval.hpp"

namespace cdpr::interval {

struct DivisionPieces {
    Interval first = Interval::empty();
    Interval second = Interval::empty();
};

inline DivisionPieces div_extended(const Interval& a, const Interval& b) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (a.is_empty() || b.is_empty()) return {};
    if (!b.contains_zero()) return {a / b, Interval::empty()};
    if (a.contains_zero()) return {Interval::entire(), Interval::empty()};
    if (b.lo() == 0.0 && b.hi() == 0.0) return {};
    DivisionPieces out;
    if (a.hi() < 0.0) {
        if (b.hi() > 0.0) out.first = {-inf, up(a.hi() / b.hi())};
        if (b.lo() < 0.0) out.second = {down(a.hi() / b.lo()), inf};
    } else {  // a.lo() > 0
        if (b.lo() < 0.0) out.first = {-inf, up(a.lo() / b.lo())};
        if (b.hi() > 0.0) out.second = {down(a.lo() / b.hi()), inf};
    }
    if (out.first.is_empty()) std::swap(out.first, out.second);
    return out;
}

// The hull of x ∩ (z / y): every x in `x` with x*y in z for some nonzero y in `y` lies in it.
inline Interval intersect_quotient(const Interval& x, const Interval& z, const Interval& y) {
    const DivisionPieces q = div_extended(z, y);
    return hull(intersect(x, q.first), intersect(x, q.second));
}

}  // namespace cdpr::interval
