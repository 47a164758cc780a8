// Formulation R1 and the model around it: the canonical frame, the equations at the paper's
// solutions, degenerate input, and whole solves in the paper's and in other frames.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "cdpr/model/formulation_r1.hpp"
#include "cdpr/solve/newton_polish.hpp"
#include "cdpr/solve/quadratic_terms.hpp"
#include "cdpr/solve/search.hpp"
#include "cdpr/solve/serial_driver.hpp"
#include "../solve/same_bits_around.hpp"
#include "paper_examples.hpp"

using namespace cdpr;
using model::Vec3;

namespace {

std::vector<model::ReportedSolution> solve_spec(const model::ProblemSpec& spec) {
    const model::DgpProblem p(spec);
    solve::SerialDriver driver(p.system(), {});
    const auto r = driver.run();
    REQUIRE(r.complete());
    std::vector<model::ReportedSolution> out;
    for (const auto& s : r.solutions)
        if (auto rep = p.report(s)) out.push_back(*rep);
    return out;
}

bool close(const std::array<double, 12>& a, const std::array<double, 12>& b, double tol) {
    for (int i = 0; i < 12; ++i)
        if (std::fabs(a[i] - b[i]) > tol) return false;
    return true;
}

}  // namespace

TEST_CASE("the paper's solutions satisfy R1 and polish onto nearby exact roots", "[model]") {
    for (int ex : {1, 2}) {
        const model::DgpProblem p(test::paper_example(ex));
        // R1's coefficients are known to within rounding, so Krawczyk evaluates f(m) and J(m)
        // from them (quadratic_terms.hpp).
        const auto q = solve::QuadraticTerms::of(p.system().tape);
        REQUIRE(q);
        CHECK(q->thin);
        expr::Workspace w;
        p.system().tape.prepare(w);
        for (const auto& printed : test::paper_solutions(ex)) {
            std::vector<double> x(printed.begin(), printed.end());
            interval::Box region(12);
            for (int i = 0; i < 12; ++i) region[i] = {x[i] - 0.01, x[i] + 0.01};
            CHECK(solve::max_residual(p.system().tape, x, w) < 0.05);  // three printed decimals
            const double r = solve::newton_polish(p.system().tape, region, x, w);
            CHECK(r < 1e-12);
            for (int i = 0; i < 12; ++i) CHECK(std::fabs(x[i] - printed[i]) < 0.002);
            // The redundant moment equations vanish there too.
            for (double v : model::r1_screw_residuals(p.canonical(), x.data())) CHECK(std::fabs(v) < 1e-10);
        }
    }
}

TEST_CASE("the canonical frame puts A1 at 0, A2 in the xz plane and z along the load", "[model]") {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    for (int trial = 0; trial < 200; ++trial) {
        model::Robot r;
        for (auto& a : r.base) a = Vec3(u(rng), u(rng), u(rng));
        r.load = Vec3(u(rng), u(rng), u(rng));
        const model::CanonicalFrame f(r);
        CHECK(f.to_canonical(r.base[0]).norm() < 1e-12);
        CHECK(std::fabs(f.to_canonical(r.base[1])(1)) < 1e-9);
        const Vec3 load = f.rotation() * r.load;
        CHECK(load.head<2>().norm() < 1e-9 * r.load.norm());
        CHECK(load(2) > 0.0);
        const Vec3 p(u(rng), u(rng), u(rng));
        CHECK((f.to_input(f.to_canonical(p)) - p).norm() < 1e-12);
        CHECK(f.rotation().determinant() == Approx(1.0));
    }
}

TEST_CASE("degenerate input is rejected with a message", "[model]") {
    auto expect_error = [](model::ProblemSpec spec, const char* what) {
        try {
            model::DgpProblem p(spec);
            FAIL("accepted: " << what);
        } catch (const std::invalid_argument& e) {
            CHECK(std::string(e.what()).find(what) != std::string::npos);
        }
    };
    auto spec = test::paper_example(1);
    spec.instance.robot.base[2] = Vec3(20, 0, 0);
    expect_error(spec, "base points are collinear");
    spec = test::paper_example(1);
    spec.instance.robot.platform[2] = 2.0 * spec.instance.robot.platform[1];
    expect_error(spec, "platform points are collinear");
    spec = test::paper_example(1);
    spec.instance.robot.load = Vec3::Zero();
    expect_error(spec, "load");
    spec = test::paper_example(1);
    spec.instance.lengths[1] = 0.0;
    expect_error(spec, "cable length 2");
    spec = test::paper_example(1);
    spec.domain[0] = interval::Interval(20.0, 30.0);  // outside cable 1's reach
    expect_error(spec, "x1");
}

TEST_CASE("Example 2 returns exactly its 5 equilibria, all certified", "[model][e2e]") {
    const auto sols = solve_spec(test::paper_example(2));
    const auto expected = test::paper_solutions(2);
    REQUIRE(sols.size() == expected.size());
    for (const auto& e : expected) {
        int matches = 0;
        for (const auto& s : sols) matches += close(s.point, e, 0.002);
        CHECK(matches == 1);
    }
    for (const auto& s : sols) {
        CHECK(s.status == solve::SolutionStatus::Certified);
        CHECK(s.residual < 1e-10);
        for (int i = 0; i < 12; ++i) CHECK(s.enclosure[i].contains(s.point[i]));
    }
}

TEST_CASE("a certified root has the same bits whichever box it is found in", "[model]") {
    for (const int which : {1, 2}) {
        const model::DgpProblem p(test::paper_example(which));
        const solve::System& sys = p.system();
        solve::Search whole(sys, {});
        const auto all = whole.run(sys.domain);
        REQUIRE(all.residual.empty());
        const int found = test::check_same_bits_around(sys, all.solutions, {1e-9, 1e-6, 1e-4, 1e-2}, 4, which);
        CHECK(found == static_cast<int>(all.solutions.size()) * 16);
    }
}

TEST_CASE("Example 1 in a rotated and translated base frame gives the same equilibria", "[model][e2e]") {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    const Vec3 shift(3.0, -2.0, 5.0);
    auto spec = test::paper_example(1);
    for (auto& a : spec.instance.robot.base) a = R * a + shift;
    spec.instance.robot.load = R * Vec3(0, 0, 1);
    // The platform frame is the platform's own: move it too, to check nothing depends on it.
    const Eigen::Matrix3d Rp = Eigen::AngleAxisd(-1.1, Vec3(0, 1, 1).normalized()).toRotationMatrix();
    for (auto& b : spec.instance.robot.platform) b = Rp * b + Vec3(1, 1, 1);
    spec.instance.robot.center_of_mass = Rp * spec.instance.robot.center_of_mass + Vec3(1, 1, 1);

    const auto sols = solve_spec(spec);
    const auto expected = test::paper_solutions(1);
    REQUIRE(sols.size() == expected.size());
    for (const auto& e : expected) {
        std::array<double, 12> moved = e;  // the paper's solution in the new base frame
        for (int i = 0; i < 3; ++i) {
            const Vec3 p = R * Vec3(e[3 * i], e[3 * i + 1], e[3 * i + 2]) + shift;
            for (int k = 0; k < 3; ++k) moved[3 * i + k] = p(k);
        }
        int matches = 0;
        for (const auto& s : sols) matches += close(s.point, moved, 0.002);
        CHECK(matches == 1);
    }
    for (const auto& s : sols) CHECK(s.status == solve::SolutionStatus::Certified);
}

TEST_CASE("an uncertain box of unbounded tensions is reported at finite tensions with an honest residual", "[model]") {
    // Such a box (no cap, a pose near a singular one the tension filter cannot bound) has the
    // midpoint +inf in each tension. Made here from Example 2's certified solutions, uncapped: at
    // an exact equilibrium pose the reported tensions must be the equilibrium's, with a residual
    // near 0; at a pose moved off it, the residual must show it (it was taken with NaN terms
    // dropped, i.e. from the geometric equations alone).
    auto spec = test::paper_example(2);
    spec.tension_max.reset();
    const model::DgpProblem p(spec);
    solve::SerialDriver driver(p.system(), {});
    const auto r = driver.run();
    REQUIRE(r.complete());
    REQUIRE(r.solutions.size() == 5);
    const double inf = std::numeric_limits<double>::infinity();
    for (const solve::Solution& certified : r.solutions) {
        const auto exact = p.report(certified);
        REQUIRE(exact);
        solve::Solution s = certified;
        s.status = solve::SolutionStatus::Uncertain;
        for (int i = 9; i < 12; ++i) {
            s.point[i] = inf;
            s.enclosure[i] = s.unique_region[i] = interval::Interval(0.0, inf);
        }
        const auto rep = p.report(s);
        REQUIRE(rep);
        for (int i = 9; i < 12; ++i) CHECK(rep->point[i] == Approx(exact->point[i]).epsilon(1e-9));
        CHECK(rep->residual < 1e-9);
        solve::Solution one = certified;  // tau2 alone unbounded: tau1 and tau3 keep their values
        one.status = solve::SolutionStatus::Uncertain;
        one.point[10] = inf;
        one.enclosure[10] = interval::Interval(0.0, inf);
        const auto mixed = p.report(one);
        REQUIRE(mixed);
        CHECK(mixed->point[9] == exact->point[9]);
        CHECK(mixed->point[10] == Approx(exact->point[10]).epsilon(1e-9));
        CHECK(mixed->point[11] == exact->point[11]);
        s.point[0] += 0.01;  // off the equilibrium: the length of cable 1 and the balance fail
        const auto off = p.report(s);
        REQUIRE(off);
        for (int i = 9; i < 12; ++i) CHECK(std::isfinite(off->point[i]));
        CHECK(off->residual > 1e-3);
    }
}
