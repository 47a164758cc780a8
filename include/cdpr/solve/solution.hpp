#pragma once
// One solution found by the search: its guaranteed enclosure, a polished point inside it and
// whether the enclosure is proved to hold exactly one solution.
#include <vector>

#include "cdpr/interval/box.hpp"

namespace cdpr::solve {

enum class SolutionStatus { Certified, Uncertain };

struct Solution {
    SolutionStatus status = SolutionStatus::Uncertain;
    interval::Box enclosure;       // holds the solution (certified) or may hold solutions (uncertain)
    interval::Box unique_region;   // certified: a larger box proved to hold this solution only
    std::vector<double> point;     // polished point (Newton in double), inside the enclosure
    double residual = 0.0;         // max |f_e(point)|

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar & status & enclosure & unique_region & point & residual;
    }
};

const char* to_string(SolutionStatus s);

}  // namespace cdpr::solve
