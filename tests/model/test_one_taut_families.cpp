// The one-cable families (one_taut_families.hpp): on random robots, dense sampling of the angle
// with poses rebuilt here (Eigen rotations, the documented definition of theta) agrees with the
// arcs away from their ends; on the paper's Example 2 every arc end is an equilibrium the
// two-taut searches find (a second tension 0), and every such equilibrium is an arc end.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/model/one_taut_families.hpp"
#include "cdpr/solve/serial_driver.hpp"

using namespace cdpr;
using model::Vec3;

namespace {

// theta as the guide defines it, and the slack margins of the two other cables, for the
// orientation R of a family (b_i on the load line below A_i).
struct Sample {
    double theta;
    double worst_margin;  // min over the other cables of rho_k - |b_k - A_k|
};

Sample sample(const model::Instance& in, int i, bool hanging, const Eigen::Matrix3d& R) {
    const auto& r = in.robot;
    const Vec3 l = r.load.normalized();
    int m = 0;
    for (int k = 1; k < 3; ++k)
        if (std::fabs(r.load(k)) < std::fabs(r.load(m))) m = k;
    const Vec3 e1 = (Vec3::Unit(m) - l(m) * l).normalized(), e2 = l.cross(e1);
    const Vec3 u = (r.center_of_mass - r.platform[i]).normalized();
    const Vec3 bi = r.base[i] + in.lengths[i] * l;
    Sample s{0.0, INFINITY};
    bool placed = false;
    for (int k = 0; k < 3; ++k) {
        if (k == i) continue;
        const Vec3 w = r.platform[k] - r.platform[i];
        const Vec3 perp = R * (w - w.dot(u) * u);
        if (!placed && perp.norm() > 1e-12) s.theta = std::atan2(perp.dot(e2), perp.dot(e1)), placed = true;
        s.worst_margin = std::min(s.worst_margin, in.lengths[k] - (bi + R * w - r.base[k]).norm());
    }
    (void)hanging;
    return s;
}

// Is theta inside an arc (by more than `margin` from its ends)?
int where(const model::OneTautFamily& f, double theta, double margin) {
    // 1: inside by margin, -1: outside by margin, 0: near an end
    for (const auto& a : f.arcs) {
        if (a.full) return 1;
        const double two_pi = 2 * std::numbers::pi;
        double t = theta;
        while (t < a.from.lo()) t += two_pi;
        while (t >= a.from.lo() + two_pi) t -= two_pi;
        if (t > a.from.hi() + margin && t < a.to.lo() - margin) return 1;
        if ((std::fabs(t - a.from.mid()) <= margin + a.from.width()) || (std::fabs(t - a.to.mid()) <= margin + a.to.width()) ||
            std::fabs(t - two_pi - a.to.mid()) <= margin + a.to.width())
            return 0;
    }
    return -1;
}

}  // namespace

TEST_CASE("one-cable families: the arcs are where the other two cables are slack", "[model][slack]") {
    std::mt19937_64 rng(314);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int families = 0, inside = 0, outside = 0;
    for (int robot = 0; robot < 40; ++robot) {
        model::Instance in;
        for (int k = 0; k < 3; ++k) in.robot.base[k] = Vec3(8 * u(rng), 8 * u(rng), 1.5 * u(rng));
        for (int k = 0; k < 3; ++k) in.robot.platform[k] = Vec3(2 * u(rng), 2 * u(rng), 2 * u(rng));
        in.robot.center_of_mass = Vec3(u(rng), u(rng), u(rng));
        in.robot.load = Vec3(0.3 * u(rng), 0.3 * u(rng), 1.0) * (1 + 50 * std::fabs(u(rng)));
        for (int k = 0; k < 3; ++k) in.lengths[k] = 4 + 8 * std::fabs(u(rng));
        const auto found = model::one_taut_families(in);
        for (int i = 0; i < 3; ++i)
            for (const bool hanging : {true, false}) {
                const model::OneTautFamily* f = nullptr;
                for (const auto& g : found)
                    if (g.cable == i && g.hanging == hanging) f = &g;
                if (f) ++families;
                if (f && !f->certified) continue;
                // Orientations about the load line: R = rotation by phi about the load after the
                // least rotation taking u to +-load.
                const Vec3 uu = (in.robot.center_of_mass - in.robot.platform[i]).normalized();
                const Vec3 t = (hanging ? 1.0 : -1.0) * in.robot.load.normalized();
                const Eigen::Matrix3d R0 = Eigen::Quaterniond::FromTwoVectors(uu, t).toRotationMatrix();
                for (int n = 0; n < 3000; ++n) {
                    const double phi = 2 * std::numbers::pi * n / 3000;
                    const Eigen::Matrix3d R = Eigen::AngleAxisd(phi, in.robot.load.normalized()).toRotationMatrix() * R0;
                    const Sample s = sample(in, i, hanging, R);
                    const int w = f ? where(*f, s.theta, 1e-6) : -1;
                    INFO("robot " << robot << " cable " << i + 1 << (hanging ? " hanging" : " inverted") << " theta "
                                  << s.theta << " margin " << s.worst_margin);
                    if (w == 1) {
                        CHECK(s.worst_margin >= -1e-9);
                        ++inside;
                    } else if (w == -1) {
                        CHECK(s.worst_margin < 1e-9);
                        ++outside;
                    }
                }
            }
    }
    CHECK(families > 10);
    CHECK(inside > 1000);
    CHECK(outside > 1000);
}

TEST_CASE("one-cable families: one_taut_pose puts the platform on the family", "[model][slack]") {
    std::mt19937_64 rng(2718);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    model::Instance in;
    for (int k = 0; k < 3; ++k) in.robot.base[k] = Vec3(8 * u(rng), 8 * u(rng), 1.5 * u(rng));
    for (int k = 0; k < 3; ++k) in.robot.platform[k] = Vec3(2 * u(rng), 2 * u(rng), 2 * u(rng));
    in.robot.center_of_mass = Vec3(u(rng), u(rng), u(rng));
    in.robot.load = Vec3(0.2, -0.1, 9.81);
    in.lengths = {20, 20, 20};  // long cables: every family is the whole circle
    for (const auto& f : model::one_taut_families(in)) {
        for (const double theta : {0.0, 1.0, 4.0}) {
            const auto b = model::one_taut_pose(in, f, theta);
            const Vec3 l = in.robot.load.normalized();
            CHECK((b[f.cable] - in.robot.base[f.cable] - in.lengths[f.cable] * l).norm() < 1e-12);
            for (int a = 0; a < 3; ++a)
                for (int c = a + 1; c < 3; ++c)
                    CHECK((b[a] - b[c]).norm() == Approx((in.robot.platform[a] - in.robot.platform[c]).norm()).epsilon(1e-12));
            const Eigen::Matrix3d R = [&] {  // the platform's rotation, G from it
                Eigen::Matrix3d P, B;
                P << in.robot.platform[1] - in.robot.platform[0], in.robot.platform[2] - in.robot.platform[0],
                    (in.robot.platform[1] - in.robot.platform[0]).cross(in.robot.platform[2] - in.robot.platform[0]);
                B << b[1] - b[0], b[2] - b[0], (b[1] - b[0]).cross(b[2] - b[0]);
                return Eigen::Matrix3d(B * P.inverse());
            }();
            const Vec3 g = b[0] + R * (in.robot.center_of_mass - in.robot.platform[0]);
            const Vec3 along = g - b[f.cable];
            CHECK(along.cross(l).norm() < 1e-9);                     // G on the cable's line
            CHECK((along.dot(l) > 0) == f.hanging);                  // beyond b_i when hanging
        }
    }
}

TEST_CASE("one-cable families of Example 2: their arc ends are the two-taut searches' equilibria with a tension 0",
          "[model][slack]") {
    model::ProblemSpec spec;
    auto& r = spec.instance.robot;
    const double s = 4.949747468305833;
    r.base = {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(0, 12, 0)};
    r.platform = {Vec3(0, 0, 0), Vec3(9.899494936611665, 0, 0), Vec3(s, s, 7)};
    r.center_of_mass = Vec3(s, s, 0);
    r.load = Vec3(0, 0, 1);
    spec.instance.lengths = {7.5, 10.0, 9.5};
    spec.tension_max = 2.0;
    // The searches' equilibria with exactly one tension above 0.
    std::vector<model::ReportedSolution> one_tension;
    for (int slack = 0; slack < 3; ++slack) {
        spec.slack_cable = slack;
        const model::DgpProblem p(spec);
        solve::SerialDriver driver(p.system(), {});
        const auto run = driver.run();
        REQUIRE(run.complete());
        for (const auto& sol : p.lift(run.solutions, {}))
            if (auto rep = p.report(sol)) {
                int positive = 0;
                for (int k = 0; k < 3; ++k) positive += rep->point[9 + k] > 1e-9;
                if (positive == 1) one_tension.push_back(*rep);
            }
    }
    const auto families = model::one_taut_families(spec.instance);
    std::vector<std::array<Vec3, 3>> ends;
    for (const auto& f : families) {
        CHECK(f.certified);
        for (const auto& a : f.arcs) {
            if (a.full) continue;
            CHECK(a.from.width() < 1e-12);
            CHECK(a.to.width() < 1e-12);
            ends.push_back(model::one_taut_pose(spec.instance, f, a.from.mid()));
            ends.push_back(model::one_taut_pose(spec.instance, f, a.to.mid()));
        }
    }
    auto same = [](const std::array<Vec3, 3>& b, const model::ReportedSolution& s) {
        double d = 0;
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) d = std::max(d, std::fabs(b[k](c) - s.point[3 * k + c]));
        return d < 1e-6;
    };
    INFO(ends.size() << " arc ends, " << one_tension.size() << " equilibria with one tension");
    CHECK(!ends.empty());
    // Each arc end is found (within the search's domain: the spheres of the lengths) ...
    for (const auto& e : ends) {
        bool found = false;
        for (const auto& s : one_tension) found = found || same(e, s);
        CHECK(found);
    }
    // ... and each equilibrium with one tension is an arc end.
    for (const auto& s : one_tension) {
        bool end = false;
        for (const auto& e : ends) end = end || same(e, s);
        CHECK(end);
    }
}
