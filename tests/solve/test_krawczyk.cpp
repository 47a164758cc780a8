// The Krawczyk certificate: proves one solution where there is one, never where there are two,
// never loses a solution when contracting.
#include <catch2/catch.hpp>

#include <random>

#include "cdpr/interval/fp_state.hpp"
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

namespace {
// f(x) = A (x - p) + (x - p)^2 B componentwise, with the known root p (A row-major 3 x 3).
expr::Tape quadratic_system(const double* p, const double* A, const double* B) {
    expr::Graph g;
    expr::Expr xs[3];
    for (int i = 0; i < 3; ++i) xs[i] = expr::variable(g, i);
    std::vector<expr::Expr> eqs;
    for (int i = 0; i < 3; ++i) {
        expr::Expr e = B[i] * sqr(xs[i] - p[i]);
        for (int j = 0; j < 3; ++j) e = e + A[3 * i + j] * (xs[j] - p[j]);
        eqs.push_back(e);
    }
    return expr::Tape(g, eqs, 3);
}
}  // namespace

TEST_CASE("Newton steps keep every root of random quadratic systems", "[solve]") {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int kept = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        double p[3], A[9], B[3];
        for (double& v : p) v = u(rng);
        for (double& v : A) v = u(rng);
        for (double& v : B) v = u(rng);
        const expr::Tape t = quadratic_system(p, A, B);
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

namespace {
// K(X) = m - f(m)/s + (1 - S/s)(X - m) in one dimension with the tape's slope S = S(X, m),
// s = mid(S) and m = mid(X): the image the contracting step computes.
Interval slope_krawczyk_1d(const expr::Tape& t, const Interval& X, expr::Workspace& w) {
    Box b(1);
    b[0] = X;
    const double m = X.mid();
    Interval fm, S;
    REQUIRE(t.slopes(b, &m, &fm, &S, w));
    const Interval C = Interval(1.0) / Interval(S.mid());
    return Interval(m) - C * fm + (Interval(1.0) - C * S) * (X - Interval(m));
}
}  // namespace

TEST_CASE("a slope image inside the box does not certify it: the derivative test does", "[solve]") {
    // A slope S(X, m) encloses (f(x) - f(m)) / (x - m) only for pairs with the centre m, so it can
    // be far from 0 where the derivative over X vanishes, and K(X) from slopes can land inside X
    // while X holds several zeros. (It cannot with exactly two simple zeros: K(X) inside X gives
    // f degree +-1 on X, so the zeros' indices sum to +-1; it takes three zeros, or a double one.)
    // Written as p + x((x + h)^2 + c0) the slope over X = [-R, R] (m = 0) is sqr(X + h) + c0, which
    // is never below c0 > 0, and K(X) is inside X when p < c0 R.
    struct Case {
        const char* name;
        double h, c0, p, R;
        std::vector<double> roots;
        bool lift;  // add y = x as a second equation (a 2-D system with the same zeros)
    };
    const std::vector<Case> cases = {
        {"(x + 1)^2 (x + 1.5): a double and a simple zero", 1.75, 0.9375, 1.5, 3.0, {-1.0, -1.5}, false},
        {"(x + 0.75)(x + 1)(x + 1.25): three simple zeros", 1.5, 0.6875, 0.9375, 4.0, {-0.75, -1.0, -1.25}, false},
        {"(x + 1)^2 (x + 1.5) and y = x in 2-D", 1.75, 0.9375, 1.5, 3.0, {-1.0, -1.5}, true},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        expr::Graph g;
        const auto x = expr::variable(g, 0), y = expr::variable(g, 1);
        std::vector<expr::Expr> eqs = {x * (sqr(x + c.h) + c.c0) + c.p};
        if (c.lift) eqs.push_back(y - x);
        const int n = c.lift ? 2 : 1;
        const expr::Tape t(g, eqs, n);
        expr::Workspace w;
        t.prepare(w);
        for (const double r : c.roots) {  // the zeros are exact in double
            double point[2] = {r, r};
            REQUIRE(t.eval(0, point, w) == 0.0);
        }
        const Interval X(-c.R, c.R);
        // The premise: the slope image lies inside X (the step's `inside`), with room to spare.
        if (!c.lift) {
            const Interval K = slope_krawczyk_1d(t, X, w);
            CHECK(X.interior_contains(K));
            CHECK(Interval(X.lo() + 0.05, X.hi() - 0.05).interior_contains(K));
        }
        for (const bool hs : {true, false}) {
            INFO("Hansen-Sengupta " << hs);
            solve::Krawczyk k(t, hs);
            Box b(n);
            for (int i = 0; i < n; ++i) b[i] = X;
            CHECK_FALSE(k.proves_unique(b, w));  // the derivative 2(X + h) X + (X + h)^2 + c0 holds 0
            for (int it = 0; it < 6; ++it) {
                INFO("step " << it);
                const auto o = k.step(b, w);
                CHECK(o != solve::Krawczyk::Outcome::Unique);
                REQUIRE(o != solve::Krawczyk::Outcome::NoSolution);
                for (const double r : c.roots) {
                    const double point[2] = {r, r};
                    REQUIRE(b.contains(point));
                }
            }
        }
    }
}

TEST_CASE("Newton steps keep every root of systems scaled into the underflow range (flush-to-zero)", "[solve][ftz]") {
    // As the search runs: FTZ on. Equations of size 2^-1000 .. 2^-1020 make the products and the
    // partial sums of Krawczyk's dot products flush to 0; the slack terms must cover them.
    const interval::ScopedFpState fp;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int kept = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        // Even trials: equations scaled by 2^-1000 .. 2^-1020; odd ones: the unknowns (root and box).
        const double scale = std::ldexp(1.0, -1000 - trial % 21);
        const bool small_unknowns = trial % 2 == 1;
        double p[3], A[9], B[3];
        for (double& v : p) v = small_unknowns ? scale * u(rng) : u(rng);
        for (double& v : A) v = small_unknowns ? u(rng) : scale * u(rng);
        for (double& v : B) v = small_unknowns ? u(rng) / scale : scale * u(rng);
        const expr::Tape t = quadratic_system(p, A, B);
        expr::Workspace w;
        t.prepare(w);
        solve::Krawczyk k(t);
        Box b(3);
        // boxes from 1 down to 2^-39 around p (times the scale for small unknowns)
        const double rad = std::ldexp(small_unknowns ? scale : 1.0, -(trial % 40));
        for (int i = 0; i < 3; ++i) b[i] = {p[i] - rad * std::fabs(u(rng)), p[i] + rad * std::fabs(u(rng))};
        for (int it = 0; it < 4; ++it) {
            const auto o = k.step(b, w);
            INFO("trial " << trial << " step " << it);
            REQUIRE(o != solve::Krawczyk::Outcome::NoSolution);
            REQUIRE(b.contains(p));
            if (o == solve::Krawczyk::Outcome::Unique) {
                ++kept;
                break;
            }
        }
    }
    CHECK(kept > 100);
}
