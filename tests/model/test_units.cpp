// The cost of a solve does not depend on the load's unit or size, nor on a generous tension bound
// (the canonical problem is in units of |load|, and R1 bisects the pose before the tensions).
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <random>

#include "known_equilibrium.hpp"
#include "paper_examples.hpp"
#include "solve_and_report.hpp"

using namespace cdpr;

namespace {

// tension_max_per_load: the cap in units of |load|; nullopt: no cap (the default).
model::ProblemSpec scaled(model::ProblemSpec spec, double factor, std::optional<double> tension_max_per_load) {
    spec.instance.robot.load *= factor;
    spec.tension_max.reset();
    if (tension_max_per_load) spec.tension_max = *tension_max_per_load * spec.instance.robot.load.norm();
    return spec;
}

model::ProblemSpec scaled(int which, double factor, std::optional<double> tension_max_per_load = 2.0) {
    return scaled(test::paper_example(which), factor, tension_max_per_load);
}

// The same search, tensions scaled: the same boxes and points bit for bit. Returns the number of
// solutions.
std::size_t check_power_of_two(const model::ProblemSpec& spec, std::optional<double> cap) {
    const test::Reported plain = test::solve_and_report(scaled(spec, 1.0, cap));
    REQUIRE(!plain.solutions.empty());
    for (const double factor : {0x1p-4, 0x1p3, 0x1p10}) {
        INFO("load x " << factor);
        const test::Reported s = test::solve_and_report(scaled(spec, factor, cap));
        CHECK(s.boxes == plain.boxes);
        REQUIRE(s.solutions.size() == plain.solutions.size());
        for (std::size_t k = 0; k < s.solutions.size(); ++k) {
            for (int i = 0; i < 9; ++i) CHECK(s.solutions[k].point[i] == plain.solutions[k].point[i]);
            for (int i = 9; i < 12; ++i) CHECK(s.solutions[k].point[i] == plain.solutions[k].point[i] * factor);
            CHECK(s.solutions[k].verified);
        }
    }
    return plain.solutions.size();
}

}  // namespace

TEST_CASE("a load scaled by a power of 2 gives exactly the same search, tensions scaled", "[model][units]") {
    SECTION("Example 2, capped at 2 |load|") { CHECK(check_power_of_two(test::paper_example(2), 2.0) == 5); }
    SECTION("Example 2, no cap") { CHECK(check_power_of_two(test::paper_example(2), std::nullopt) == 5); }
    SECTION("random robots, no cap") {
        // Without a cap the tensions are bounded by the six-row bound, the tension directions,
        // R3's minors and Newton in homogeneous tensions: each must be in units of |load| too.
        std::mt19937_64 rng(2026);
        int robots = 0;
        while (robots < 3) {
            const auto k = test::random_known_equilibrium(rng);
            if (!k) continue;
            ++robots;
            INFO("robot " << robots);
            check_power_of_two(k->spec, std::nullopt);
        }
    }
}

TEST_CASE("a load in newtons (x 9.81, x 1000) costs the same boxes to within 10 %", "[model][units]") {
    for (const std::optional<double> cap : {std::optional<double>(2.0), std::optional<double>()}) {
        for (const int which : {1, 2}) {
            const test::Reported plain = test::solve_and_report(scaled(which, 1.0, cap));
            for (const double factor : {9.81, 1000.0}) {
                INFO("example " << which << (cap ? ", capped at 2 |load|" : ", no cap") << ", load x " << factor);
                const test::Reported s = test::solve_and_report(scaled(which, factor, cap));
                CHECK(std::fabs(double(s.boxes) - double(plain.boxes)) <= 0.1 * double(plain.boxes));
                REQUIRE(s.solutions.size() == plain.solutions.size());
                for (std::size_t k = 0; k < s.solutions.size(); ++k)
                    for (int i = 9; i < 12; ++i)
                        CHECK(std::fabs(s.solutions[k].point[i] - plain.solutions[k].point[i] * factor) < 1e-9 * factor);
            }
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
