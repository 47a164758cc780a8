// Formulations R2 and R3: their equations vanish at equilibria, their tension filter and
// recovery, the lift of their solutions to R1 (spurious roots dropped, duplicates merged), and
// whole solves: R1, R2 and R3 return the same solutions on the paper's examples and on random
// robots with a known equilibrium.
#include <catch2/catch.hpp>

#include <random>

#include "cdpr/model/formulation_r1.hpp"
#include "cdpr/model/formulation_r2.hpp"
#include "cdpr/model/formulation_r3.hpp"
#include "cdpr/model/tension_filter.hpp"
#include "cdpr/model/tension_recovery.hpp"
#include "cdpr/solve/serial_driver.hpp"
#include "known_equilibrium.hpp"
#include "paper_examples.hpp"

using namespace cdpr;
using model::Formulation;

namespace {

struct Solved {
    std::vector<solve::Solution> pose;   // the system's own solutions (before the lift)
    std::vector<solve::Solution> r1;     // lifted (R1: the same)
    bool complete = false;
};

Solved solve_with(model::ProblemSpec spec, Formulation f, std::uint64_t max_boxes = 3000000,
                  model::R2Tensions r2 = model::R2Tensions::Forces) {
    spec.formulation = f;
    spec.r2_tensions = r2;
    const model::DgpProblem p(spec);
    solve::SerialDriver driver(p.system(), {});
    solve::DriveControl control;
    control.limits.max_boxes = max_boxes;
    const auto r = driver.run({{p.canonical_domain()}, {}, {}}, control);
    return {r.solutions, p.lift(r.solutions, {}), r.complete()};
}

double r1_scale(const model::CanonicalRobot& r) {
    double s = r.load;
    for (double rho : r.rho) s = std::max(s, rho * rho);
    return s;
}

// Same count, the same points within 1e-6 in the same sorted order, all certified, and every
// point satisfies all twelve R1 equations with the tensions recovered from its pose.
void check_same(const model::DgpProblem& p, const std::vector<solve::Solution>& r1, const std::vector<solve::Solution>& other,
                const char* name) {
    INFO(name);
    REQUIRE(other.size() == r1.size());
    for (std::size_t k = 0; k < r1.size(); ++k) {
        REQUIRE(other[k].point.size() == 12);
        for (int i = 0; i < 12; ++i) CHECK(std::fabs(other[k].point[i] - r1[k].point[i]) < 1e-6);
        CHECK(other[k].status == solve::SolutionStatus::Certified);
        const auto tau = model::recover_tensions(p.canonical(), other[k].point.data());
        for (int i = 0; i < 3; ++i) CHECK(std::fabs(tau[i] - other[k].point[9 + i]) < 1e-8);
        for (double v : model::r1_residuals(p.canonical(), other[k].point.data()))
            CHECK(std::fabs(v) < 1e-10 * r1_scale(p.canonical()));
    }
}

void check_formulations_agree(const model::ProblemSpec& spec) {
    const model::DgpProblem p(spec);
    const Solved r1 = solve_with(spec, Formulation::R1);
    REQUIRE(r1.complete);
    for (Formulation f : {Formulation::R2, Formulation::R3}) {
        const Solved s = solve_with(spec, f);
        REQUIRE(s.complete);
        check_same(p, r1.r1, s.r1, model::to_string(f));
    }
}

}  // namespace

TEST_CASE("R2 and R3 equations vanish at equilibria, and (11f') is -(15)", "[model][formulations]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    int cases = 0;
    for (int attempts = 0; cases < 20; ++attempts) {
        REQUIRE(attempts < 10000);
        const auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        ++cases;
        const model::DgpProblem p(known->spec);
        const auto y = test::to_canonical(p, known->pose);
        const auto r2 = model::r2_residuals(p.canonical(), y.data(), model::R2Tensions::Forces);
        const auto r2p = model::r2_residuals(p.canonical(), y.data(), model::R2Tensions::Paper);
        const auto r3 = model::r3_residuals(p.canonical(), y.data());
        for (int e = 0; e < 9; ++e) {
            CHECK(std::fabs(r2[e]) < 1e-8);
            CHECK(std::fabs(r2p[e]) < 1e-8);
            CHECK(std::fabs(r3[e]) < 1e-8);
        }
        // The tensions come back from the pose alone.
        const auto tau = model::recover_tensions(p.canonical(), y.data());
        for (int i = 0; i < 3; ++i) CHECK(tau[i] == Approx(y[9 + i]).epsilon(1e-9));  // canonical: units of |load|
        // Away from the equilibrium the equations are not all zero, and (11f') = -(15) anywhere.
        std::array<double, 9> q;
        for (double& v : q) v = u(rng);
        const auto f2 = model::r2_residuals(p.canonical(), q.data(), model::R2Tensions::Forces);
        const auto f2p = model::r2_residuals(p.canonical(), q.data(), model::R2Tensions::Paper);
        const auto f3 = model::r3_residuals(p.canonical(), q.data());
        CHECK(f2p[8] == Approx(-f3[6]).epsilon(1e-9));
        CHECK(std::fabs(f3[7]) + std::fabs(f3[8]) > 1e-6);
        CHECK(std::fabs(f2[6]) + std::fabs(f2[7]) > 1e-6);
    }
}

TEST_CASE("R2 and R3 systems: 9 unknowns, named equations, redundant minors for HC4", "[model][formulations]") {
    auto spec = test::paper_example(1);
    for (Formulation f : {Formulation::R2, Formulation::R3}) {
        spec.formulation = f;
        spec.redundant_equations = true;
        const model::DgpProblem p(spec);
        CHECK(p.system().num_vars() == 9);
        // 5a'-5c' (Newton's rows), 6a-6c, the three minors, 5a-5c, the redundant pair.
        CHECK(p.system().tape.num_equations() == 14);
        CHECK(model::equation_names(f, true, spec.r2_tensions).size() == 14);
        // Default HC4: (5), (6) and the redundant pair, not the three minors nor Newton's rows.
        CHECK(p.system().hc4_equations == std::vector<int>{9, 10, 11, 3, 4, 5, 12, 13});
        for (int i = 0; i < 9; ++i) CHECK(p.canonical_domain()[i].subset_of(p.searched_domain()[i]));
    }
}

TEST_CASE("the tension enclosure keeps a box whose tension system is singular", "[model][formulations]") {
    const model::DgpProblem p(test::paper_example(1));
    const auto& r = p.canonical();
    // Every cable straight down the load line: the force rows' matrix has rank 1.
    interval::Box pose(9);
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) pose[3 * i + k] = r.a[i](k) + (k == 2 ? r.rho[i] : 0.0);
    std::array<interval::Interval, 3> tensions = {interval::Interval(0, 2), interval::Interval(0, 2), interval::Interval(0, 2)};
    CHECK(model::enclose_tensions(r, pose, tensions) == solve::FilterResult::Kept);
    for (const auto& t : tensions) CHECK((t.lo() == 0.0 && t.hi() == 2.0));
    // A regular pose whose forces need a negative tension is discarded: all three cables pull
    // up and towards +x, which no positive combination balances against a load along +z.
    for (int i = 0; i < 3; ++i) {
        pose[3 * i] = r.a[i](0) - 3.0;
        pose[3 * i + 1] = r.a[i](1) + (i == 1 ? 2.0 : 0.0);
        pose[3 * i + 2] = r.a[i](2) + (i == 2 ? 2.0 : 1.0);
    }
    CHECK(model::enclose_tensions(r, pose, tensions) == solve::FilterResult::Empty);
}

TEST_CASE("Example 2: R3's spurious roots are dropped by the lift, duplicates merged", "[model][formulations]") {
    auto spec = test::paper_example(2);
    spec.formulation = Formulation::R3;
    spec.pose_filter = model::PoseFilter::Tensions;  // the tension test alone leaves spurious roots
    const model::DgpProblem p(spec);
    solve::SerialDriver driver(p.system(), {});
    const auto found = driver.run();
    REQUIRE(found.complete());
    const auto lifted = p.lift(found.solutions, {});
    CHECK(lifted.size() == 5);
    // Some certified roots of R3 are no equilibrium: their recovered tensions fail R1.
    int spurious = 0;
    for (const auto& s : found.solutions) {
        if (s.status != solve::SolutionStatus::Certified) continue;
        std::vector<double> y = s.point;
        const auto tau = model::recover_tensions(p.canonical(), y.data());
        y.insert(y.end(), tau.begin(), tau.end());
        double worst = 0.0;
        for (double v : model::r1_residuals(p.canonical(), y.data())) worst = std::max(worst, std::fabs(v));
        if (worst > 1e-3) {
            ++spurious;
            CHECK(p.lift({s}, {}).empty());
        }
    }
    CHECK(spurious >= 1);

    // The same root twice, and an uncertain box around it, lift to one certified R1 solution.
    const auto certified = std::find_if(found.solutions.begin(), found.solutions.end(), [&](const solve::Solution& s) {
        return s.status == solve::SolutionStatus::Certified && p.lift({s}, {}).size() == 1;
    });
    REQUIRE(certified != found.solutions.end());
    solve::Solution blurred = *certified;
    blurred.status = solve::SolutionStatus::Uncertain;
    for (std::size_t i = 0; i < 9; ++i)
        blurred.enclosure[i] = {certified->point[i] - 2e-4, certified->point[i] + 2e-4};
    blurred.unique_region = blurred.enclosure;
    const auto once = p.lift({*certified, blurred, *certified}, {});
    REQUIRE(once.size() == 1);
    CHECK(once[0].status == solve::SolutionStatus::Certified);
    const auto alone = p.lift({blurred}, {});  // the uncertain box alone is certified on R1
    REQUIRE(alone.size() == 1);
    CHECK(alone[0].status == solve::SolutionStatus::Certified);
    for (int i = 0; i < 12; ++i) CHECK(std::fabs(alone[0].point[i] - once[0].point[i]) < 1e-9);
}

TEST_CASE("the lift's fast path never takes a neighbouring root", "[model][formulations]") {
    // A certified pose root whose polished point lies next to another equilibrium (constructed:
    // root A's enclosure and unique region, root B's point): Newton from that point converges to
    // B, which the fast path must refuse (B is not in A's unique region); the sound path then
    // finds A.
    auto spec = test::paper_example(1);
    spec.formulation = Formulation::R3;
    const model::DgpProblem p(spec);
    solve::SerialDriver driver(p.system(), {});
    const auto found = driver.run();
    REQUIRE(found.complete());
    std::vector<solve::Solution> roots;
    for (const auto& s : found.solutions)
        if (s.status == solve::SolutionStatus::Certified && p.lift({s}, {}).size() == 1) roots.push_back(s);
    REQUIRE(roots.size() >= 2);
    const solve::Solution& a = roots[0];
    const solve::Solution& b = roots[1];
    solve::Solution misled = a;
    misled.point = b.point;
    const auto lifted = p.lift({misled}, {});
    REQUIRE(lifted.size() == 1);
    CHECK(lifted[0].status == solve::SolutionStatus::Certified);
    for (int i = 0; i < 9; ++i) {
        INFO("coordinate " << i);
        CHECK(a.enclosure[i].contains(lifted[0].point[i]));
        CHECK(std::fabs(lifted[0].point[i] - a.point[i]) < 1e-9);
    }
}

TEST_CASE("Example 1: R1, R2 and R3 return the same 6 certified equilibria", "[model][formulations][e2e]") {
    check_formulations_agree(test::paper_example(1));
}

TEST_CASE("Example 2: R1, R2 and R3 return the same 5 certified equilibria", "[model][formulations][e2e]") {
    check_formulations_agree(test::paper_example(2));
    // R2 with the paper's tension rows too.
    const auto spec = test::paper_example(2);
    const model::DgpProblem p(spec);
    const Solved paper = solve_with(spec, Formulation::R2, 3000000, model::R2Tensions::Paper);
    REQUIRE(paper.complete);
    check_same(p, solve_with(spec, Formulation::R1).r1, paper.r1, "R2, rows 10a 10d 10e");
}

TEST_CASE("random robots with a known equilibrium: R1, R2 and R3 agree and find it", "[model][formulations][property]") {
    std::mt19937_64 rng(1788);
    int cases = 0;
    for (int attempts = 0; cases < 5; ++attempts) {
        REQUIRE(attempts < 10000);
        const auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        // Keep the suite short: only robots that R1 solves within 60,000 boxes.
        const Solved r1 = solve_with(known->spec, Formulation::R1, 60000);
        if (!r1.complete) continue;
        ++cases;
        INFO("case " << cases << ", attempt " << attempts);
        const model::DgpProblem p(known->spec);
        const auto y = test::to_canonical(p, known->pose);
        const bool held = std::any_of(r1.r1.begin(), r1.r1.end(), [&](const solve::Solution& s) {
            for (int i = 0; i < 12; ++i)
                if (std::fabs(s.point[i] - y[i]) > 1e-6) return false;
            return true;
        });
        CHECK(held);
        for (Formulation f : {Formulation::R2, Formulation::R3}) {
            const Solved s = solve_with(known->spec, f);
            REQUIRE(s.complete);
            check_same(p, r1.r1, s.r1, model::to_string(f));
        }
    }
}

TEST_CASE("Newton's rows 5a'-5c' are (5) minus the two cable equations, times -1/2, in every formulation", "[model][formulations]") {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-12.0, 12.0);
    for (Formulation f : {Formulation::R1, Formulation::R2, Formulation::R3}) {
        auto spec = test::paper_example(2);
        spec.formulation = f;
        const model::DgpProblem p(spec);
        const auto& tape = p.system().tape;
        const auto names = model::equation_names(f, false, spec.r2_tensions);
        REQUIRE(names[0] == "5a'");
        REQUIRE(names[9 + (f == Formulation::R1 ? 3 : 0)] == "5a");
        expr::Workspace w;
        tape.prepare(w);
        for (int trial = 0; trial < 200; ++trial) {
            std::vector<double> y(12);
            for (double& v : y) v = u(rng);
            const auto r1 = model::r1_residuals(p.canonical(), y.data());  // (5a-c), (6a-c), (10)
            const double combined[3] = {-0.5 * (r1[0] - r1[3] - r1[4]), -0.5 * (r1[1] - r1[3] - r1[5]),
                                        -0.5 * (r1[2] - r1[4] - r1[5])};
            for (int e = 0; e < 3; ++e) {
                INFO(model::to_string(f) << " " << names[e] << " trial " << trial);
                CHECK(tape.eval(e, y.data(), w) == Approx(combined[e]).margin(1e-9));
            }
        }
    }
}
