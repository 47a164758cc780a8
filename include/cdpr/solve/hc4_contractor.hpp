#pragma once
// Filter F1 (2B consistency): HC4-revise of each selected equation in turn, repeated while some
// variable still shrinks by more than a ratio of its width.
#include <vector>

#include "cdpr/expr/tape.hpp"
#include "cdpr/interval/box.hpp"

namespace cdpr::solve {

class Hc4Contractor {
public:
    Hc4Contractor(const expr::Tape& tape, std::vector<int> equations, double ratio, int max_rounds = 30);
    // Narrows the box; false when it holds no solution. `rounds` counts the passes made.
    bool contract(interval::Box& box, expr::Workspace& w, int& rounds) const;

private:
    const expr::Tape* tape_;
    std::vector<int> equations_;
    double ratio_;
    int max_rounds_;
};

}  // namespace cdpr::solve
