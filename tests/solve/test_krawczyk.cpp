// The Krawczyk certificate: proves one solution where there is one, never where there are two,
// never loses a solution when contracting.
#include <catch2/catch.hpp>

#include <random>

#include "cdpr/solve/krawczyk.hpp"

using namespace cdpr;
using interval::Box;
using interval::Interval;

TEST_CASE("Krawczyk proves a regular root unique and never certifies a box with two", "[solve]") {
    expr::Graph g;
    const auto x = expr::variable(g, 0), y = expr::variable(g, 1);
    // Roots of x^2 = 2, y = x: (±sqrt 2, ±sqrt 2).
    const expr::Tape t(g, {sqr(x) - 2.0, y - x}, 2);
    expr::Workspace w;
    t.prepare(w);
    solve::Krawczyk k(t);
    const double r = std::sqrt(2.0);
    Box near(2);
    near[0] = {r - 0.1, r + 0.1};
    near[1] = {r - 0.1, r + 0.1};
    CHECK(k.proves_unique(near, w));
    Box both(2);
    both[0] = {-2.0, 2.0};
    both[1] = {-2.0, 2.0};
    CHECK_FALSE(k.proves_unique(both, w));
    Box none(2);
    none[0] = {0.0, 1.0};
    none[1] = {0.0, 1.0};
    CHECK_FALSE(k.proves_unique(none, w));
    CHECK(k.step(none, w) == solve::Krawczyk::Outcome::NoSolution);
}

TEST_CASE("Newton steps keep every root of random quadratic systems", "[solve]") {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int kept = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        // A known root p of f(x) = A (x - p) + (x - p)^2 B componentwise.
        double p[3], A[9], B[3];
        for (double& v : p) v = u(rng);
        for (double& v : A) v = u(rng);
        for (double& v : B) v = u(rng);
        expr::Graph g;
        expr::Expr xs[3];
        for (int i = 0; i < 3; ++i) xs[i] = expr::variable(g, i);
        std::vector<expr::Expr> eqs;
        for (int i = 0; i < 3; ++i) {
            expr::Expr e = B[i] * sqr(xs[i] - p[i]);
            for (int j = 0; j < 3; ++j) e = e + A[3 * i + j] * (xs[j] - p[j]);
            eqs.push_back(e);
        }
        const expr::Tape t(g, eqs, 3);
        expr::Workspace w;
        t.prepare(w);
        solve::Krawczyk k(t);
        Box b(3);
        const double rad = 0.05 + 0.5 * std::fabs(u(rng));
        for (int i = 0; i < 3; ++i) b[i] = {p[i] - rad * std::fabs(u(rng)), p[i] + rad * std::fabs(u(rng))};
        for (int it = 0; it < 4; ++it) {
            const auto o = k.step(b, w);
            REQUIRE(o != solve::Krawczyk::Outcome::NoSolution);
            REQUIRE(b.contains(p));
            if (o == solve::Krawczyk::Outcome::Unique) {
                ++kept;
                break;
            }
        }
    }
    CHECK(kept > 100);  // the certificate does fire on many of them
}
