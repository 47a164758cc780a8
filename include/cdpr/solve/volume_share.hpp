#pragma once
// The share of the domain's volume a box covers: the product of its widths relative to the
// domain's (a variable whose domain is a point or unbounded counts as 1). What the search has not
// yet decided is the sum of this over the boxes still to search: the progress line's estimate of
// what is left (it measures volume, not work: small boxes near the solutions cost the most).
#include <cmath>

#include "cdpr/interval/box.hpp"

namespace cdpr::solve {

inline double volume_share(const interval::Box& domain, const interval::Box& box) {
    double share = 1.0;
    for (std::size_t i = 0; i < box.size(); ++i) {
        const double d = domain[i].width();
        if (d > 0.0 && std::isfinite(d)) share *= std::min(1.0, box[i].width() / d);
    }
    return share;
}

}  // namespace cdpr::solve
