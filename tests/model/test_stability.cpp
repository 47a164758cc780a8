// Stability of the equilibria (model/stability.hpp) and the pose read-out (platform_pose.hpp).
//
// The energy check is independent of the implementation's Hessian: the platform is moved by
// exact rigid motions (a translation v and a rotation exp(w) about B1, with w = w' / ell), projected
// back onto the three cable lengths by Gauss-Newton on finite-difference Jacobians, and the
// potential -Q z_g is compared before and after. On the constraint manifold U equals the
// Lagrangian, whose gradient vanishes, so U rises by 1/2 eps^2 t^T H t + O(eps^3) along a tangent
// direction t: the sign of the change tells stability, its size checks the Hessian.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <random>

#include "cdpr/model/platform_pose.hpp"
#include "cdpr/model/stability.hpp"
#include "cdpr/solve/serial_driver.hpp"
#include "known_equilibrium.hpp"
#include "paper_examples.hpp"

using namespace cdpr;
using model::Vec3;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat36 = Eigen::Matrix<double, 3, 6>;

namespace {

// Rigid motions of the platform about the solution, in the coordinates of stability.hpp.
class Motions {
public:
    Motions(const model::CanonicalRobot& robot, const double* point) : robot_(robot) {
        for (int i = 0; i < 3; ++i) b_[i] = Vec3(point[3 * i], point[3 * i + 1], point[3 * i + 2]);
        g_ = robot.center_of_mass(b_[0], b_[1], b_[2]);
        ell_ = model::platform_length_scale(robot);
        for (int i = 0; i < 3; ++i) length_[i] = (b_[i] - robot.a[i]).norm();
    }
    double ell() const { return ell_; }

    // The cable lengths minus those at the solution.
    Vec3 constraints(const Vec6& xi) const {
        const Eigen::Matrix3d R = rotation(xi);
        Vec3 c;
        for (int i = 0; i < 3; ++i)
            c(i) = (b_[0] + xi.head<3>() + R * (b_[i] - b_[0]) - robot_.a[i]).norm() - length_[i];
        return c;
    }
    // U(xi) - U(0) = -Q (z_g(xi) - z_g(0)), without the cancellation of two large potentials.
    double potential_change(const Vec6& xi) const {
        const Eigen::Matrix3d R = rotation(xi);
        const Vec3 dg = xi.head<3>() + (R - Eigen::Matrix3d::Identity()) * (g_ - b_[0]);
        return -robot_.load * dg(2);
    }
    Mat36 jacobian(const Vec6& xi) const {
        Mat36 j;
        const double h = 1e-6 * ell_;
        for (int k = 0; k < 6; ++k) {
            Vec6 p = xi, m = xi;
            p(k) += h;
            m(k) -= h;
            j.col(k) = (constraints(p) - constraints(m)) / (2 * h);
        }
        return j;
    }
    // Back onto the constraints by minimum-norm Gauss-Newton steps.
    Vec6 project(Vec6 xi) const {
        for (int it = 0; it < 8; ++it) {
            const Vec3 c = constraints(xi);
            if (c.cwiseAbs().maxCoeff() < 1e-15 * ell_) break;
            const Mat36 j = jacobian(xi);
            xi -= j.transpose() * (j * j.transpose()).ldlt().solve(c);
        }
        return xi;
    }
    // An orthonormal basis of the tangent space of the constraints at the solution.
    Eigen::Matrix<double, 6, 3> tangent_basis() const {
        const Eigen::JacobiSVD<Mat36> svd(jacobian(Vec6::Zero()), Eigen::ComputeFullV);
        return svd.matrixV().rightCols<3>();
    }

private:
    Eigen::Matrix3d rotation(const Vec6& xi) const {
        const Vec3 w = xi.tail<3>() / ell_;
        if (w.norm() == 0.0) return Eigen::Matrix3d::Identity();
        return Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    }

    const model::CanonicalRobot& robot_;
    std::array<Vec3, 3> b_;
    Vec3 g_;
    double ell_;
    std::array<double, 3> length_;
};

// Moves the platform along many tangent directions and checks the energy against the report:
// rises everywhere iff stable, falls along the first eigenvector iff unstable, and
// 2 dU / eps^2 = t^T H t with H the implementation's Hessian.
void check_energy(const model::CanonicalRobot& robot, const double* point, std::mt19937_64& rng) {
    const model::StabilityAnalysis a = model::analyse_stability(robot, point);
    const Motions m(robot, point);
    const double eps = 1e-3 * m.ell();
    const double scale = std::max(a.hessian.norm(), robot.load / m.ell());
    const Eigen::Matrix<double, 6, 3> Z = m.tangent_basis();
    std::normal_distribution<double> n(0.0, 1.0);
    int rises = 0, falls = 0;
    double worst = 0.0, lowest = std::numeric_limits<double>::infinity();
    auto probe = [&](const Vec6& t) {
        const Vec6 xi = m.project(eps * t);
        REQUIRE(m.constraints(xi).cwiseAbs().maxCoeff() < 1e-13 * m.ell());
        REQUIRE((xi - eps * t).norm() < 1e-2 * eps);  // still along t
        const double du = m.potential_change(xi);
        (du > 0 ? rises : falls)++;
        const double q = 2 * du / (eps * eps);
        worst = std::max(worst, std::fabs(q - t.dot(a.hessian * t)));
        lowest = std::min(lowest, q);
        return du;
    };
    for (int s = 0; s < 200; ++s) {
        Vec3 y(n(rng), n(rng), n(rng));
        probe(Z * y.normalized());
    }
    // Along the implementation's eigenvectors (unit vectors of the tangent space): eig_k.
    std::array<double, 3> along{};
    for (int k = 0; k < 3; ++k) {
        const Vec6 t = a.eigenvectors.col(k);
        CHECK((a.constraint_jacobian * t).norm() < 1e-12);
        CHECK(std::fabs(t.norm() - 1.0) < 1e-12);
        along[k] = 2 * probe(t) / (eps * eps);
    }
    INFO(model::to_string(a.status) << ", eigenvalues " << a.eigenvalues[0] << " " << a.eigenvalues[1] << " "
                                    << a.eigenvalues[2] << "; along them " << along[0] << " " << along[1] << " "
                                    << along[2] << "; rises " << rises << ", falls " << falls << ", |2dU/eps^2 - tHt| <= "
                                    << worst << ", scale " << scale);
    // The second-order model holds to O(eps / ell) = 1e-3 relative.
    CHECK(worst < 2e-3 * scale);
    for (int k = 0; k < 3; ++k) CHECK(std::fabs(along[k] - a.eigenvalues[k]) < 2e-3 * scale);
    CHECK(lowest > a.eigenvalues[0] - 2e-3 * scale);  // eig1 is the minimum over unit tangents
    if (a.status == model::Stability::Stable) CHECK(falls == 0);
    if (a.status == model::Stability::Unstable) {
        CHECK(falls > 0);
        CHECK(along[0] < 0.0);
    }
    if (a.status != model::Stability::Undecided) CHECK((falls == 0) == (a.status == model::Stability::Stable));
}

// The gradient of the Lagrangian vanishes (N; relative to the load).
void check_gradient(const model::CanonicalRobot& robot, const double* point) {
    const model::StabilityAnalysis a = model::analyse_stability(robot, point);
    INFO("gradient " << a.gradient.transpose());
    CHECK(a.gradient.cwiseAbs().maxCoeff() < 1e-9 * robot.load);
}

struct Solved {
    std::vector<model::ReportedSolution> reported;
    std::vector<std::vector<double>> canonical;  // the polished points, canonical frame
};

Solved solve_example(const model::DgpProblem& p) {
    solve::SerialDriver driver(p.system(), {});
    const auto r = driver.run();
    REQUIRE(r.complete());
    Solved out;
    for (const auto& s : r.solutions)
        if (auto rep = p.report(s)) {
            out.reported.push_back(*rep);
            out.canonical.push_back(s.point);
        }
    return out;
}

// b_i = b_1 + R (B_i' - B_1') and G = b_1 + R (G' - B_1') with R from the reported angles.
void check_pose(const model::Robot& robot, const model::ReportedSolution& r) {
    const Eigen::Matrix3d R = model::rotation_from_roll_pitch_yaw(
        Vec3(r.roll_pitch_yaw_deg[0], r.roll_pitch_yaw_deg[1], r.roll_pitch_yaw_deg[2]) / model::kDegreesPerRadian);
    const Vec3 b1(r.point[0], r.point[1], r.point[2]);
    for (int i = 0; i < 3; ++i) {
        const Vec3 bi(r.point[3 * i], r.point[3 * i + 1], r.point[3 * i + 2]);
        CHECK((b1 + R * (robot.platform[i] - robot.platform[0]) - bi).norm() < 1e-9);
    }
    CHECK((b1 + R * (robot.center_of_mass - robot.platform[0]) - r.center_of_mass).norm() < 1e-9);
    CHECK(r.roll_pitch_yaw_deg[1] >= -90.0);
    CHECK(r.roll_pitch_yaw_deg[1] <= 90.0);
}

}  // namespace

TEST_CASE("stability of the paper's examples: 1 of 6 and 4 of 5 stable", "[model][stability]") {
    std::mt19937_64 rng(7);
    for (int ex : {1, 2}) {
        const model::DgpProblem p(test::paper_example(ex));
        const Solved solved = solve_example(p);
        REQUIRE(solved.reported.size() == (ex == 1 ? 6u : 5u));
        int stable = 0, unstable = 0;
        double stable_gz = 0.0, highest_g = 0.0;
        for (std::size_t k = 0; k < solved.reported.size(); ++k) {
            const model::ReportedSolution& r = solved.reported[k];
            INFO("example " << ex << ", solution at x1 = " << r.point[0] << ": " << model::to_string(r.stability)
                            << ", eig1 " << r.eigenvalues[0]);
            stable += r.stability == model::Stability::Stable;
            unstable += r.stability == model::Stability::Unstable;
            if (r.stability == model::Stability::Stable) stable_gz = std::max(stable_gz, r.center_of_mass(2));
            highest_g = std::max(highest_g, r.center_of_mass(2));
            CHECK(r.eigenvalues[0] <= r.eigenvalues[1]);
            CHECK(r.eigenvalues[1] <= r.eigenvalues[2]);
            check_gradient(p.canonical(), solved.canonical[k].data());
            check_energy(p.canonical(), solved.canonical[k].data(), rng);
            check_pose(test::paper_example(ex).instance.robot, r);
        }
        CHECK(stable == (ex == 1 ? 1 : 4));
        CHECK(unstable == (ex == 1 ? 5 : 1));
        // The lowest G (largest z: the load acts along +z) is the least potential energy of all
        // equilibria; here it is a stable one.
        CHECK(stable_gz == highest_g);
    }
}

TEST_CASE("random robots with a known equilibrium: the energy rises along length-keeping motions iff stable",
          "[model][stability]") {
    std::mt19937_64 rng(1789), probes(3);
    int stable = 0, unstable = 0, cases = 0;
    for (int attempts = 0; cases < 60; ++attempts) {
        REQUIRE(attempts < 100000);
        const auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        ++cases;
        const model::DgpProblem p(known->spec);
        const auto point = test::to_canonical(p, known->pose);
        INFO("case " << cases);
        check_gradient(p.canonical(), point.data());
        check_energy(p.canonical(), point.data(), probes);
        const auto a = model::analyse_stability(p.canonical(), point.data());
        stable += a.status == model::Stability::Stable;
        unstable += a.status == model::Stability::Unstable;
    }
    INFO(stable << " stable, " << unstable << " unstable of " << cases);
    CHECK(stable >= 5);  // both kinds are exercised
    CHECK(unstable >= 5);
}

TEST_CASE("the gradient of the Lagrangian tells equilibria: it vanishes only with the solution's tensions",
          "[model][stability]") {
    std::mt19937_64 rng(11);
    for (int cases = 0; cases < 10;) {
        const auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        ++cases;
        const model::DgpProblem p(known->spec);
        auto point = test::to_canonical(p, known->pose);
        const double Q = p.canonical().load;
        CHECK(model::analyse_stability(p.canonical(), point.data()).gradient.cwiseAbs().maxCoeff() < 1e-9 * Q);
        auto flipped = point;  // the opposite sign convention: L = U - sum tau_i c_i
        for (int i = 9; i < 12; ++i) flipped[i] = -point[i];
        CHECK(model::analyse_stability(p.canonical(), flipped.data()).gradient.cwiseAbs().maxCoeff() > 0.1 * Q);
        CHECK(model::analyse_stability(p.canonical(), flipped.data()).status == model::Stability::Undecided);
        auto moved = point;  // off the equilibrium
        moved[2] += 0.01;
        CHECK(model::analyse_stability(p.canonical(), moved.data()).gradient.cwiseAbs().maxCoeff() > 1e-4 * Q);
    }
}

TEST_CASE("the reported orientation and G reproduce the platform points", "[model][pose]") {
    std::mt19937_64 rng(5);
    for (int cases = 0; cases < 20;) {
        const auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        ++cases;
        const model::DgpProblem p(known->spec);
        solve::Solution s;
        s.status = solve::SolutionStatus::Certified;
        const auto c = test::to_canonical(p, known->pose);
        s.point.assign(c.begin(), c.end());
        s.enclosure = interval::Box(12);
        for (int i = 0; i < 12; ++i) s.enclosure[i] = interval::Interval(c[i]);
        const auto r = p.report(s);
        REQUIRE(r);
        check_pose(known->spec.instance.robot, *r);
        CHECK(r->stability == model::analyse_stability(p.canonical(), c.data()).status);
    }
}

TEST_CASE("roll-pitch-yaw round-trips, gimbal lock included", "[model][pose]") {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        const Vec3 axis = Vec3(u(rng), u(rng), u(rng)).normalized();
        const Eigen::Matrix3d R = Eigen::AngleAxisd(3.0 * u(rng), axis).toRotationMatrix();
        const Vec3 rpy = model::roll_pitch_yaw(R);
        CHECK((model::rotation_from_roll_pitch_yaw(rpy) - R).norm() < 1e-12);
    }
    for (double pitch : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
        const Eigen::Matrix3d R = model::rotation_from_roll_pitch_yaw(Vec3(0.3, pitch, -1.1));
        CHECK((model::rotation_from_roll_pitch_yaw(model::roll_pitch_yaw(R)) - R).norm() < 1e-12);
    }
    // Fixed axes: roll alone turns about the base x axis.
    const Eigen::Matrix3d Rx = model::rotation_from_roll_pitch_yaw(Vec3(0.5, 0, 0));
    CHECK((Rx * Vec3::UnitX() - Vec3::UnitX()).norm() < 1e-15);
    CHECK(std::fabs((Rx * Vec3::UnitY())(2) - std::sin(0.5)) < 1e-15);
    // Kabsch: a rotated and shifted triangle gives back the rotation.
    const std::array<Vec3, 3> platform = {Vec3(0.1, 0.2, 0.3), Vec3(1.5, 0.2, -0.1), Vec3(0.4, 1.1, 0.9)};
    const Eigen::Matrix3d R = model::rotation_from_roll_pitch_yaw(Vec3(2.5, -0.4, 1.0));
    std::array<Vec3, 3> b;
    for (int i = 0; i < 3; ++i) b[i] = Vec3(3, -2, 7) + R * platform[i];
    CHECK((model::platform_rotation(platform, b) - R).norm() < 1e-12);
}
