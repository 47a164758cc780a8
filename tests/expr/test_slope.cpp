// Interval slopes (slope.hpp) on the tape: the known slopes of simple terms, and on random boxes,
// centres and points the slope form f(c) + S(X, c)(x - c) encloses f(x) for every operation, both
// against an interval enclosure of f(x) and against its exact value in rational arithmetic.
#include <catch2/catch.hpp>

#include <boost/multiprecision/cpp_int.hpp>

#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>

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

namespace {
using Rational = boost::multiprecision::cpp_rational;  // doubles are dyadic: converted exactly

// The exact value of a node of the graph at a rational point, by walking the graph itself (not the
// tape under test). Empty where f is undefined (a division by 0); sqrt has no rational value, so
// an equation that holds one is split by the caller into P + s sqrt(Q) with P and Q rational.
std::optional<Rational> exact_value(const Graph& g, int node, const std::vector<Rational>& x) {
    const Node& n = g.node(node);
    auto child = [&](int c) { return exact_value(g, c, x); };
    switch (n.op) {
        case Op::Var: return x[n.var];
        case Op::Const:
            // A folded constant is an enclosure; the test's constants are all exact doubles.
            if (n.value.lo() != n.value.hi()) throw std::logic_error("exact_value: inexact constant");
            return Rational(n.value.lo());
        case Op::Neg: {
            const auto a = child(n.a);
            if (!a) return {};
            return Rational(-*a);
        }
        case Op::Sqr: {
            const auto a = child(n.a);
            if (!a) return {};
            return Rational(*a * *a);
        }
        case Op::Add: case Op::Sub: case Op::Mul: case Op::Div: {
            const auto a = child(n.a), b = child(n.b);
            if (!a || !b) return {};
            if (n.op == Op::Add) return Rational(*a + *b);
            if (n.op == Op::Sub) return Rational(*a - *b);
            if (n.op == Op::Mul) return Rational(*a * *b);
            if (*b == 0) return {};
            return Rational(*a / *b);
        }
        default: throw std::logic_error("exact_value: no exact rational value for this operation");
    }
}

// sqrt(q) >= b and sqrt(q) <= a, decided exactly for q >= 0 by comparing squares.
bool sqrt_at_least(const Rational& q, const Rational& b) { return b <= 0 || q >= b * b; }
bool sqrt_at_most(const Rational& q, const Rational& a) { return a >= 0 && q <= a * a; }

// Whether the exact value p + s sqrt(q) (just p without q) lies in the interval I; an infinite
// endpoint bounds nothing.
bool exactly_in(const Interval& I, const Rational& p, const std::optional<Rational>& q, int s) {
    if (I.is_empty()) return false;
    bool above_lo = true, below_hi = true;
    if (std::isfinite(I.lo())) {
        const Rational lo(I.lo());
        if (!q) above_lo = p >= lo;
        else if (s > 0) above_lo = sqrt_at_least(*q, lo - p);  // p + sqrt q >= lo
        else above_lo = sqrt_at_most(*q, p - lo);               // p - sqrt q >= lo
    }
    if (std::isfinite(I.hi())) {
        const Rational hi(I.hi());
        if (!q) below_hi = p <= hi;
        else if (s > 0) below_hi = sqrt_at_most(*q, hi - p);    // p + sqrt q <= hi
        else below_hi = sqrt_at_least(*q, p - hi);              // p - sqrt q <= hi
    }
    return above_lo && below_hi;
}
}  // namespace

TEST_CASE("the slope form and f(c) enclose the exact rational value of f", "[expr][slope]") {
    Graph g;
    Expr v[4];
    for (int i = 0; i < 4; ++i) v[i] = variable(g, i);
    // Each equation is P + s sqrt(Q) with P and Q free of sqrt (no Q: just P), so that its exact
    // value can be decided in rationals: the sqrt rule is checked through squares.
    struct Equation {
        Expr P, Q;
        int s = 0;
    };
    const std::vector<Equation> shapes = {
        {sqr(v[0] - 1.5) + sqr(v[1]) * v[2] - 2.0, {}, 0},
        {(v[0] + 2.0 * v[3]) / (sqr(v[1]) + 1.0) - v[2], {}, 0},
        {-(v[3] * v[3]) + v[0] - v[1] / 3.0, {}, 0},
        {(v[0] - v[1]) * (v[2] + v[3]) / (sqr(v[1]) + 0.5), {}, 0},
        {-(v[0] * sqr(v[1] - v[2])) + v[3] / (v[0] - 4.0), {}, 0},
        {sqr(sqr(v[0]) - v[1] * v[2]) - v[3], {}, 0},
        {(1.0 / (v[0] * v[0] + 1.0)) * v[3] - v[1] / (v[2] - 4.0), {}, 0},
        {v[0] * v[1] * v[2] * v[3] - 0.75, sqr(v[3]) + 1.0, -1},
        {v[1] * v[2], v[0] + 3.0, +1},
        {v[2] / (v[1] - 4.0), sqr(v[0] - v[1]) + v[2] * v[3] + 8.0, -1},  // Q >= 1 on the boxes below
    };
    std::vector<Expr> eqs;
    for (const Equation& q : shapes)
        eqs.push_back(!q.Q.valid() ? q.P : q.s > 0 ? q.P + sqrt(q.Q) : q.P - sqrt(q.Q));
    const int E = static_cast<int>(eqs.size());
    Tape t(g, eqs, 4);
    Workspace w;
    t.prepare(w);

    // P and Q of equation e at a point, exactly (false where undefined or Q < 0).
    auto exact_parts = [&](int e, const double* point, Rational& p, std::optional<Rational>& q) {
        std::vector<Rational> x(point, point + 4);
        const auto pv = exact_value(g, shapes[e].P.id(), x);
        if (!pv) return false;
        p = *pv;
        q.reset();
        if (!shapes[e].Q.valid()) return true;
        const auto qv = exact_value(g, shapes[e].Q.id(), x);
        if (!qv || *qv < 0) return false;
        q = *qv;
        return true;
    };

    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-2.0, 2.0), unit(0.0, 1.0), log_width(-12.0, 0.2);
    int checked = 0;
    for (int trial = 0; trial < 8000; ++trial) {
        Box b(4);
        double c[4], x[4];
        for (int i = 0; i < 4; ++i) {
            // Widths from 1e-12 (where rounding is all there is) to 1.5.
            const double lo = u(rng);
            b[i] = {lo, lo + std::pow(10.0, log_width(rng))};
            c[i] = b[i].lo() + unit(rng) * b[i].width();
            if (c[i] > b[i].hi()) c[i] = b[i].hi();
            const int kind = trial % 5;
            x[i] = kind == 0 ? (unit(rng) < 0.5 ? b[i].lo() : b[i].hi())    // corners
                 : kind == 1 && i % 2 == 0 ? c[i]                           // on the centre in some axes
                 : std::min(b[i].hi(), b[i].lo() + unit(rng) * b[i].width());
        }
        Interval fc[10], S[40];
        if (!t.slopes(b, c, fc, S, w)) continue;
        for (int e = 0; e < E; ++e) {
            INFO("trial " << trial << " equation " << e);
            Rational p;
            std::optional<Rational> q;
            if (exact_parts(e, c, p, q)) CHECK(exactly_in(fc[e], p, q, shapes[e].s));  // f(c) in fc
            if (!exact_parts(e, x, p, q)) continue;
            Interval form = fc[e];
            for (int j = 0; j < 4; ++j) form += S[e * 4 + j] * (Interval(x[j]) - Interval(c[j]));
            CHECK(exactly_in(form, p, q, shapes[e].s));  // f(x) in f(c) + S(X, c)(x - c)
            ++checked;
        }
    }
    CHECK(checked > 70000);
}
