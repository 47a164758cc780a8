// Interval slopes (slope.hpp) on the tape: the known slopes of simple terms, and on random boxes,
// centres and points the slope form f(c) + S(X, c)(x - c) encloses f(x) for every operation.
#include <catch2/catch.hpp>

#include <random>

#include "cdpr/expr/tape.hpp"
#include "mixed_system.hpp"

using namespace cdpr::expr;
using cdpr::interval::Box;
using cdpr::interval::Interval;

TEST_CASE("slopes of squares and products are the exact divided differences", "[expr][slope]") {
    Graph g;
    const Expr x = variable(g, 0), y = variable(g, 1);
    Tape t(g, {sqr(x) - 4.0, x * y}, 2);
    Workspace w;
    t.prepare(w);
    Box b(2);
    b[0] = {1.0, 3.0};
    b[1] = {-1.0, 2.0};
    const double c[2] = {2.0, 0.5};
    Interval f[2], S[4];
    REQUIRE(t.slopes(b, c, f, S, w));
    CHECK(f[0].contains(0.0));
    CHECK(f[1].contains(1.0));
    // x² - c² = (x + c)(x - c): X + c = [3, 5], half as wide as the derivative 2X = [2, 6].
    CHECK(S[0].lo() == Approx(3.0));
    CHECK(S[0].hi() == Approx(5.0));
    CHECK(S[1].contains(0.0));
    CHECK(S[1].width() == 0.0);
    // x y - cx cy = (x - cx) y + cx (y - cy): Y in x's column and the point cx in y's.
    CHECK(S[2].lo() == Approx(-1.0));
    CHECK(S[2].hi() == Approx(2.0));
    CHECK(S[3].lo() == Approx(2.0));
    CHECK(S[3].hi() == Approx(2.0));
    // Derivatives over the box are wider, column by column.
    Interval F[2], J[4];
    REQUIRE(t.jacobian(b, F, J, w));
    for (int k = 0; k < 4; ++k) CHECK(S[k].width() <= J[k].width());
}

TEST_CASE("the slope form encloses f at random points of random boxes", "[expr][slope]") {
    Graph g;
    std::vector<Expr> eqs = cdpr::test::mixed_system(g);
    const Expr x0 = variable(g, 0), x1 = variable(g, 1), x2 = variable(g, 2), x3 = variable(g, 3);
    eqs.push_back(sqrt(x0 + 3.0) * (x2 - x1) / (x3 - 5.0));  // a root of a sum, a quotient of products
    Tape t(g, eqs, 4);
    Workspace w;
    t.prepare(w);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0), unit(0.0, 1.0), width(1e-6, 1.5);
    int checked = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        Box b(4);
        double c[4], x[4];
        for (int i = 0; i < 4; ++i) {
            const double lo = u(rng);
            b[i] = {lo, lo + width(rng)};
            c[i] = b[i].lo() + unit(rng) * b[i].width();  // any centre in the box, not only the midpoint
            x[i] = trial % 7 == 0 ? (unit(rng) < 0.5 ? b[i].lo() : b[i].hi()) : b[i].lo() + unit(rng) * b[i].width();
        }
        Interval fc[5], S[20];
        if (!t.slopes(b, c, fc, S, w)) continue;
        Box point(4);
        for (int i = 0; i < 4; ++i) point[i] = Interval(x[i]);
        for (int e = 0; e < 5; ++e) {
            const Interval fx = t.eval(e, point, w);  // an enclosure of f(x) with its rounding
            if (fx.is_empty()) continue;                 // f is not defined at x (sqrt of a negative)
            Interval form = fc[e];
            for (int j = 0; j < 4; ++j) form += S[e * 4 + j] * (Interval(x[j]) - Interval(c[j]));
            INFO("trial " << trial << " equation " << e);
            CHECK(!intersect(form, fx).is_empty());
            ++checked;
        }
    }
    CHECK(checked > 50000);
}
