// The expression tape: sharing and folding, point/interval evaluation, Jacobians against finite
// differences, HC4-revise on systems with known answers and against projecting at every node.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "cdpr/expr/tape.hpp"
#include "cdpr/interval/projections.hpp"
#include "mixed_system.hpp"

using namespace cdpr::expr;
using cdpr::interval::Box;
using cdpr::interval::Interval;

TEST_CASE("sub-expressions are shared and constants folded", "[expr]") {
    Graph g;
    const Expr x = variable(g, 0), y = variable(g, 1);
    const Expr a = sqr(x - y) + 3.0;
    const Expr b = sqr(x - y) + 3.0;
    CHECK(a.id() == b.id());
    CHECK((x + y).id() == (y + x).id());
    CHECK((x * 1.0).id() == x.id());
    CHECK((x + 0.0).id() == x.id());
    CHECK((x - x).id() == constant(g, 0.0).id());
    CHECK((x * x).id() == sqr(x).id());
    const Expr c = constant(g, 2.0) * constant(g, 3.0);
    REQUIRE(g.is_constant(c.id()));
    CHECK(g.node(c.id()).value.contains(6.0));
    // 0.1 * 3 is not exact in double: the folded constant is an enclosure, not a rounding.
    const Expr d = constant(g, 0.1) * 3.0;
    CHECK(g.node(d.id()).value.lo() < g.node(d.id()).value.hi());
}

TEST_CASE("the tape keeps only needed nodes and lists each equation's variables", "[expr]") {
    Graph g;
    const Expr x = variable(g, 0), y = variable(g, 1), z = variable(g, 2);
    (void)(sqr(z) * 7.0);  // built but unused
    Tape t(g, {x * y - 1.0, sqr(x) + sqr(y) - 4.0}, 3);
    CHECK(t.num_equations() == 2);
    CHECK(t.variables_of(0) == std::vector<int>{0, 1});
    // x, y, 1, 4, xy, xy-1, x², y², x²+y², x²+y²-4, and for the Jacobian 2, 2x, 2y (the
    // derivatives of xy - 1 are y and x, already there; sqr(z) * 7 has no place at all); for
    // the slopes (slope.hpp) the centre cx, cy, both equations at the centre (cx cy, cx cy - 1,
    // cx², cy², cx² + cy², cx² + cy² - 4) and x + cx, y + cy (the slopes of xy are y and cx).
    CHECK(t.num_nodes() == 23);
}

TEST_CASE("Jacobians match finite differences at random points", "[expr]") {
    Graph g;
    Tape t(g, cdpr::test::mixed_system(g), 4);
    Workspace w;
    t.prepare(w);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int trial = 0; trial < 1000; ++trial) {
        double x[4], f[4], J[16];
        for (double& xi : x) xi = u(rng);
        t.jacobian(x, f, J, w);
        for (int e = 0; e < 4; ++e) {
            CHECK(f[e] == Approx(t.eval(e, x, w)));
            for (int j = 0; j < 4; ++j) {
                const double h = 1e-6;
                double xp[4], xm[4];
                std::copy(x, x + 4, xp);
                std::copy(x, x + 4, xm);
                xp[j] += h;
                xm[j] -= h;
                const double fd = (t.eval(e, xp, w) - t.eval(e, xm, w)) / (2 * h);
                CHECK(J[e * 4 + j] == Approx(fd).margin(1e-6).epsilon(1e-5));
            }
        }
        // The interval Jacobian over a small box around x encloses the point Jacobian.
        Box b(4);
        for (int i = 0; i < 4; ++i) b[i] = {x[i] - 0.01, x[i] + 0.01};
        Interval F[4], JI[16];
        if (t.jacobian(b, F, JI, w)) {
            for (int k = 0; k < 16; ++k) CHECK(JI[k].contains(J[k]));
            for (int e = 0; e < 4; ++e) CHECK(F[e].contains(f[e]));
        }
    }
}

TEST_CASE("HC4-revise contracts to the known answer", "[expr][hc4]") {
    Graph g;
    const Expr x = variable(g, 0), y = variable(g, 1);
    // x^2 = 4 with x in [0, 10] gives x = 2; then x + y = 5 gives y = 3.
    Tape t(g, {sqr(x) - 4.0, x + y - 5.0, x * y - 100.0}, 2);
    Workspace w;
    t.prepare(w);
    Box b(2);
    b[0] = {0.0, 10.0};
    b[1] = {-10.0, 10.0};
    REQUIRE(t.revise(0, b, w));
    CHECK(b[0].lo() == Approx(2.0));
    CHECK(b[0].hi() == Approx(2.0));
    REQUIRE(t.revise(1, b, w));
    CHECK(b[1].lo() == Approx(3.0));
    CHECK(b[1].hi() == Approx(3.0));
    CHECK(b[0].contains(2.0));
    CHECK(b[1].contains(3.0));
    // x*y = 100 cannot hold with x = 2, y = 3.
    CHECK_FALSE(t.revise(2, b, w));
}

TEST_CASE("HC4-revise keeps every solution of a circle-line system", "[expr][hc4]") {
    Graph g;
    const Expr x = variable(g, 0), y = variable(g, 1);
    Tape t(g, {sqr(x) + sqr(y) - 1.0, y - 2.0 * x + 0.5}, 2);
    Workspace w;
    t.prepare(w);
    // The two intersections, from the quadratic 5x^2 - 2x - 0.75 = 0.
    const double r = std::sqrt(4.0 + 15.0);
    const double xs[2] = {(2.0 + r) / 10.0, (2.0 - r) / 10.0};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int trial = 0; trial < 2000; ++trial) {
        Box b(2);
        const double a = u(rng), c = u(rng), d = u(rng), e = u(rng);
        b[0] = {std::min(a, c), std::max(a, c)};
        b[1] = {std::min(d, e), std::max(d, e)};
        Box before = b;
        bool feasible = true;
        for (int it = 0; it < 5 && feasible; ++it) feasible = t.revise(0, b, w) && t.revise(1, b, w);
        for (double sx : xs) {
            const double sy = 2.0 * sx - 0.5;
            if (before[0].contains(sx) && before[1].contains(sy)) {
                REQUIRE(feasible);
                REQUIRE(b[0].contains(sx));
                REQUIRE(b[1].contains(sy));
            }
        }
    }
}

namespace {
// HC4-revise as written in the textbooks, on the graph itself: one forward pass over the root's
// cone, then a projection at every node of it (the tape projects only from narrowed nodes).
bool revise_everywhere(const Graph& g, int root, Box& box) {
    std::vector<char> cone(g.size(), 0);
    cone[root] = 1;
    for (int id = root; id >= 0; --id)
        if (cone[id]) {
            if (g.node(id).a >= 0 && g.node(id).op != Op::Var) cone[g.node(id).a] = 1;
            if (g.node(id).b >= 0) cone[g.node(id).b] = 1;
        }
    std::vector<Interval> v(g.size());
    for (int id = 0; id <= root; ++id) {
        if (!cone[id]) continue;
        const Node& n = g.node(id);
        const Interval a = n.op == Op::Var || n.op == Op::Const ? Interval(0.0) : v[n.a];
        const Interval b = n.b >= 0 ? v[n.b] : Interval(0.0);
        switch (n.op) {
            case Op::Var: v[id] = box[n.var]; break;
            case Op::Const: v[id] = n.value; break;
            case Op::Add: v[id] = a + b; break;
            case Op::Sub: v[id] = a - b; break;
            case Op::Mul: v[id] = a * b; break;
            case Op::Div:
                if (b.contains_zero()) return true;  // no information, as the tape
                v[id] = a / b;
                break;
            case Op::Sqr: v[id] = cdpr::interval::sqr(a); break;
            case Op::Sqrt:
                if (a.hi() < 0.0) return false;
                v[id] = cdpr::interval::sqrt(a);
                break;
            case Op::Neg: v[id] = -a; break;
            default: FAIL("the graph has no AddC or MulC nodes"); break;
        }
    }
    v[root] = cdpr::interval::intersect(v[root], Interval(0.0));
    if (v[root].is_empty()) return false;
    for (int id = root; id >= 0; --id) {
        if (!cone[id]) continue;
        const Node& n = g.node(id);
        bool ok = true;
        switch (n.op) {
            case Op::Var: box[n.var] = v[id]; break;
            case Op::Const: break;
            case Op::Add: ok = cdpr::interval::project_add(v[id], v[n.a], v[n.b]); break;
            case Op::Sub: ok = cdpr::interval::project_sub(v[id], v[n.a], v[n.b]); break;
            case Op::Mul: ok = cdpr::interval::project_mul(v[id], v[n.a], v[n.b]); break;
            case Op::Div: ok = cdpr::interval::project_div(v[id], v[n.a], v[n.b]); break;
            case Op::Sqr: ok = cdpr::interval::project_sqr(v[id], v[n.a]); break;
            case Op::Sqrt: ok = cdpr::interval::project_sqrt(v[id], v[n.a]); break;
            case Op::Neg: ok = cdpr::interval::project_neg(v[id], v[n.a]); break;
            default: break;
        }
        if (!ok) return false;
    }
    return true;
}
}  // namespace

TEST_CASE("HC4-revise narrows exactly as projecting at every node would", "[expr][hc4]") {
    Graph g;
    Expr x[4];
    for (int i = 0; i < 4; ++i) x[i] = variable(g, i);
    // Constants that are not doubles stay Const nodes (no AddC, MulC), so both passes use the
    // same projections and must agree bit for bit. sqrt(x0) + x1 - x2: the sqrt of a box that
    // reaches below 0, whose projection narrows x0 to >= 0 even when the sqrt keeps its value.
    auto c = [&](double v) { return constant(g, Interval(v, std::nextafter(v, 10.0))); };
    const std::vector<Expr> eqs = {
        sqr(x[0] - c(1.5)) + sqr(x[1]) * x[2] - c(2.0),
        x[0] * x[1] * x[2] * x[3] - sqrt(sqr(x[3]) + c(1.0)),
        (x[0] + c(2.0) * x[3]) / (sqr(x[1]) + c(1.0)) - x[2],
        -(x[3] * x[3]) + x[0] - x[1] / c(3.0),
        sqrt(x[0]) + x[1] - x[2],
    };
    Tape t(g, eqs, 4);
    Workspace w;
    t.prepare(w);  // one workspace for every call, failures included
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    int narrowed = 0, failed = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        Box b(4);
        for (int i = 0; i < 4; ++i) {
            const double p = u(rng), q = u(rng);
            b[i] = {std::min(p, q), std::max(p, q)};
        }
        for (int e = 0; e < static_cast<int>(eqs.size()); ++e) {
            Box mine = b, reference = b;
            const bool ok = t.revise(e, mine, w);
            REQUIRE(ok == revise_everywhere(g, eqs[e].id(), reference));
            if (!ok) {
                ++failed;
                break;
            }
            for (int i = 0; i < 4; ++i) {
                REQUIRE(mine[i].lo() == reference[i].lo());
                REQUIRE(mine[i].hi() == reference[i].hi());
                narrowed += mine[i].width() < b[i].width();
            }
            b = mine;
        }
    }
    CHECK(narrowed > 1000);  // the boxes do narrow, and some revisions fail
    CHECK(failed > 100);
}

TEST_CASE("HC4-revise narrows under a sqrt that keeps its value", "[expr][hc4]") {
    Graph g;
    const Expr x = variable(g, 0), y = variable(g, 1);
    // sqrt(x) + y = 0 on x in [-1, 4], y in [-10, 10]: y narrows to [-2, 0], sqrt(x) stays [0, 2],
    // and x loses its negative part all the same.
    Tape t(g, {sqrt(x) + y}, 2);
    Workspace w;
    t.prepare(w);
    Box b(2);
    b[0] = {-1.0, 4.0};
    b[1] = {-10.0, 10.0};
    REQUIRE(t.revise(0, b, w));
    CHECK(b[0].lo() == 0.0);
    CHECK(b[1].hi() < 1e-300);  // 0, widened outward
    CHECK(b[1].lo() <= -2.0);
}
