// Property tests of the interval core: for random intervals and random points in them (endpoints
// included often, where missing outward rounding would show), every interval result encloses the
// point result, computed in long double (64-bit significand: its error is far below our widening).
#include <catch2/catch.hpp>

#include <random>

#include "cdpr/interval/extended_division.hpp"
#include "cdpr/interval/fp_state.hpp"
#include "cdpr/interval/tight_ops.hpp"

#include <boost/multiprecision/cpp_int.hpp>
#include "cdpr/interval/interval.hpp"

using cdpr::interval::Interval;
using LD = long double;

namespace {

constexpr int kCases = 100000;

struct Sampler {
    std::mt19937_64 rng{20261213};
    // Magnitudes spread over many binades so rounding happens at every scale.
    double number() {
        std::uniform_real_distribution<double> mant(-1.0, 1.0);
        std::uniform_int_distribution<int> expo(-40, 40);
        return std::ldexp(mant(rng), expo(rng));
    }
    Interval interval() {
        const double a = number();
        const int kind = std::uniform_int_distribution<int>(0, 5)(rng);
        if (kind == 0) return {a, a};                                    // degenerate
        const double b = kind == 1 ? a + std::ldexp(1.0, -30) * std::fabs(a) : number();
        return {std::min(a, b), std::max(a, b)};
    }
    double point(const Interval& x) {
        const int k = std::uniform_int_distribution<int>(0, 3)(rng);
        if (k == 0) return x.lo();
        if (k == 1) return x.hi();
        return std::clamp(std::uniform_real_distribution<double>(x.lo(), x.hi())(rng), x.lo(), x.hi());
    }
};

bool encloses(const Interval& r, LD exact) { return (LD)r.lo() <= exact && exact <= (LD)r.hi(); }

template <class IntervalOp, class PointOp>
void check_binary(IntervalOp iop, PointOp pop, bool (*skip)(const Interval&) = nullptr,
                  bool scale_by_lo = false) {
    Sampler s;
    int failures = 0;
    for (int i = 0; i < kCases; ++i) {
        const Interval x = s.interval(), y = s.interval();
        if (skip && skip(y)) continue;
        const Interval r = iop(x, y);
        const double px = s.point(x), py = s.point(y);
        const LD exact = scale_by_lo ? (LD)x.lo() * (LD)py : pop((LD)px, (LD)py);
        if (!encloses(r, exact)) ++failures;
    }
    REQUIRE(failures == 0);
}

}  // namespace

TEST_CASE("interval addition encloses every point sum", "[interval]") {
    check_binary([](auto a, auto b) { return a + b; }, [](LD a, LD b) { return a + b; });
}
TEST_CASE("interval subtraction encloses every point difference", "[interval]") {
    check_binary([](auto a, auto b) { return a - b; }, [](LD a, LD b) { return a - b; });
}
TEST_CASE("interval multiplication encloses every point product", "[interval]") {
    check_binary([](auto a, auto b) { return a * b; }, [](LD a, LD b) { return a * b; });
}
TEST_CASE("scaling by a double encloses every point product", "[interval]") {
    // The scalar is the degenerate interval's only point.
    check_binary([](auto a, auto b) { return a.lo() * b; }, [](LD, LD b) { return b; },
                 nullptr, true);
}
TEST_CASE("interval division encloses every point quotient", "[interval]") {
    check_binary([](auto a, auto b) { return a / b; }, [](LD a, LD b) { return a / b; },
                 [](const Interval& y) { return y.contains_zero(); });
}
TEST_CASE("sqr, sqrt and negation enclose every point result", "[interval]") {
    Sampler s;
    int failures = 0;
    for (int i = 0; i < kCases; ++i) {
        const Interval x = s.interval();
        const double p = s.point(x);
        if (!encloses(sqr(x), (LD)p * (LD)p)) ++failures;
        if (!encloses(-x, -(LD)p)) ++failures;
        const Interval root = sqrt(x);
        if (p >= 0 && !encloses(root, std::sqrt((LD)p))) ++failures;
        if (p < 0 && x.hi() < 0) REQUIRE(root.is_empty());
    }
    REQUIRE(failures == 0);
}

TEST_CASE("edge cases: degenerate, zero-straddling, partly negative", "[interval]") {
    const Interval zero(0.0);
    CHECK((zero * Interval(-3, 5)).contains(0.0));
    CHECK(sqr(Interval(-2, 3)).lo() == 0.0);
    CHECK(sqr(Interval(-2, 3)).hi() >= 9.0);
    const Interval r = sqrt(Interval(-4, 9));  // sqrt of the non-negative part
    CHECK(r.lo() == 0.0);
    CHECK(r.hi() >= 3.0);
    CHECK(sqrt(Interval(-4, -1)).is_empty());
    CHECK((Interval(1, 2) / Interval(-1, 1)).lo() == -std::numeric_limits<double>::infinity());
    // Exact point operations still widen outward: 0.1 + 0.2 is not representable.
    const Interval s = Interval(0.1) + Interval(0.2);
    CHECK(s.lo() < s.hi());
    CHECK(encloses(s, (LD)0.1 + (LD)0.2));
    // Overflow maps to the largest finite bound, never to a NaN bound.
    const Interval big = Interval(1e308) + Interval(1e308);
    CHECK(big.lo() == DBL_MAX);
    CHECK(big.hi() == std::numeric_limits<double>::infinity());
    // An overflowed bound times an interval holding 0: 0 * inf counts as 0, so 1e300 stays in.
    const Interval huge = Interval(1.0, 1e200) * Interval(1.0, 1e200);
    const Interval scaled = huge * Interval(0.0, 1.0);
    CHECK(scaled.contains(1e300));
    CHECK(scaled.contains(0.0));
    CHECK(intersect(Interval(0, 1), Interval(2, 3)).is_empty());
    CHECK((intersect(Interval(0, 1), Interval(2, 3)) + Interval(1.0)).is_empty());
}

TEST_CASE("extended division encloses every quotient, in at most two pieces", "[interval]") {
    Sampler s;
    int failures = 0, two_pieces = 0;
    for (int i = 0; i < kCases; ++i) {
        const Interval a = s.interval();
        Interval b = s.interval();
        if (i % 2 == 0) b = {-std::fabs(b.lo()), std::fabs(b.hi())};     // straddle zero
        if (i % 7 == 0) b = {0.0, std::fabs(b.hi())};                     // touch zero
        const auto q = cdpr::interval::div_extended(a, b);
        if (!q.second.is_empty()) ++two_pieces;
        const double pa = s.point(a), pb = s.point(b);
        if (pb == 0.0) continue;
        const LD exact = (LD)pa / (LD)pb;
        if (!encloses(q.first, exact) && !encloses(q.second, exact)) ++failures;
    }
    REQUIRE(failures == 0);
    REQUIRE(two_pieces > 0);
    const auto q = cdpr::interval::div_extended(Interval(1, 2), Interval(-1, 4));
    CHECK(q.first.hi() <= -0.99);
    CHECK(q.first.hi() >= -1.0);
    CHECK(q.second.lo() <= 0.25);
    CHECK(q.second.lo() > 0.24);
}

TEST_CASE("every operation still encloses under flush-to-zero, near the underflow range", "[interval][ftz]") {
    // The search runs with FTZ on; results below 2^-1022 flush to 0 and the widening must cover it,
    // at either end of an interval (a rule that widened one side only would fail here).
    const cdpr::interval::ScopedFpState fp;
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> mant(-1.0, 1.0);
    std::uniform_int_distribution<int> expo(-1080, -960);
    auto tiny = [&] { return std::ldexp(mant(rng), expo(rng) / 2 - 480); };  // around 2^-1000 .. 2^-1020
    auto unit = [&] { return std::ldexp(mant(rng), std::uniform_int_distribution<int>(-60, 0)(rng)); };
    int failures = 0;
    for (int i = 0; i < kCases; ++i) {
        const double a = tiny(), b = i % 2 ? tiny() : unit();
        const Interval x(std::min(a, a + std::fabs(a) / 3), std::max(a, a + std::fabs(a) / 3));
        const Interval y(b);
        const LD py = (LD)y.lo();
        for (const LD px : {(LD)x.lo(), (LD)x.hi()}) {
            if (!encloses(x * y, px * py)) ++failures;
            if (!encloses(x + y, px + py)) ++failures;
            if (!encloses(x - y, px - py)) ++failures;
            if (!encloses(sqr(x), px * px)) ++failures;
            if (!y.contains_zero() && !encloses(x / y, px / py)) ++failures;
        }
        if (!encloses(Interval(0.0) + Interval(0.0), 0.0L)) ++failures;
    }
    REQUIRE(failures == 0);
}

#ifdef CDPR_HAVE_MXCSR
TEST_CASE("the interval state is set whatever the caller left (DAZ, upward rounding) and restored", "[interval][ftz]") {
    // A host program with denormals-are-zero and upward rounding.
    const unsigned before = _mm_getcsr();
    std::fesetround(FE_UPWARD);
    _mm_setcsr(_mm_getcsr() | 0x40);  // DAZ
    const unsigned host = _mm_getcsr();
    volatile double sub = 1e-310, big = 1e300;  // volatile: computed at run time, in this state
    {
        const cdpr::interval::ScopedFpState fp;
        CHECK((_mm_getcsr() & 0x40) == 0);                    // DAZ off
        CHECK((_mm_getcsr() & _MM_FLUSH_ZERO_ON) != 0);       // FTZ on
        CHECK(std::fegetround() == FE_TONEAREST);
        const Interval p = Interval(sub) * Interval(big);      // with DAZ, 1e-310 reads as 0
        CHECK(encloses(p, (LD)sub * (LD)big));               // ~1e-10 (1e-310 has 44 bits)
        volatile double one = 1.0, three = 3.0;
        const double third = one / three;                      // round to nearest, not up
        CHECK(third == 0x1.5555555555555p-2);
    }
    CHECK(_mm_getcsr() == host);  // the caller's state back
    CHECK(std::fegetround() == FE_UPWARD);
    std::fesetround(FE_TONEAREST);
    _mm_setcsr(before);
}
#endif

TEST_CASE("a NaN never becomes a bound", "[interval]") {
    const double inf = std::numeric_limits<double>::infinity();
    // inf - inf and inf / inf carry no information: the result must be the whole line.
    CHECK(cdpr::interval::down(inf - inf) == -inf);
    CHECK(cdpr::interval::up(inf - inf) == inf);
    const Interval q = Interval(1.0, inf) / Interval(1.0, inf);
    CHECK(q.contains(1e300));
    CHECK(q.contains(1e-300));
    CHECK_FALSE(q.is_empty());
}

TEST_CASE("tight constant arithmetic is exact where it claims a point, an enclosure elsewhere", "[interval]") {
    using boost::multiprecision::cpp_rational;
    const cdpr::interval::ScopedFpState fp;
    std::mt19937_64 rng(2027);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> small(-64, 64), expo(-1074, 1000);
    // Half the operands are small integers or halves (exact results common), half arbitrary,
    // some near the underflow and overflow ranges.
    auto draw = [&](int kind) -> double {
        switch (kind % 4) {
            case 0: return small(rng) / 2.0;
            case 1: return u(rng) * 10.0;
            case 2: return std::ldexp(u(rng), expo(rng));
            default: return std::ldexp(std::round(u(rng) * 64), small(rng));
        }
    };
    auto inside = [](const Interval& r, const cpp_rational& exact) {
        return cpp_rational(r.lo()) <= exact && exact <= cpp_rational(r.hi());
    };
    int points = 0, failures = 0;
    for (int i = 0; i < 40000; ++i) {
        const double a = draw(i), b = draw(i / 4);
        if (!std::isfinite(a) || !std::isfinite(b)) continue;
        const cpp_rational A(a), B(b);
        const Interval results[4] = {cdpr::interval::tight_add(a, b), cdpr::interval::tight_sub(a, b),
                                     cdpr::interval::tight_mul(a, b), cdpr::interval::tight_sqr(a)};
        const cpp_rational exact[4] = {A + B, A - B, A * B, A * A};
        for (int k = 0; k < 4; ++k) {
            if (!std::isfinite(results[k].lo()) || !std::isfinite(results[k].hi())) continue;  // overflow
            if (!inside(results[k], exact[k])) {
                ++failures;
                WARN("op " << k << " a " << a << " b " << b << " -> [" << results[k].lo() << ", " << results[k].hi() << "]");
            }
            points += results[k].lo() == results[k].hi();
        }
        if (b != 0.0) {
            const Interval q = cdpr::interval::tight_div(a, b);
            if (std::isfinite(q.lo()) && std::isfinite(q.hi()) && !inside(q, A / B)) {
                ++failures;
                WARN("div a " << a << " b " << b << " -> [" << q.lo() << ", " << q.hi() << "]");
            }
            points += q.lo() == q.hi();
        }
    }
    CHECK(failures == 0);
    CHECK(points > 10000);  // the exact cases are found
}
