// The final check on the user's own numbers (input_frame_check.hpp) and the verified 3x3 solve
// it uses for alpha, beta, gamma.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <random>

#include "cdpr/interval/verified_solve3.hpp"
#include "cdpr/model/input_frame_check.hpp"
#include "paper_examples.hpp"
#include "solve_and_report.hpp"

using namespace cdpr;
using interval::Box;
using interval::Interval;

namespace {

// The reported solutions of a problem (R1, serial).
std::vector<model::ReportedSolution> solve_and_report(const model::ProblemSpec& spec) {
    return test::solve_and_report(spec).solutions;
}

Box box_of(const model::ReportedSolution& s) {
    Box b(12);
    for (int i = 0; i < 12; ++i) b[i] = s.enclosure[i];
    return b;
}

}  // namespace

TEST_CASE("verified_solve3 encloses the solution of random systems and refuses singular ones", "[model][verify]") {
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int solved = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        // x and A exact (dyadic); b = A x enclosed by interval arithmetic: x solves A x = b' for b' in b.
        std::array<double, 3> x;
        interval::Matrix3I A;
        interval::Vector3I b;
        for (double& v : x) v = std::ldexp(std::round(u(rng) * 4096), -10);
        for (int i = 0; i < 3; ++i) {
            b[i] = Interval(0.0);
            for (int j = 0; j < 3; ++j) {
                A[i][j] = Interval(std::ldexp(std::round(u(rng) * 4096), -11));
                b[i] += A[i][j] * Interval(x[j]);
            }
        }
        const auto sol = interval::verified_solve3(A, b);
        if (!sol) continue;
        ++solved;
        for (int i = 0; i < 3; ++i) {
            CHECK((*sol)[i].contains(x[i]));
            CHECK((*sol)[i].width() < 1e-6 * (1.0 + std::fabs(x[i])));
        }
    }
    CHECK(solved > 1900);
    interval::Matrix3I singular;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) singular[i][j] = Interval((i + 1.0) * (j + 1.0));
    CHECK_FALSE(interval::verified_solve3(singular, {Interval(1.0), Interval(2.0), Interval(3.0)}));
}

TEST_CASE("every certified solution of the examples is verified on the input's numbers", "[model][verify]") {
    for (const int which : {1, 2}) {
        const auto found = solve_and_report(test::paper_example(which));
        REQUIRE(found.size() == (which == 1 ? 6u : 5u));
        for (const auto& s : found) {
            CHECK(s.status == solve::SolutionStatus::Certified);
            CHECK(s.verified);
            CHECK(s.width < 1e-9);
        }
    }
}

TEST_CASE("a deliberately perturbed constant makes the final check fail", "[model][verify]") {
    const auto spec = test::paper_example(2);
    const auto found = solve_and_report(spec);
    REQUIRE(found.size() == 5);
    const model::InputFrameCheck same(spec.instance);
    // G' moved by 1e-3, a cable 1e-3 longer, the load tilted by 1e-3: the roots move by far more
    // than the check's inflation (at most 1e-6 relative), so no box around the old ones holds one.
    std::vector<model::Instance> wrong(3, spec.instance);
    wrong[0].robot.center_of_mass.x() += 1e-3;
    wrong[1].lengths[1] += 1e-3;
    wrong[2].robot.load.x() += 1e-3;
    for (const auto& s : found) {
        CHECK(same.verify(box_of(s)));
        for (const auto& w : wrong) CHECK_FALSE(model::InputFrameCheck(w).verify(box_of(s)));
    }
}

TEST_CASE("a robot in a rotated and shifted base frame has the same solutions, all verified", "[model][verify]") {
    const auto plain = solve_and_report(test::paper_example(2));
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 3; ++trial) {
        const Eigen::Matrix3d Q =
            Eigen::AngleAxisd(3.0 * u(rng), model::Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
        const model::Vec3 shift(100 * u(rng), 100 * u(rng), 100 * u(rng));
        auto spec = test::paper_example(2);
        auto& r = spec.instance.robot;
        for (auto& a : r.base) a = Q * a + shift;
        r.load = Q * r.load;
        const auto turned = solve_and_report(spec);
        REQUIRE(turned.size() == plain.size());
        for (std::size_t k = 0; k < plain.size(); ++k) {
            CHECK(turned[k].verified);
            double best = 1e300;  // the distance to the nearest turned solution, mapped back
            for (const auto& t : turned) {
                double d = 0.0;
                for (int i = 0; i < 3; ++i) {
                    const model::Vec3 back =
                        Q.transpose() * (model::Vec3(t.point[3 * i], t.point[3 * i + 1], t.point[3 * i + 2]) - shift);
                    for (int c = 0; c < 3; ++c) d = std::max(d, std::fabs(back(c) - plain[k].point[3 * i + c]));
                }
                for (int i = 9; i < 12; ++i) d = std::max(d, std::fabs(t.point[i] - plain[k].point[i]));
                best = std::min(best, d);
            }
            INFO("trial " << trial << " solution " << k);
            CHECK(best < 1e-9);
        }
    }
}
