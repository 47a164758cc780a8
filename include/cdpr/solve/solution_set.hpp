#pragma once
// The solutions found so far, each reported once:
// - two certified solutions are the same when one's enclosure lies in the other's unique
//   region (that region holds one solution only); the tighter enclosure is kept;
// - an uncertain box inside a certified unique region is absorbed by it (it can hold no other
//   solution);
// - uncertain boxes that touch are merged into their hull (order-independent: the result is the
//   hull of each connected group).
#include <vector>

#include "cdpr/solve/solution.hpp"

namespace cdpr::solve {

class SolutionSet {
public:
    void add(const Solution& s);
    void add(const std::vector<Solution>& all) {
        for (const Solution& s : all) add(s);
    }
    // True when the box lies in the unique region of a known certified solution: it holds no
    // solution but that one, which is already reported.
    bool covers(const interval::Box& box) const;

    std::size_t size() const { return certified_.size() + uncertain_.size(); }
    // All solutions, sorted lexicographically by point.
    std::vector<Solution> sorted() const;

private:
    std::vector<Solution> certified_, uncertain_;
};

}  // namespace cdpr::solve
