// Problems built on demand: the box a search starts from is the one the built system searches
// (R1, R2, R3, each slack cable, with and without the user's bounds); a problem is built again
// once forgotten, and one held stays alive; a bad instance of a batch fails when the cache is
// made, naming the instance.
#include <catch2/catch.hpp>

#include <random>
#include <string>

#include "cdpr/io/config.hpp"
#include "cdpr/io/problem_cache.hpp"

using namespace cdpr;

namespace {

const std::string kExample2 = R"(robot:
  base: [[0, 0, 0], [10, 0, 0], [0, 12, 0]]
  platform: [[0, 0, 0], [9.899494936611665, 0, 0], [4.949747468305833, 4.949747468305833, 7]]
  center_of_mass: [4.949747468305833, 4.949747468305833, 0]
  load: [0, 0, 1]
)";

bool same_box(const interval::Box& a, const interval::Box& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].lo() != b[i].lo() || a[i].hi() != b[i].hi()) return false;
    return true;
}

}  // namespace

TEST_CASE("start_box is the domain of the built system, for every formulation and taut set", "[io]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> length(6.0, 14.0);
    for (const char* formulation : {"R1", "R2", "R3"})
        for (const char* bounds : {"", "  domain: {x1: [-3, 2], z3: [-1, 8], tau2: [0, 5]}\n"})
            for (int trial = 0; trial < 3; ++trial) {
                const std::string text = kExample2 + "cables:\n  lengths: [" + std::to_string(length(rng)) + ", " +
                                         std::to_string(length(rng)) + ", " + std::to_string(length(rng)) +
                                         "]\nsolver:\n  formulation: " + formulation +
                                         "\nsearch:\n  slack_cables: true\n  tension_max: 3\n" + bounds;
                const io::Config config = io::load_config_text(text, "test");
                const io::ProblemCache problems(config);
                REQUIRE(problems.size() == 4);
                for (std::size_t p = 0; p < 4; ++p) {
                    INFO(text << "problem " << p);
                    const auto built = problems.problem(p);
                    CHECK(same_box(problems.domain(p), built->system().domain));
                    CHECK(same_box(model::DgpProblem::start_box(config.sub_problem(p)), built->canonical_domain()));
                    CHECK(built->system().domain.size() == (p == 0 && std::string(formulation) != "R1" ? 9u : 12u));
                }
            }
}

TEST_CASE("a problem is built when asked for, kept while used, built again once forgotten", "[io]") {
    const io::Config config = io::load_config_text(
        kExample2 + "cables:\n  batch:\n    grid: {rho1: [7, 9, 5], rho2: [10, 10, 1], rho3: [9, 10, 2]}\n", "test");
    const io::ProblemCache problems(config, 3);
    REQUIRE(problems.size() == 10);
    const std::shared_ptr<const model::DgpProblem> held = problems.problem(4);
    CHECK(problems.problem(4) == held);  // kept
    for (std::size_t p = 5; p < 10; ++p) problems.problem(p);
    const std::shared_ptr<const model::DgpProblem> again = problems.problem(4);
    CHECK(again != held);  // forgotten and built again, the same problem
    CHECK(same_box(again->system().domain, held->system().domain));
    CHECK(held->system().num_vars() == 12);  // the one held is still alive
    const std::shared_ptr<const solve::System> system = problems.system(7);
    CHECK(same_box(system->domain, problems.domain(7)));
    CHECK(problems.system(7).get() == system.get());
    CHECK_THROWS_AS(problems.problem(10), std::out_of_range);
}

TEST_CASE("a bad instance of a batch fails when the problems are made, naming it", "[io]") {
    // z1 in [-7, -6] is out of reach of cable 1 when rho1 < 6: instance 2 (rho1 5) is the first.
    const io::Config config = io::load_config_text(
        kExample2 +
            "cables:\n  batch:\n    grid: {rho1: [7, 4, 4], rho2: [10, 10, 1], rho3: [9, 9, 1]}\nsearch:\n"
            "  domain: {z1: [-7, -6]}\n",
        "test");
    CHECK_THROWS_WITH(io::ProblemCache(config),
                      Catch::Contains("cables.batch: instance 2 (lengths 5, 10, 9)") &&
                          Catch::Contains("search.domain.z1: the bounds leave nothing to search"));
}
