#pragma once
// A whole serial solve as the binary does it (search, lift, report), for the model tests.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/solve/serial_driver.hpp"

namespace cdpr::test {

struct Reported {
    std::uint64_t boxes = 0;
    std::vector<model::ReportedSolution> solutions;  // input frame, sorted by point
};

inline Reported solve_and_report(const model::ProblemSpec& spec) {
    const model::DgpProblem p(spec);
    solve::SerialDriver driver(p.system(), {});
    const auto r = driver.run();
    REQUIRE(r.complete());
    Reported out{r.stats.boxes, {}};
    for (const auto& s : p.lift(r.solutions, {}))
        if (auto rep = p.report(s)) out.solutions.push_back(*rep);
    return out;
}

}  // namespace cdpr::test
