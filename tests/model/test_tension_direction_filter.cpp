// The equilibrium in tension directions (no cap): keeps every equilibrium, prunes what needs a
// negative tension whatever the pose box's width.
#include <catch2/catch.hpp>
#include <random>

#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/model/tension_direction_filter.hpp"
#include "known_equilibrium.hpp"
#include "paper_examples.hpp"

using namespace cdpr;
using interval::Box;
using interval::Interval;

TEST_CASE("the tension directions keep every equilibrium's pose", "[model][tension_direction]") {
    std::mt19937_64 rng(42);
    int cases = 0;
    while (cases < 40) {
        auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        ++cases;
        known->spec.tension_max.reset();
        const model::DgpProblem p(known->spec);
        const auto c = test::to_canonical(p, known->pose);
        const model::TensionDirectionFilter filter(p.canonical());
        for (const double h : {1e-9, 1e-4, 1e-2, 0.3, 3.0}) {
            Box box(9);
            for (int i = 0; i < 9; ++i) box[i] = {c[i] - h, c[i] + h};
            INFO("case " << cases << ", half-width " << h);
            REQUIRE(filter.contract(box));
            for (int i = 0; i < 9; ++i) CHECK(box[i].contains(c[i]));
        }
    }
}

TEST_CASE("the tension directions discard a wide box whose forces need a negative tension", "[model][tension_direction]") {
    auto spec = test::paper_example(1);
    spec.tension_max.reset();
    const model::DgpProblem p(spec);
    const auto& r = p.canonical();
    // Every cable pulls towards -x over the whole box (b_i - a_i has x in [-3.5, -2.5]): no
    // combination with s_i >= 0, s1 + s2 + s3 = 1 has a zero x force.
    Box box(9);
    for (int i = 0; i < 3; ++i) {
        box[3 * i] = {r.a[i](0) - 3.5, r.a[i](0) - 2.5};
        box[3 * i + 1] = {r.a[i](1) - 1.0, r.a[i](1) + 2.0};
        box[3 * i + 2] = {r.a[i](2) - 1.0, r.a[i](2) + 2.0};
    }
    const model::TensionDirectionFilter filter(r);
    CHECK_FALSE(filter.contract(box));
    // The same box shifted so the cables straddle x = 0 may hold equilibria: kept.
    for (int i = 0; i < 3; ++i) box[3 * i] = {r.a[i](0) - 1.0, r.a[i](0) + 1.0};
    CHECK(filter.contract(box));
}
