// R2's pose filter with the force rows runs its equilibrium step (HC4 of (10a)-(10f)) only on boxes
// where det A of the force rows may vanish: elsewhere R2's cleared equations are the equilibrium
// equations. The step may only be skipped where det A keeps one sign over the whole box, and
// skipping it never narrows more than running it.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <limits>
#include <random>

#include "cdpr/model/pose_filter.hpp"
#include "known_equilibrium.hpp"
#include "paper_examples.hpp"

using namespace cdpr;
using interval::Box;
using interval::Interval;

namespace {

double det_a(const model::CanonicalRobot& r, const double* pose) {
    Eigen::Matrix3d A;
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) A(k, i) = pose[3 * i + k] - r.a[i](k);
    return A.determinant();
}

bool same(const Box& a, const Box& b) {
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].lo() != b[i].lo() || a[i].hi() != b[i].hi()) return false;
    return true;
}

// The result of a filter on a box: its verdict and, when kept, the box.
struct Filtered {
    solve::FilterResult result;
    Box box;
    bool operator==(const Filtered& o) const { return result == o.result && (result != solve::FilterResult::Kept || same(box, o.box)); }
};

Filtered run(const model::PoseBoxFilter& filter, Box box) {
    const solve::FilterResult r = filter(box);
    return {r, box};
}

}  // namespace

TEST_CASE("R2's pose filter skips the equilibrium step only where det A keeps its sign", "[model][pose_filter][property]") {
    std::mt19937_64 rng(20261224);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double inf = std::numeric_limits<double>::infinity();
    int robots = 0, skipped = 0, ran = 0;
    for (int attempts = 0; robots < 10; ++attempts) {
        REQUIRE(attempts < 1000);
        const auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        ++robots;
        const model::DgpProblem p(known->spec);
        const model::CanonicalRobot& r = p.canonical();
        const auto y = test::to_canonical(p, known->pose);
        const std::array<Interval, 3> range{Interval(0.0, inf), Interval(0.0, inf), Interval(0.0, inf)};
        const model::PoseBoxFilter gated(r, range, model::PoseFilter::Equilibrium, true);
        const model::PoseBoxFilter always(r, range, model::PoseFilter::Equilibrium, false);
        const model::PoseBoxFilter never(r, range, model::PoseFilter::Tensions);
        for (int k = 0; k < 2000; ++k) {
            // Boxes of 1e-3 .. 3 m around a point near the known pose.
            const double w = std::pow(10.0, -3.0 + 3.5 * u(rng));
            Box box(9);
            for (int i = 0; i < 9; ++i) {
                const double c = y[i] + w * (u(rng) - 0.5);
                box[i] = Interval(c - w * u(rng), c + w * u(rng));
            }
            const Filtered g = run(gated, box), a = run(always, box), t = run(never, box);
            if (a == t) continue;  // the step changes nothing here: nothing to tell
            if (g == a) {
                ++ran;
                continue;
            }
            // Otherwise the step was skipped: the gated filter's result is step 1's alone...
            ++skipped;
            REQUIRE(g == t);
            // ... and only where det A has one sign: at corners and random points of the box it
            // was skipped on (step 1's output, which may be narrower than the input).
            int sign = 0;
            bool changes = false;
            for (int s = 0; s < 64 && !changes; ++s) {
                double pt[9];
                for (int i = 0; i < 9; ++i)
                    pt[i] = s < 32 ? ((s >> (i % 5)) & 1 ? g.box[i].hi() : g.box[i].lo()) : g.box[i].lo() + u(rng) * g.box[i].width();
                const double d = det_a(r, pt);
                const int sd = d > 0 ? 1 : d < 0 ? -1 : 0;
                if (sign == 0) sign = sd;
                changes = sd != 0 && sd != sign;
            }
            CHECK_FALSE(changes);
        }
    }
    // Both cases occur where the step matters: skipped (it would have narrowed or emptied the
    // box) and run.
    INFO("skipped " << skipped << ", ran " << ran);
    CHECK(skipped > 50);
    CHECK(ran > 50);
}

TEST_CASE("R2's pose filter runs the equilibrium step on a box around a singular pose", "[model][pose_filter]") {
    const model::DgpProblem p(test::paper_example(1));
    const model::CanonicalRobot& r = p.canonical();
    // Every cable straight down: A has rank 1, det A = 0 in the box.
    Box box(9);
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
            const double c = r.a[i](k) + (k == 2 ? r.rho[i] : 0.0);
            box[3 * i + k] = Interval(c - 0.05, c + 0.05);
        }
    const std::array<Interval, 3> range{Interval(0.0, 2.0), Interval(0.0, 2.0), Interval(0.0, 2.0)};
    const Filtered g = run(model::PoseBoxFilter(r, range, model::PoseFilter::Equilibrium, true), box);
    const Filtered a = run(model::PoseBoxFilter(r, range, model::PoseFilter::Equilibrium, false), box);
    const Filtered t = run(model::PoseBoxFilter(r, range, model::PoseFilter::Tensions), box);
    CHECK_FALSE(a == t);  // the step matters on this box
    CHECK(g == a);
}
