// The second-order path of Krawczyk (quadratic_terms.hpp): the terms found on a tape are its exact
// expansion, only polynomials of degree <= 2 get them, and Newton steps with them keep every root
// of random quadratic systems built like R1 (sums of squares, bilinear terms, interval constants).
#include <catch2/catch.hpp>

#include <random>

#include "cdpr/interval/fp_state.hpp"
#include "cdpr/solve/krawczyk.hpp"
#include "cdpr/solve/quadratic_terms.hpp"

using namespace cdpr;
using interval::Box;
using interval::Interval;

namespace {
// n equations with the root p: even e a "length" sum_j (x_j - a_j)^2 - |p - a|^2 over some
// variables (one-sided squares, as R1's (5) and (6)); odd e random bilinear and square terms in
// (x - p) plus a linear part, with some coefficients thick intervals that hold the exact ones.
struct RandomQuadratic {
    expr::Graph g;
    std::vector<expr::Expr> eqs;
    std::vector<double> p;
    bool has_thick = false;  // a constant wider than a point
};

// With `pick`, each thick constant is replaced by one point of it, c + s r with s drawn from
// pick in [-0.9, 0.9] (the same rng state then gives the same system otherwise): a system whose
// exact values the thick one's enclosures must hold.
RandomQuadratic random_quadratic(int n, std::mt19937& rng, bool thick_constants = true, std::mt19937* pick = nullptr) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    RandomQuadratic s;
    for (int i = 0; i < n; ++i) s.p.push_back(2.0 * u(rng));
    std::vector<expr::Expr> x;
    for (int i = 0; i < n; ++i) x.push_back(expr::variable(s.g, i));
    auto thick = [&](double c) {  // an enclosure of c, sometimes a wide one
        const double r = thick_constants && u(rng) > 0.5 ? 1e-3 * std::fabs(c) : 0.0;
        s.has_thick = s.has_thick || r > 0.0;
        if (pick) return expr::constant(s.g, c + 0.9 * u(*pick) * r);
        return expr::constant(s.g, Interval(c - r, c + r));
    };
    for (int e = 0; e < n; ++e) {
        expr::Expr f = expr::constant(s.g, 0.0);
        if (e % 2 == 0) {
            double rho2 = 0.0;
            for (int j = 0; j < n; ++j) {
                if (j != e && u(rng) < 0.0) continue;
                const double a = 3.0 * u(rng);
                f = f + sqr(x[j] - a);
                rho2 += (s.p[j] - a) * (s.p[j] - a);
            }
            f = f - rho2;  // rho2 rounded: p is a root only up to rounding, so the test checks f(p) below
        } else {
            for (int j = 0; j < n; ++j) {
                f = f + thick(u(rng)) * (x[j] - s.p[j]);
                for (int l = j; l < n; ++l)
                    if (u(rng) > 0.6) f = f + thick(u(rng)) * ((x[j] - s.p[j]) * (x[l] - s.p[l]));
            }
        }
        s.eqs.push_back(f);
    }
    return s;
}
// QuadraticTerms::at with J as intervals [mid - rad, mid + rad] (outward), exactly [0, 0]
// where mid and rad are.
bool at(const solve::QuadraticTerms& q, const double* m, Interval* f, Interval* J) {
    std::vector<double> mid(q.n * q.n), rad(q.n * q.n);
    if (!q.at(m, f, mid.data(), rad.data())) return false;
    for (int k = 0; k < q.n * q.n; ++k)
        J[k] = mid[k] == 0.0 && rad[k] == 0.0 ? Interval(0.0)
                                              : Interval(interval::down(mid[k] - rad[k]), interval::up(mid[k] + rad[k]));
    return true;
}
}  // namespace

TEST_CASE("the quadratic terms of a tape are its exact expansion about any centre", "[solve]") {
    const interval::ScopedFpState fp;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int trial = 0; trial < 50; ++trial) {
        const int n = 2 + trial % 11;
        const bool thick = trial % 2 == 1;
        RandomQuadratic s = random_quadratic(n, rng, thick);
        const expr::Tape t(s.g, s.eqs, n);
        const auto q = solve::QuadraticTerms::of(t);
        REQUIRE(q);
        expr::Workspace w;
        t.prepare(w);
        for (int k = 0; k < 20; ++k) {
            Box m(n), x(n);
            std::vector<double> d(n);
            for (int i = 0; i < n; ++i) {
                m[i] = Interval(u(rng));
                x[i] = Interval(u(rng));
                d[i] = x[i].lo() - m[i].lo();
            }
            std::vector<Interval> fm(n), J(n * n), fx(n);
            REQUIRE(t.jacobian(m, fm.data(), J.data(), w, n));
            t.eval(x, fx.data(), w, n);
            // f(x) ∈ f(m) + J(m) d + sum c_ejl d_j d_l, in interval arithmetic
            std::vector<Interval> expansion = fm;
            for (int e = 0; e < n; ++e)
                for (int j = 0; j < n; ++j) expansion[e] += J[e * n + j] * Interval(d[j]);
            for (const auto& term : q->terms) {
                CHECK(term.lo <= term.hi);
                CHECK(term.mid - term.rad <= term.lo);
                CHECK(term.hi <= term.mid + term.rad);
                expansion[term.e] += Interval(term.lo, term.hi) * (Interval(d[term.j]) * Interval(d[term.l]));
            }
            for (int e = 0; e < n; ++e) {
                INFO("trial " << trial << " equation " << e);
                CHECK(!interval::intersect(expansion[e], fx[e]).is_empty());  // both hold the exact f(x)
                if (!thick) CHECK(expansion[e].width() < 1e-9 * (1.0 + expansion[e].mag()));
            }
        }
    }
}

TEST_CASE("f and J at a point from the coefficients hold the tape's exact values", "[solve]") {
    const interval::ScopedFpState fp;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int trial = 0; trial < 60; ++trial) {
        const int n = 2 + trial % 11;
        const bool thick = trial % 2 == 1;
        std::mt19937 same = rng, pick(100 + trial);
        RandomQuadratic s = random_quadratic(n, rng, thick);
        RandomQuadratic picked = random_quadratic(n, same, thick, &pick);  // one system in s's constants
        const expr::Tape t(s.g, s.eqs, n), tp(picked.g, picked.eqs, n);
        const auto q = solve::QuadraticTerms::of(t);
        REQUIRE(q);
        CHECK(q->thin == !s.has_thick);
        expr::Workspace w;
        tp.prepare(w);
        for (int k = 0; k < 20; ++k) {
            std::vector<double> m(n);
            Box mb(n);
            for (int i = 0; i < n; ++i) {
                // Some coordinates at 0, and some tiny, where products flush to zero.
                m[i] = k % 5 == 0 && i % 3 == 0 ? 0.0 : k % 7 == 0 ? 1e-160 * u(rng) : u(rng);
                mb[i] = Interval(m[i]);
            }
            std::vector<Interval> f(n), J(n * n), fp_(n), Jp(n * n);
            REQUIRE(at(*q, m.data(), f.data(), J.data()));
            REQUIRE(tp.jacobian(mb, fp_.data(), Jp.data(), w, n));
            for (int e = 0; e < n; ++e) {
                INFO("trial " << trial << " point " << k << " equation " << e);
                // Both hold the picked system's exact f(m) and J(m); with thin constants the
                // enclosures are tight (the terms are O(1-100) here: 1e-11 is ~10^4 of their ulps).
                CHECK(!interval::intersect(f[e], fp_[e]).is_empty());
                if (q->thin) CHECK(f[e].width() < 1e-11);
                for (int j = 0; j < n; ++j) {
                    CHECK(!interval::intersect(J[e * n + j], Jp[e * n + j]).is_empty());
                    if (!q->thin) continue;
                    CHECK(J[e * n + j].width() < 1e-11);
                    // Exactly 0 where the tape's derivative is: no term reaches that entry.
                    if (Jp[e * n + j].lo() == 0.0 && Jp[e * n + j].hi() == 0.0)
                        CHECK((J[e * n + j].lo() == 0.0 && J[e * n + j].hi() == 0.0));
                }
            }
        }
    }
}

TEST_CASE("f at a point from the coefficients holds a product that flushes to zero", "[solve][ftz]") {
    const interval::ScopedFpState fp;  // flush-to-zero on
    expr::Graph g;
    const auto x = expr::variable(g, 0), y = expr::variable(g, 1);
    // 1e300 x y at x = y = 1e-160: x y = 1e-320 flushes to 0, the exact value is 1e-20. (Written
    // (1e300 x) y, so that the tape's own enclosure of f(0) stays about 2^-1022 wide.)
    const auto q = solve::QuadraticTerms::of(expr::Tape(g, {(1e300 * x) * y, y - 1.0}, 2));
    REQUIRE(q);
    const double m[2] = {1e-160, 1e-160};
    Interval f[2], J[4];
    REQUIRE(at(*q, m, f, J));
    CHECK(f[0].lo() <= 0.99e-20);
    CHECK(f[0].hi() >= 1.01e-20);
    CHECK(f[0].hi() < 1e-6);  // and no more than the flushed products' bound
    CHECK(J[0].contains(1e140));
    // A square's derivative 2 c x at a subnormal x: 2 x flushes to 0, the exact J is 2e-10.
    const auto sq = solve::QuadraticTerms::of(expr::Tape(g, {(1e300 * x) * x, y - 1.0}, 2));
    REQUIRE(sq);
    const double s[2] = {1e-310, 1.0};
    REQUIRE(at(*sq, s, f, J));
    CHECK(J[0].lo() <= 1.99e-10);
    CHECK(J[0].hi() >= 2.01e-10);
}

TEST_CASE("f and J at a point from the coefficients hold the exact values where their terms cancel", "[solve]") {
    const interval::ScopedFpState fp;
    // (x - a)^2 - L^2 near its root a + L: the expansion about 0, a^2 - L^2 - 2 a x + x^2, adds
    // terms of 1e6 to a value near 0. The exact values, in long double (x - a is exact: Sterbenz),
    // must lie in the enclosures.
    expr::Graph g;
    const auto x = expr::variable(g, 0), y = expr::variable(g, 1);
    const double a = 1000.1, L = 0.5;
    const auto q = solve::QuadraticTerms::of(expr::Tape(g, {sqr(x - a) - L * L, y - 1.0}, 2));
    REQUIRE(q);
    CHECK(q->thin);
    for (const double delta : {0.0, 1e-13, -3e-9, 2e-6, 0.01, -0.7}) {
        const double m[2] = {a + L + delta, 0.3};
        Interval f[2], J[4];
        REQUIRE(at(*q, m, f, J));
        const long double d = static_cast<long double>(m[0]) - a;
        const long double exact_f = d * d - static_cast<long double>(L) * L, exact_J = 2 * d;
        INFO("delta " << delta);
        CHECK(static_cast<long double>(f[0].lo()) <= exact_f);
        CHECK(exact_f <= static_cast<long double>(f[0].hi()));
        CHECK(static_cast<long double>(J[0].lo()) <= exact_J);
        CHECK(exact_J <= static_cast<long double>(J[0].hi()));
        CHECK(f[0].width() < 1e-7);  // a few 2^-52 of the terms (4e6 in all) times their count
        CHECK(f[1].contains(m[1] - 1.0));
        CHECK((J[1].lo() == 0.0 && J[1].hi() == 0.0));  // f_0 does not depend on y
    }
}

TEST_CASE("only polynomials of degree at most 2 get quadratic terms, with their structure", "[solve]") {
    expr::Graph g;
    const auto x = expr::variable(g, 0), y = expr::variable(g, 1);
    const auto q = solve::QuadraticTerms::of(expr::Tape(g, {x * y - 1.0, sqr(x) + y / 4.0}, 2));
    REQUIRE(q);
    // x y in f_0 (coefficient 1 of d_x d_y), x^2 in f_1 (coefficient 1 of d_x^2): nothing else.
    REQUIRE(q->terms.size() == 2);
    CHECK(q->pairs == std::vector<std::pair<int, int>>{{0, 0}, {0, 1}});
    CHECK((q->terms[0].e == 1 && q->terms[0].lo <= 1.0 && 1.0 <= q->terms[0].hi));
    CHECK((q->terms[1].e == 0 && q->terms[1].lo <= 1.0 && 1.0 <= q->terms[1].hi));
    CHECK_FALSE(solve::QuadraticTerms::of(expr::Tape(g, {x * y * x, y - 1.0}, 2)));           // cubic
    CHECK_FALSE(solve::QuadraticTerms::of(expr::Tape(g, {x / y, y - 1.0}, 2)));               // rational
    CHECK_FALSE(solve::QuadraticTerms::of(expr::Tape(g, {sqrt(x) - 1.0, y - 1.0}, 2)));       // root
    CHECK(solve::QuadraticTerms::of(expr::Tape(g, {x / 3.0 - sqrt(expr::constant(g, 2.0)), y}, 2)));  // constants
    CHECK(solve::QuadraticTerms::of(expr::Tape(g, {x - 1.0, y - 1.0, x * y * y}, 2)));  // only the square part counts
}

TEST_CASE("second-order Newton steps keep every root of random R1-like quadratic systems", "[solve]") {
    const interval::ScopedFpState fp;  // as the search runs
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int unique = 0, excluded = 0, trials = 0;
    for (int trial = 0; trial < 600; ++trial) {
        const int n = 2 + trial % 11;
        RandomQuadratic s = random_quadratic(n, rng);
        const expr::Tape t(s.g, s.eqs, n);
        expr::Workspace w;
        t.prepare(w);
        // p is a root of the exact system up to the rounding of the constants: check that every
        // equation's enclosure at p holds 0, or skip the system.
        Box pb(n);
        for (int i = 0; i < n; ++i) pb[i] = Interval(s.p[i]);
        std::vector<Interval> fp_(n);
        t.eval(pb, fp_.data(), w, n);
        bool root = true;
        for (const Interval& v : fp_) root = root && v.contains_zero();
        if (!root) continue;
        ++trials;
        solve::Krawczyk k(t, trial % 2 == 0);
        // boxes around p, some tight (the certificate), some wide (the exclusion and contraction)
        const double rad = std::ldexp(1.0, -static_cast<int>(trial % 12));
        Box b(n);
        for (int i = 0; i < n; ++i) b[i] = {s.p[i] - rad * u(rng), s.p[i] + rad * u(rng)};
        for (int it = 0; it < 5; ++it) {
            INFO("trial " << trial << " n " << n << " step " << it);
            const auto o = k.step(b, w);
            REQUIRE(o != solve::Krawczyk::Outcome::NoSolution);
            REQUIRE(b.contains(s.p.data()));
            if (o == solve::Krawczyk::Outcome::Unique) {
                ++unique;
                break;
            }
        }
        // a box beside p (shifted by 3 widths in one variable) is often excluded outright
        Box away(n);
        for (int i = 0; i < n; ++i) away[i] = {s.p[i] - rad, s.p[i] + rad};
        away[0] = {s.p[0] + 5 * rad, s.p[0] + 7 * rad};
        excluded += k.step(away, w) == solve::Krawczyk::Outcome::NoSolution;
    }
    CHECK(trials > 400);
    CHECK(unique > trials / 4);     // the certificate fires
    CHECK(excluded > trials / 10);  // and the exclusion
}

TEST_CASE("second-order steps never certify a box holding two roots of a quadratic system", "[solve]") {
    // f_e(x) = (u_e . (x - p)) (v_e . (x - q)): every equation vanishes at p and at q, so no box
    // holding both may be proved to hold one zero (a certificate from J(m) alone, or from slopes,
    // would be: mutations of the Hessian term's factor in J(X)).
    const interval::ScopedFpState fp;
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 3000; ++trial) {
        const int n = 2 + trial % 4;
        std::vector<double> p(n), q(n);
        for (int i = 0; i < n; ++i) {
            p[i] = u(rng);
            q[i] = p[i] + std::ldexp(u(rng), -static_cast<int>(trial % 8));  // from far apart to close
        }
        expr::Graph g;
        std::vector<expr::Expr> x, eqs;
        for (int i = 0; i < n; ++i) x.push_back(expr::variable(g, i));
        for (int e = 0; e < n; ++e) {
            expr::Expr a = expr::constant(g, 0.0), b = expr::constant(g, 0.0);
            for (int j = 0; j < n; ++j) {
                a = a + u(rng) * (x[j] - p[j]);
                b = b + u(rng) * (x[j] - q[j]);
            }
            eqs.push_back(a * b);
        }
        const expr::Tape t(g, eqs, n);
        REQUIRE(solve::QuadraticTerms::of(t));
        expr::Workspace w;
        t.prepare(w);
        solve::Krawczyk k(t, trial % 2 == 0);
        Box b(n);
        for (int i = 0; i < n; ++i) {
            const double lo = std::min(p[i], q[i]), hi = std::max(p[i], q[i]), margin = (hi - lo + 1e-3) * std::fabs(u(rng));
            b[i] = {lo - margin, hi + margin * std::fabs(u(rng))};
        }
        INFO("trial " << trial << " n " << n);
        CHECK_FALSE(k.proves_unique(b, w));
        for (int it = 0; it < 4; ++it) {
            const auto o = k.step(b, w);
            REQUIRE(o != solve::Krawczyk::Outcome::NoSolution);
            CHECK(o != solve::Krawczyk::Outcome::Unique);
            REQUIRE(b.contains(p.data()));
            REQUIRE(b.contains(q.data()));
        }
    }
}

TEST_CASE("second-order steps keep a root where the radii's products underflow (flush-to-zero)", "[solve][ftz]") {
    // f(x) = k - (c x) x near x = 1e-150 with a box of radius 1e-156: r^2 flushes to 0 while the
    // preconditioned coefficient is about 1 / (2 m) ~ 5e149 (found by the review of this code).
    const interval::ScopedFpState fp;
    const double m = 1e-150, r = 1e-156, c = 1e6;
    for (const double at : {0.5, -0.3, 0.9}) {
        const double x0 = m + at * r, k = c * x0 * x0;
        expr::Graph g;
        const auto x = expr::variable(g, 0);
        const expr::Tape t(g, {expr::constant(g, k) - (c * x) * x}, 1);
        REQUIRE(solve::QuadraticTerms::of(t));
        expr::Workspace w;
        t.prepare(w);
        auto f = [&](double v) {
            Box pb(1);
            pb[0] = Interval(v);
            Interval fv;
            t.eval(pb, &fv, w, 1);
            return fv;
        };
        REQUIRE(f(m - r).lo() > 0.0);  // a sign change over the box: a root inside
        REQUIRE(f(m + r).hi() < 0.0);
        for (const bool hs : {false, true}) {
            INFO("x0 at " << at << ", Hansen-Sengupta " << hs);
            solve::Krawczyk kr(t, hs);
            Box b(1);
            b[0] = {m - r, m + r};
            for (int it = 0; it < 5; ++it) {
                const auto o = kr.step(b, w);
                REQUIRE(o != solve::Krawczyk::Outcome::NoSolution);
                // the root stays inside: f cannot be proved of one sign at both ends
                REQUIRE(f(b[0].lo()).hi() >= 0.0);
                REQUIRE(f(b[0].hi()).lo() <= 0.0);
                if (o == solve::Krawczyk::Outcome::Unique) break;
            }
        }
    }
}
