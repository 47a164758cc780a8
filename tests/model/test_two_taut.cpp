// The two-taut sub-problem (ProblemSpec::slack_cable, formulation_r1.hpp): robots built around a
// known equilibrium that hangs on two cables, the third one slack, must have it found, certified
// and re-proved on the user's numbers, with its slack margin; every equilibrium the solver reports
// is checked by equations written here (lengths, the slack inequality, force and moment balance
// with the taut cables only); and a multistart Newton on those equations finds no equilibrium the
// solver missed.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/model/formulation_r1.hpp"
#include "cdpr/model/tension_direction_filter.hpp"
#include "cdpr/model/tension_filter.hpp"
#include "cdpr/solve/serial_driver.hpp"
#include "known_equilibrium.hpp"

using namespace cdpr;
using model::Vec3;

namespace {

// b1, b2, b3 (base frame), tau1..tau3 (the slack one 0)
using TwoTaut = test::KnownEquilibrium;

// Two forces and the load balance only when their lines meet: cables i, k on lines through a
// point P, the load through P too, G on its line; the slack cable j a little longer than its
// distance.
std::optional<TwoTaut> random_two_taut(std::mt19937_64& rng, int slack) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto vec = [&](double s) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * s; };
    std::array<Vec3, 3> a, b;
    for (int i = 0; i < 3; ++i) a[i] = Vec3(6 * u(rng), 6 * u(rng), 0.8 * u(rng));
    const Vec3 P(2 * u(rng), 2 * u(rng), 4.5 + 1.5 * u(rng));
    std::array<double, 3> tau{};
    Vec3 F = Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
        if (i == slack) continue;
        b[i] = a[i] + (1.0 + 0.3 * u(rng)) * (P - a[i]);
        tau[i] = 0.3 + 0.7 * std::fabs(u(rng));
        F += tau[i] * (a[i] - b[i]).normalized();
    }
    const int i0 = slack == 0 ? 1 : 0, i1 = slack == 2 ? 1 : 2;
    if ((b[i0] - b[i1]).norm() < 0.5 || (b[i0] - b[i1]).norm() > 3.0) return std::nullopt;
    b[slack] = 0.5 * (b[i0] + b[i1]) + vec(1.0);
    const Vec3 g = P + 1.5 * u(rng) * F.normalized();  // on the load's line through P
    TwoTaut k;
    auto& robot = k.spec.instance.robot;
    robot.base = a;
    const Eigen::Matrix3d Rp = Eigen::AngleAxisd(2.0 * u(rng), vec(1.0).normalized()).toRotationMatrix();
    const Vec3 op = vec(0.5);
    for (int i = 0; i < 3; ++i) robot.platform[i] = Rp * (b[i] - P) + op;
    robot.center_of_mass = Rp * (g - P) + op;
    robot.load = -F * 9.81;  // newtons: the tensions scale with it
    for (int i = 0; i < 3; ++i) tau[i] *= 9.81;
    for (int i = 0; i < 3; ++i) k.spec.instance.lengths[i] = (a[i] - b[i]).norm();
    k.spec.instance.lengths[slack] *= 1.05 + 0.2 * std::fabs(u(rng));
    k.spec.slack_cable = slack;
    return test::with_pose(k, b, tau);
}

// The platform's rigid motion from B' to b (Kabsch), applied to G'.
Vec3 center_of_mass(const model::Robot& robot, const std::array<Vec3, 3>& b) {
    Vec3 cp = Vec3::Zero(), cb = Vec3::Zero();
    for (int i = 0; i < 3; ++i) cp += robot.platform[i] / 3, cb += b[i] / 3;
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 3; ++i) h += (robot.platform[i] - cp) * (b[i] - cb).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
    d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
    const Eigen::Matrix3d R = svd.matrixV() * d * svd.matrixU().transpose();
    return cb + R * (robot.center_of_mass - cp);
}

// The sub-problem's equations, written here: 3 rigid distances, the taut cables' lengths, the
// force and the moment (about the origin) balance with the taut cables; unknowns b1, b2, b3 and
// the two taut tensions (11).
Eigen::VectorXd residuals(const model::Instance& in, int slack, const Eigen::VectorXd& x) {
    std::array<Vec3, 3> b;
    for (int i = 0; i < 3; ++i) b[i] = x.segment<3>(3 * i);
    Eigen::VectorXd f(11);
    const auto& P = in.robot.platform;
    f(0) = (b[1] - b[0]).squaredNorm() - (P[1] - P[0]).squaredNorm();
    f(1) = (b[2] - b[0]).squaredNorm() - (P[2] - P[0]).squaredNorm();
    f(2) = (b[2] - b[1]).squaredNorm() - (P[2] - P[1]).squaredNorm();
    Vec3 force = in.robot.load, moment = center_of_mass(in.robot, b).cross(in.robot.load);
    for (int i = 0, t = 0, row = 3; i < 3; ++i) {
        if (i == slack) continue;
        f(row++) = (b[i] - in.robot.base[i]).norm() - in.lengths[i];
        const Vec3 pull = x(9 + t++) * (in.robot.base[i] - b[i]) / in.lengths[i];
        force += pull;
        moment += b[i].cross(pull);
    }
    f.segment<3>(5) = force;
    f.segment<3>(8) = moment;
    return f;
}

Eigen::VectorXd unknowns(const std::array<double, 12>& pose, int slack) {
    Eigen::VectorXd x(11);
    for (int i = 0; i < 9; ++i) x(i) = pose[i];
    for (int i = 0, t = 0; i < 3; ++i)
        if (i != slack) x(9 + t++) = pose[9 + i];
    return x;
}

// Newton with a finite-difference Jacobian; nullopt when it does not converge.
std::optional<Eigen::VectorXd> newton(const model::Instance& in, int slack, Eigen::VectorXd x) {
    for (int it = 0; it < 60; ++it) {
        const Eigen::VectorXd f = residuals(in, slack, x);
        if (!f.allFinite()) return std::nullopt;
        if (f.cwiseAbs().maxCoeff() < 1e-11 * (1 + in.robot.load.norm())) return x;
        Eigen::MatrixXd J(11, 11);
        for (int k = 0; k < 11; ++k) {
            Eigen::VectorXd h = x;
            const double step = 1e-7 * (1 + std::fabs(x(k)));
            h(k) += step;
            J.col(k) = (residuals(in, slack, h) - f) / step;
        }
        const Eigen::VectorXd dx = J.fullPivLu().solve(-f);
        if (!dx.allFinite()) return std::nullopt;
        x += dx;
    }
    return std::nullopt;
}

struct Found {
    std::vector<model::ReportedSolution> solutions;
    bool complete = false;
};

Found solve_sub_problem(const model::ProblemSpec& spec) {
    const model::DgpProblem p(spec);
    solve::SerialDriver driver(p.system(), {});
    solve::DriveControl control;
    control.limits.max_time_s = 20.0;
    const auto r = driver.run({{p.canonical_domain()}, {}, {}}, control);
    Found out{{}, r.complete()};
    for (const auto& s : p.lift(r.solutions, {}))
        if (auto rep = p.report(s)) out.solutions.push_back(*rep);
    return out;
}

}  // namespace

TEST_CASE("two taut cables: a known hanging equilibrium is found, certified, with its slack", "[model][slack]") {
    std::mt19937_64 rng(20261215);
    int cases = 0, newton_found = 0;
    for (int attempts = 0; cases < 6; ++attempts) {
        REQUIRE(attempts < 5000);
        const int slack = cases % 3;
        const auto known = random_two_taut(rng, slack);
        if (!known) continue;
        ++cases;
        const model::Instance& in = known->spec.instance;
        REQUIRE(residuals(in, slack, unknowns(known->pose, slack)).cwiseAbs().maxCoeff() < 1e-9 * in.robot.load.norm());
        const Found found = solve_sub_problem(known->spec);
        INFO("case " << cases << ", cable " << slack + 1 << " slack: " << found.solutions.size() << " solutions, complete "
                     << found.complete);
        REQUIRE(found.complete);
        bool held = false;
        for (const auto& s : found.solutions) {
            CHECK(s.slack_cable == slack);
            CHECK(s.point[9 + slack] == 0.0);
            CHECK(s.verified == (s.status == solve::SolutionStatus::Certified));
            if (s.status != solve::SolutionStatus::Certified) continue;
            // Checked by the equations of this file, on the reported point.
            const Eigen::VectorXd f = residuals(in, slack, unknowns(s.point, slack));
            CHECK(f.head<5>().cwiseAbs().maxCoeff() < 1e-6);
            CHECK(f.tail<6>().cwiseAbs().maxCoeff() < 1e-6 * in.robot.load.norm());
            const Vec3 bj(s.point[3 * slack], s.point[3 * slack + 1], s.point[3 * slack + 2]);
            CHECK(s.slack_margin == Approx(in.lengths[slack] - (bj - in.robot.base[slack]).norm()).margin(1e-12));
            CHECK(s.slack_margin >= -1e-9);
            for (int i = 0; i < 3; ++i) CHECK(s.point[9 + i] >= 0.0);
            bool same = true;
            for (int i = 0; i < 12; ++i) same = same && std::fabs(s.point[i] - known->pose[i]) < 1e-6 * (1 + std::fabs(known->pose[i]));
            if (same) {
                held = true;
                CHECK(s.slack_margin > 0.0);
                CHECK(s.stability != model::Stability::Undecided);
                CHECK(std::isfinite(s.eigenvalues[3]));  // four free motions
            }
        }
        CHECK(held);
        // Multistart Newton on this file's equations: every equilibrium it reaches (tensions
        // >= 0, the slack cable not longer than its length) is among the solver's.
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int start = 0; start < 150; ++start) {
            Eigen::VectorXd x = unknowns(known->pose, slack);
            for (int i = 0; i < 9; ++i) x(i) += 2.0 * u(rng);
            for (int t = 9; t < 11; ++t) x(t) = in.robot.load.norm() * (0.5 + std::fabs(u(rng)));
            const auto root = newton(in, slack, x);
            if (!root || (*root)(9) < 0 || (*root)(10) < 0) continue;
            const Vec3 bj = root->segment<3>(3 * slack);
            if ((bj - in.robot.base[slack]).norm() > in.lengths[slack]) continue;
            ++newton_found;
            bool among = false;
            for (const auto& s : found.solutions) {
                double d = 0;
                for (int i = 0; i < 9; ++i) d = std::max(d, std::fabs(s.point[i] - (*root)(i)));
                among = among || d < 1e-5;
            }
            INFO("Newton root b1 = " << root->head<3>().transpose());
            CHECK(among);
        }
    }
    CHECK(newton_found > 0);
}

TEST_CASE("the slack variable's formulation is R1's where the slack cable is taut", "[model][slack]") {
    // At an all-taut equilibrium with tau_j = 0 (the border of the sets), the two-taut equations
    // hold with s_j = 0: the residuals of both writings agree.
    std::mt19937_64 rng(7);
    const auto known = random_two_taut(rng, 2);
    REQUIRE(known);
    model::ProblemSpec taut = known->spec;
    taut.slack_cable = -1;
    for (int i = 0; i < 3; ++i)
        taut.instance.lengths[i] = (Vec3(known->pose[3 * i], known->pose[3 * i + 1], known->pose[3 * i + 2]) -
                                    taut.instance.robot.base[i]).norm();
    model::ProblemSpec sub = taut;
    sub.slack_cable = 2;
    const model::DgpProblem all(taut), two(sub);
    std::array<double, 12> y{};
    for (int i = 0; i < 3; ++i) {
        const Vec3 v = all.frame().to_canonical(Vec3(known->pose[3 * i], known->pose[3 * i + 1], known->pose[3 * i + 2]));
        for (int k = 0; k < 3; ++k) y[3 * i + k] = v(k);
    }
    for (int i = 0; i < 2; ++i) y[9 + i] = known->pose[9 + i] / all.canonical().load_newtons;
    y[11] = 0.0;  // tau3 = 0 for R1, s3 = 0 for the sub-problem
    const auto f_all = model::r1_residuals(all.canonical(), y.data());
    const auto f_two = model::r1_residuals(two.canonical(), y.data(), 2);
    for (int k = 0; k < 12; ++k) {
        CHECK(std::fabs(f_all[k]) < 1e-9);
        CHECK(f_two[k] == Approx(f_all[k]).margin(1e-12));
    }
}

TEST_CASE("the two-taut tension and direction filters keep every known equilibrium", "[model][slack]") {
    // Boxes around known two-taut equilibria, from tiny to wide, tensions unbounded or capped:
    // the filter may narrow the tensions but must keep the true ones (canonical units).
    std::mt19937_64 rng(99);
    int cases = 0, bounded = 0;
    for (int attempts = 0; cases < 30; ++attempts) {
        REQUIRE(attempts < 20000);
        const int slack = cases % 3;
        const auto known = random_two_taut(rng, slack);
        if (!known) continue;
        ++cases;
        const model::DgpProblem p(known->spec);
        const double Q = p.canonical().load_newtons;
        std::array<double, 12> y{};
        for (int i = 0; i < 3; ++i) {
            const Vec3 v = p.frame().to_canonical(Vec3(known->pose[3 * i], known->pose[3 * i + 1], known->pose[3 * i + 2]));
            for (int k = 0; k < 3; ++k) y[3 * i + k] = v(k);
            y[9 + i] = known->pose[9 + i] / Q;
        }
        for (const double half : {1e-7, 1e-4, 1e-2, 0.3, 1.0}) {
            for (const bool capped : {false, true}) {
                interval::Box b(12);
                for (int i = 0; i < 9; ++i) b[i] = {y[i] - half, y[i] + half};
                for (int i = 0; i < 3; ++i)
                    b[9 + i] = capped ? interval::Interval(0.0, 2.0 * y[9 + i] + 1.0) : interval::Interval(0.0, INFINITY);
                b[9 + slack] = interval::Interval(0.0, 1.0);  // the slack variable's slot: left alone
                const std::array<double, 3> cap{b[9].hi(), b[10].hi(), b[11].hi()};
                const auto f = model::contract_two_tensions(p.canonical(), b, cap, slack);
                INFO("case " << cases << ", slack cable " << slack + 1 << ", half-width " << half << ", capped " << capped);
                REQUIRE(f == solve::FilterResult::Kept);
                for (int i = 0; i < 3; ++i)
                    if (i != slack) CHECK(b[9 + i].contains(y[9 + i]));
                CHECK((b[9 + slack].lo() == 0.0 && b[9 + slack].hi() == 1.0));
                // The directions filter with the slack cable's direction at 0 keeps the pose. (Up to
                // the frame change's rounding: y is the input's pose moved into the canonical
                // frame, the canonical problem a rounded copy; with cables 1 and 2 taut the pose
                // lies in the plane y = 0 of the canonical frame, which y misses by 4e-16.)
                REQUIRE(model::TensionDirectionFilter(p.canonical()).contract(b, slack));
                for (int i = 0; i < 9; ++i) {
                    const double tol = 1e-12 * (1 + std::fabs(y[i]));
                    CHECK(!interval::intersect(b[i], interval::Interval(y[i] - tol, y[i] + tol)).is_empty());
                }
                if (!capped && half <= 1e-4) bounded += std::isfinite(b[9 + (slack + 1) % 3].hi());
            }
        }
    }
    CHECK(bounded >= 55);  // tiny boxes: the unbounded tensions get a finite bound
}
