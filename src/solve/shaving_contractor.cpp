#include "cdpr/solve/shaving_contractor.hpp"

#include <cmath>

namespace cdpr::solve {

using interval::Box;
using interval::Interval;

bool ShavingContractor::slice_is_empty(const Box& box, std::size_t var, const Interval& slice,
                                       expr::Workspace& w, std::uint64_t& calls) const {
    Box b = box;
    b[var] = slice;
    int rounds = 0;
    ++calls;
    return !hc4_->contract(b, w, rounds);
}

bool ShavingContractor::contract(Box& box, expr::Workspace& w, std::uint64_t& calls) const {
    for (std::size_t var = 0; var < box.size(); ++var) {
        // Left end: cut [lo, lo + width) while it is empty, doubling the width after each cut;
        // a slice that would reach past DBL_MAX (an unbounded upper end: a tension without a
        // cap) is the whole rest. An infinite end has no slice to cut. (A width flushed to 0, a
        // subnormal delta under flush-to-zero, ends the loop rather than testing [lo, lo] forever.)
        for (double width = delta_; width > 0.0 && box[var].width() > 0.0 && std::isfinite(box[var].lo()); width *= 2.0) {
            const Interval x = box[var];
            const double cut = x.lo() + width;
            if (cut >= x.hi()) {  // the slice is the whole rest of the variable
                if (slice_is_empty(box, var, x, w, calls)) return false;
                break;
            }
            if (!slice_is_empty(box, var, {x.lo(), cut}, w, calls)) break;
            box[var] = {cut, x.hi()};
        }
        // Right end, the same mirrored; none where the upper end is unbounded (where a slice
        // [hi - width, hi] would be [inf, inf], and the width would at last make it NaN).
        for (double width = delta_; width > 0.0 && box[var].width() > 0.0 && std::isfinite(box[var].hi()); width *= 2.0) {
            const Interval x = box[var];
            const double cut = x.hi() - width;
            if (!(cut > x.lo())) break;  // the whole box: the left pass found part of it non-empty
            if (!slice_is_empty(box, var, {cut, x.hi()}, w, calls)) break;
            box[var] = {x.lo(), cut};
        }
    }
    return true;
}

}  // namespace cdpr::solve
