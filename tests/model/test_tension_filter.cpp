// The tension filter without a cap (bounds from the pose alone) and its report of boxes
// discarded only because of a cap.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/model/tension_filter.hpp"
#include "known_equilibrium.hpp"

using namespace cdpr;
using interval::Box;
using interval::Interval;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The canonical pose of an equilibrium as a box of half-width h (9 pose intervals, then the
// three tensions given).
Box around(const std::array<double, 12>& c, double h, Interval tension) {
    Box b(12);
    for (int i = 0; i < 9; ++i) b[i] = {c[i] - h, c[i] + h};
    for (int i = 9; i < 12; ++i) b[i] = tension;
    return b;
}

// max_i tau_i / rho_i: what the bounds must cover.
double largest_t(const model::CanonicalRobot& r, const std::array<double, 12>& c) {
    double t = 0.0;
    for (int i = 0; i < 3; ++i) t = std::max(t, c[9 + i] / r.rho[i]);
    return t;
}

}  // namespace

TEST_CASE("without a cap, the pose bounds the tensions of every equilibrium in it", "[model][tension_filter]") {
    std::mt19937_64 rng(20261215);
    int cases = 0, bounded_wide = 0;
    while (cases < 40) {
        auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        known->spec.tension_max.reset();
        ++cases;
        const model::DgpProblem p(known->spec);
        const auto& r = p.canonical();
        const auto c = test::to_canonical(p, known->pose);
        const double t = largest_t(r, c);
        for (const double h : {1e-7, 1e-4, 1e-2, 0.1, 1.0}) {
            const Box pose = around(c, h, Interval(0.0, kInf));
            for (const auto rows : {model::TensionRows::Forces, model::TensionRows::All}) {
                const double bound = model::equilibrium_tension_bound(r, pose, rows);
                INFO("case " << cases << ", h " << h << ", rows " << static_cast<int>(rows));
                CHECK(bound >= t);
                if (h == 1e-7) CHECK(std::isfinite(bound));  // a regular pose: both row sets bound it
                if (h == 0.1 && std::isfinite(bound)) ++bounded_wide;
            }
            // The filter keeps the box, with every tension bounded and the true one inside.
            Box box = pose;
            REQUIRE(model::contract_tensions(r, box, {kInf, kInf, kInf}) == solve::FilterResult::Kept);
            for (int i = 9; i < 12; ++i) CHECK(box[i].contains(c[i]));
            if (h == 1e-7)
                for (int i = 9; i < 12; ++i) CHECK(box[i].width() < 1e-3);
        }
    }
    CHECK(bounded_wide > 0);  // the bound is not only for tiny boxes
}

TEST_CASE("three cables in one plane: only the moment rows bound the tensions", "[model][tension_filter]") {
    // A planar robot in the vertical plane y = 0 (the canonical frame: A1 at the origin, A2 in the
    // xz plane, the load along +z): the force rows have no y component, so they are singular;
    // the moment about the y axis still fixes the three tensions.
    model::ProblemSpec spec;
    auto& robot = spec.instance.robot;
    robot.base = {model::Vec3(0, 0, 0), model::Vec3(10, 0, 1), model::Vec3(4, 0, -2)};
    const model::Vec3 b[3] = {model::Vec3(3, 0, 6), model::Vec3(5, 0, 6.5), model::Vec3(4.2, 0, 7.5)};
    const double tau[3] = {0.7, 0.9, 0.4};
    model::Vec3 force = model::Vec3::Zero();  // the cables' pull on the platform
    double moment = 0.0;                       // its moment about the origin, y component
    for (int i = 0; i < 3; ++i) {
        const model::Vec3 f = tau[i] * (robot.base[i] - b[i]).normalized();
        force += f;
        moment += b[i].cross(f)(1);
        spec.instance.lengths[i] = (robot.base[i] - b[i]).norm();
    }
    robot.load = -force;  // balances the force; G on its line of action balances the moment
    // g x load has y component g_z load_x - g_x load_z = -moment; pick g_x, solve g_z.
    const double gx = 4.0, gz = (-moment + gx * robot.load(2)) / robot.load(0);
    for (int i = 0; i < 3; ++i) robot.platform[i] = b[i];  // platform frame = base frame at this pose
    robot.center_of_mass = model::Vec3(gx, 0, gz);
    const model::DgpProblem p(spec);
    std::array<double, 12> pose{};
    for (int i = 0; i < 3; ++i) {
        for (int k = 0; k < 3; ++k) pose[3 * i + k] = b[i](k);
        pose[9 + i] = tau[i];
    }
    const auto c = test::to_canonical(p, pose);
    const auto& r = p.canonical();
    const Box box = around(c, 1e-9, Interval(0.0, kInf));
    CHECK(std::isinf(model::equilibrium_tension_bound(r, box, model::TensionRows::Forces)));
    const double bound = model::equilibrium_tension_bound(r, box, model::TensionRows::All);
    CHECK(std::isfinite(bound));
    CHECK(bound >= largest_t(r, c));
    Box filtered = box;
    REQUIRE(model::contract_tensions(r, filtered, {kInf, kInf, kInf}) == solve::FilterResult::Kept);
    for (int i = 9; i < 12; ++i) {
        CHECK(filtered[i].contains(c[i]));
        CHECK(std::isfinite(filtered[i].hi()));
    }
}

TEST_CASE("a box is reported discarded beyond the cap only when its tensions exceed it", "[model][tension_filter]") {
    std::mt19937_64 rng(7);
    int cases = 0;
    while (cases < 20) {
        auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        ++cases;
        const model::DgpProblem p(known->spec);
        const auto& r = p.canonical();
        const auto c = test::to_canonical(p, known->pose);
        const double top = std::max({c[9], c[10], c[11]});
        // A cap below the largest tension: the box is empty, only because of the cap.
        const double low = 0.9 * top;
        Box capped = around(c, 1e-8, Interval(0.0, low));
        CHECK(model::contract_tensions(r, capped, {low, low, low}) == solve::FilterResult::EmptyBeyondCap);
        // Above it: kept.
        Box generous = around(c, 1e-8, Interval(0.0, 1.1 * top));
        CHECK(model::contract_tensions(r, generous, {1.1 * top, 1.1 * top, 1.1 * top}) == solve::FilterResult::Kept);
        // A tension bound below every equilibrium's, not a cap (no finite cap given): plain Empty.
        Box split = around(c, 1e-8, Interval(0.0, low));
        CHECK(model::contract_tensions(r, split, {kInf, kInf, kInf}) == solve::FilterResult::Empty);
    }
    // Poses that need a negative tension are empty whatever the cap (test_formulations.cpp's box).
    auto any = test::random_known_equilibrium(rng);
    while (!any) any = test::random_known_equilibrium(rng);
    const model::DgpProblem p(any->spec);
    const auto& r = p.canonical();
    Box pose(12);
    for (int i = 0; i < 3; ++i) {
        pose[3 * i] = r.a[i](0) - 3.0;
        pose[3 * i + 1] = r.a[i](1) + (i == 1 ? 2.0 : 0.0);
        pose[3 * i + 2] = r.a[i](2) + (i == 2 ? 2.0 : 1.0);
    }
    for (int i = 9; i < 12; ++i) pose[i] = Interval(0.0, 2.0);
    CHECK(model::contract_tensions(r, pose, {2.0, 2.0, 2.0}) == solve::FilterResult::Empty);
}
