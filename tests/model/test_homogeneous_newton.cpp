// R1 in homogeneous tensions (formulation_r1.hpp, build_r1h) and the contractor that runs it on
// boxes with an unbounded tension (homogeneous_newton.hpp): its equations vanish at every
// equilibrium, and it keeps every equilibrium of a box while bounding its tensions.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "cdpr/interval/fp_state.hpp"
#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/model/formulation_r1.hpp"
#include "cdpr/model/homogeneous_newton.hpp"
#include "cdpr/model/tension_filter.hpp"
#include "known_equilibrium.hpp"

using namespace cdpr;
using interval::Box;
using interval::Interval;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::array<double, 12> homogeneous_point(const std::array<double, 12>& c) {
    std::array<double, 12> w = c;
    const double s = 1.0 + c[9] + c[10] + c[11];
    for (int i = 9; i < 12; ++i) w[i] = c[i] / s;
    return w;
}

Box pose_domain(const model::DgpProblem& p) {
    Box d(9);
    for (int i = 0; i < 9; ++i) d[i] = p.system().domain[i];
    return d;
}

}  // namespace

TEST_CASE("R1h's equations vanish at every equilibrium, mapped to w", "[model][homogeneous]") {
    std::mt19937_64 rng(20261223);
    int cases = 0;
    while (cases < 30) {
        auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        ++cases;
        const model::DgpProblem p(known->spec);
        const auto c = test::to_canonical(p, known->pose);
        const auto w = homogeneous_point(c);
        const auto f = model::r1h_residuals(p.canonical(), w.data());
        const auto g = model::r1_residuals(p.canonical(), c.data());
        for (int e = 0; e < 12; ++e) {
            INFO("case " << cases << ", equation " << e);
            CHECK(std::fabs(f[e]) < 1e-9);
            CHECK(std::fabs(g[e]) < 1e-9);
        }
        // ... and not at a point whose tensions are off by a little (the test can fail).
        auto off = w;
        off[9] *= 1.01;
        const auto h = model::r1h_residuals(p.canonical(), off.data());
        CHECK(std::any_of(h.begin() + 6, h.end(), [](double v) { return std::fabs(v) > 1e-9; }));
    }
}

TEST_CASE("the homogeneous Newton keeps every equilibrium and bounds its tensions", "[model][homogeneous]") {
    const interval::ScopedFpState fp;
    std::mt19937_64 rng(1223);
    int cases = 0, bounded = 0, excluded = 0, applied = 0;
    while (cases < 30) {
        auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        known->spec.tension_max.reset();
        ++cases;
        const model::DgpProblem p(known->spec);
        const model::HomogeneousNewton newton(p.canonical(), pose_domain(p));
        const auto c = test::to_canonical(p, known->pose);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (const double h : {1e-7, 1e-4, 1e-2, 0.1}) {
            // Around the equilibrium, off centre; tensions unbounded (0), one of them bounded
            // (1-3), or one unbounded just above a positive bound and the others bounded far
            // below (4-6: the corners of w's bounds are not those of the tensions').
            for (int variant = 0; variant < 7; ++variant) {
                Box b(12);
                for (int i = 0; i < 9; ++i) b[i] = {c[i] - h * (0.2 + u(rng)), c[i] + h * (0.2 + u(rng))};
                for (int i = 0; i < 3; ++i) b[9 + i] = Interval(0.0, kInf);
                if (variant > 0 && variant < 4) b[8 + variant] = Interval(0.5 * c[8 + variant], 2.0 * c[8 + variant]);
                if (variant >= 4)
                    for (int i = 9; i < 12; ++i)
                        b[i] = i == 5 + variant ? Interval(c[i] * (1 - 1e-6), kInf) : Interval(0.01 * c[i], 2.0 * c[i]);
                INFO("case " << cases << ", h " << h << ", variant " << variant);
                if (newton.applies(b)) ++applied;
                REQUIRE(newton.contract(b));
                for (int i = 0; i < 12; ++i) CHECK(b[i].contains(c[i]));
                if (h == 1e-7 && b.bounded()) ++bounded;
            }
            // A box of the same size beside it, which holds no equilibrium unless by chance.
            Box beside(12);
            for (int i = 0; i < 9; ++i) beside[i] = {c[i] + 3 * h, c[i] + 5 * h};
            for (int i = 9; i < 12; ++i) beside[i] = Interval(0.0, kInf);
            if (!newton.contract(beside)) ++excluded;
        }
        // The contractor leaves wide boxes alone (the measured threshold).
        Box wide(12);
        const Box d = pose_domain(p);
        for (int i = 0; i < 9; ++i) wide[i] = d[i];
        for (int i = 9; i < 12; ++i) wide[i] = Interval(0.0, kInf);
        const Box untouched = wide;
        REQUIRE(newton.contract(wide));
        for (int i = 0; i < 12; ++i) CHECK((wide[i].lo() == untouched[i].lo() && wide[i].hi() == untouched[i].hi()));
    }
    // It does something: it works on most of these boxes (not only on the tiny ones), tiny
    // boxes get bounded tensions, boxes away from the root are excluded.
    CHECK(applied > 30 * 7 * 3);
    CHECK(bounded > 100);
    CHECK(excluded > 20);
}

TEST_CASE("the sweep on the homogeneous force rows keeps w", "[model][homogeneous]") {
    const interval::ScopedFpState fp;
    std::mt19937_64 rng(17);
    int cases = 0, narrowed = 0;
    while (cases < 30) {
        auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        ++cases;
        const model::DgpProblem p(known->spec);
        const auto w = homogeneous_point(test::to_canonical(p, known->pose));
        for (const double h : {1e-8, 1e-3, 0.1}) {
            Box b(12);
            for (int i = 0; i < 9; ++i) b[i] = {w[i] - h, w[i] + h};
            for (int i = 9; i < 12; ++i) b[i] = Interval(0.0, 1.0);
            REQUIRE(model::contract_homogeneous_tensions(p.canonical(), b) == solve::FilterResult::Kept);
            for (int i = 0; i < 12; ++i) CHECK(b[i].contains(w[i]));
            if (h == 1e-8 && b[9].width() < 1e-6 && b[10].width() < 1e-6 && b[11].width() < 1e-6) ++narrowed;
        }
        // w_1 + w_2 + w_3 <= 1: a box whose lower bounds sum above 1 holds nothing.
        Box over(12);
        for (int i = 0; i < 9; ++i) over[i] = {w[i] - 1e-3, w[i] + 1e-3};
        for (int i = 9; i < 12; ++i) over[i] = Interval(0.34, 1.0);
        CHECK(model::contract_homogeneous_tensions(p.canonical(), over) == solve::FilterResult::Empty);
    }
    CHECK(narrowed == cases);
}
