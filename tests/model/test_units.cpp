// The cost of a solve does not depend on the load's unit or size, nor on a generous tension bound
// (the canonical problem is in units of |load|, and R1 bisects the pose before the tensions).
#include <catch2/catch.hpp>

#include <cmath>

#include "paper_examples.hpp"
#include "solve_and_report.hpp"

using namespace cdpr;

namespace {

model::ProblemSpec scaled(int which, double factor, double tension_max_per_load = 2.0) {
    auto spec = test::paper_example(which);
    spec.instance.robot.load *= factor;
    spec.tension_max = tension_max_per_load * spec.instance.robot.load.norm();
    return spec;
}

}  // namespace

TEST_CASE("a load scaled by a power of 2 gives exactly the same search, tensions scaled", "[model][units]") {
    const test::Reported plain = test::solve_and_report(scaled(2, 1.0));
    REQUIRE(plain.solutions.size() == 5);
    for (const double factor : {0x1p-4, 0x1p3, 0x1p10}) {
        INFO("load x " << factor);
        const test::Reported s = test::solve_and_report(scaled(2, factor));
        CHECK(s.boxes == plain.boxes);
        REQUIRE(s.solutions.size() == plain.solutions.size());
        for (std::size_t k = 0; k < s.solutions.size(); ++k) {
            for (int i = 0; i < 9; ++i) CHECK(s.solutions[k].point[i] == plain.solutions[k].point[i]);
            for (int i = 9; i < 12; ++i) CHECK(s.solutions[k].point[i] == plain.solutions[k].point[i] * factor);
            CHECK(s.solutions[k].verified);
        }
    }
}

TEST_CASE("a load in newtons (x 9.81, x 1000) costs the same boxes to within 10 %", "[model][units]") {
    for (const int which : {1, 2}) {
        const test::Reported plain = test::solve_and_report(scaled(which, 1.0));
        for (const double factor : {9.81, 1000.0}) {
            INFO("example " << which << ", load x " << factor);
            const test::Reported s = test::solve_and_report(scaled(which, factor));
            CHECK(std::fabs(double(s.boxes) - double(plain.boxes)) <= 0.1 * double(plain.boxes));
            REQUIRE(s.solutions.size() == plain.solutions.size());
            for (std::size_t k = 0; k < s.solutions.size(); ++k)
                for (int i = 9; i < 12; ++i)
                    CHECK(std::fabs(s.solutions[k].point[i] - plain.solutions[k].point[i] * factor) < 1e-9 * factor);
        }
    }
}

TEST_CASE("a generous tension bound (100 |load|) costs at most 1.5 x the boxes of 2 |load|", "[model][units]") {
    for (const int which : {1, 2}) {
        const test::Reported tight = test::solve_and_report(scaled(which, 1.0, 2.0)), generous = test::solve_and_report(scaled(which, 1.0, 100.0));
        INFO("example " << which << ": " << tight.boxes << " vs " << generous.boxes << " boxes");
        CHECK(double(generous.boxes) <= 1.5 * double(tight.boxes));
        CHECK(generous.solutions.size() == tight.solutions.size());  // every tension is below 2 |load| here
    }
}
