// Every inverse projection keeps every point that satisfies its relation: sample (x, y) inside
// random intervals, set z to an interval around op(x, y), project, and check x and y survive.
#include <catch2/catch.hpp>

#include <random>

#include "cdpr/interval/projections.hpp"

using cdpr::interval::Interval;
namespace ci = cdpr::interval;

namespace {

constexpr int kCases = 100000;

struct Gen {
    std::mt19937_64 rng{7};
    double num(double scale = 10.0) { return std::uniform_real_distribution<double>(-scale, scale)(rng); }
    Interval iv() {
        const double a = num(), b = num();
        if (std::uniform_int_distribution<int>(0, 6)(rng) == 0) return {a, a};
        return {std::min(a, b), std::max(a, b)};
    }
    double in(const Interval& x) {
        const int k = std::uniform_int_distribution<int>(0, 3)(rng);
        if (k == 0) return x.lo();
        if (k == 1) return x.hi();
        return std::uniform_real_distribution<double>(x.lo(), x.hi())(rng);
    }
    // An interval known to contain the exact value v (v computed in double, so widen it).
    Interval around(double v) {
        const double r = std::fabs(num(1.0));
        return {ci::down(v) - r * (std::uniform_int_distribution<int>(0, 1)(rng)), ci::up(v) + r};
    }
};

template <class Op, class Project>
void check_binary(Op op, Project project, int min_contracted) {
    Gen g;
    int lost = 0, contracted = 0;
    for (int i = 0; i < kCases; ++i) {
        Interval x = g.iv(), y = g.iv();
        const double px = g.in(x), py = g.in(y);
        Interval z = g.around(op(px, py));
        const Interval x0 = x, y0 = y;
        const bool ok = project(z, x, y);
        if (!ok || !x.contains(px) || !y.contains(py)) ++lost;
        if (ok && (x.width() < x0.width() || y.width() < y0.width())) ++contracted;
    }
    REQUIRE(lost == 0);
    REQUIRE(contracted >= min_contracted);  // the projection does something
}

}  // namespace

TEST_CASE("project_add keeps every solution of z = x + y", "[projection]") {
    check_binary([](double a, double b) { return a + b; }, ci::project_add, 1000);
}
TEST_CASE("project_sub keeps every solution of z = x - y", "[projection]") {
    check_binary([](double a, double b) { return a - b; }, ci::project_sub, 1000);
}
TEST_CASE("project_mul keeps every solution of z = x * y", "[projection]") {
    check_binary([](double a, double b) { return a * b; }, ci::project_mul, 1000);
}
TEST_CASE("project_div keeps every solution of z = x / y", "[projection]") {
    check_binary([](double a, double b) { return b == 0.0 ? 0.0 : a / b; },
                 [](const Interval& z, Interval& x, Interval& y) {
                     return y.contains_zero() ? true : ci::project_div(z, x, y);
                 },
                 1000);
}
TEST_CASE("unary projections keep every solution", "[projection]") {
    Gen g;
    int lost = 0;
    for (int i = 0; i < kCases; ++i) {
        Interval x = g.iv();
        const double p = g.in(x);
        Interval a = x, b = x, c = x, d = x, e = x;
        const double k = i % 5 == 0 ? 0.0 : g.num(3.0);
        if (!ci::project_scale(g.around(k * p), d, k) || !d.contains(p)) ++lost;
        if (!ci::project_shift(g.around(p + k), e, k) || !e.contains(p)) ++lost;
        if (!ci::project_sqr(g.around(p * p), a) || !a.contains(p)) ++lost;
        if (!ci::project_neg(g.around(-p), b) || !b.contains(p)) ++lost;
        if (p >= 0 && (!ci::project_sqrt(g.around(std::sqrt(p)), c) || !c.contains(p))) ++lost;
    }
    REQUIRE(lost == 0);
}
TEST_CASE("projections detect infeasibility and contract", "[projection]") {
    Interval s1(-10, 10);
    REQUIRE(ci::project_scale(Interval(2, 4), s1, -2.0));  // -2 x in [2, 4]: x in [-2, -1]
    CHECK(s1.lo() >= -2.0 - 1e-12);
    CHECK(s1.hi() <= -1.0 + 1e-12);
    Interval s2(-10, 10);
    CHECK_FALSE(ci::project_scale(Interval(2, 4), s2, 0.0));
    Interval s3(-10, 10);
    REQUIRE(ci::project_shift(Interval(2, 4), s3, 3.0));
    CHECK(s3.hi() <= 1.0 + 1e-12);
    Interval x(-3, 3);
    REQUIRE(ci::project_sqr(Interval(4, 9), x));  // x in [-3,-2] u [2,3]: hull is [-3,3]
    CHECK(x.lo() == -3.0);
    Interval x2(0, 3);
    REQUIRE(ci::project_sqr(Interval(4, 9), x2));
    CHECK(x2.lo() >= 1.99);
    Interval x3(-1, 1);
    CHECK_FALSE(ci::project_sqr(Interval(4, 9), x3));
    Interval x4(-1, 1);
    CHECK_FALSE(ci::project_sqr(Interval(-9, -4), x4));
    Interval s(-5, 5);
    REQUIRE(ci::project_sqrt(Interval(1, 2), s));
    CHECK(s.lo() >= 0.99);
    CHECK(s.hi() <= 4.01);
    Interval m1(1, 10), m2(-1, 2);  // z = m1*m2 in [4, 5]: m2 >= 0.4, m1 >= 2
    REQUIRE(ci::project_mul(Interval(4, 5), m1, m2));
    CHECK(m2.lo() >= 0.39);
    CHECK(m1.lo() >= 1.99);
}
