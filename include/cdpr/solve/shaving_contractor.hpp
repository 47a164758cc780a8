#pragma once
// Filter F2 (3B consistency, paper Sec. 4.4.2): for each variable, try to cut a slice of width
// delta off each finite end with HC4 on the slice; after each cut the slice doubles, until a
// slice survives. Every cut slice is proved to hold no solution.
#include "cdpr/solve/hc4_contractor.hpp"

namespace cdpr::solve {

class ShavingContractor {
public:
    ShavingContractor(const Hc4Contractor& hc4, double delta) : hc4_(&hc4), delta_(delta) {}
    // Narrows the box; false when it holds no solution. `calls` counts the HC4 calls made.
    bool contract(interval::Box& box, expr::Workspace& w, std::uint64_t& calls) const;

private:
    bool slice_is_empty(const interval::Box& box, std::size_t var, const interval::Interval& slice,
                        expr::Workspace& w, std::uint64_t& calls) const;

    const Hc4Contractor* hc4_;
    double delta_;
};

}  // namespace cdpr::solve
