#pragma once
// The solutions found so far, each reported once:
// - two certified solutions are the same when one's enclosure lies in the other's unique
//   region (that region holds one solution only); the tighter enclosure is kept;
// - an uncertain box inside a certified unique region is absorbed by it (it can hold no other
//   solution);
// - uncertain boxes that touch are merged into their hull (order-independent: the result is the
//   hull of each connected group).
#include <functional>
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

// One root reached from two boxes can give two certified solutions whose enclosures intersect
// while neither lies in the other's unique region (add() keeps both). When the hull of the two
// is proved to hold one root only (`proves_unique`, e.g. Krawczyk with the interval Jacobian),
// they are that root: one solution, its enclosure the intersection of the two (both hold the
// root), its unique region the widest box proved. `sorted` in, sorted out; the pairs are taken in
// that order, so the result does not depend on how the boxes were searched.
std::vector<Solution> merge_duplicate_roots(std::vector<Solution> sorted,
                                            const std::function<bool(const interval::Box&)>& proves_unique);

}  // namespace cdpr::solve
