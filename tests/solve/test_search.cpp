// The generic search on small systems with known solutions.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>

#include "cdpr/solve/newton_polish.hpp"
#include "cdpr/solve/search.hpp"
#include "cdpr/solve/serial_driver.hpp"
#include "cdpr/solve/volume_share.hpp"
#include "same_bits_around.hpp"

#include <cfenv>
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

using namespace cdpr;
using interval::Box;
using interval::Interval;

namespace {

// A system in x, y over [-r, r]^2, its two equations built by `make(x, y)`.
template <class Make>
solve::System two_unknowns(double r, Make make) {
    expr::Graph g;
    const auto x = expr::variable(g, 0), y = expr::variable(g, 1);
    solve::System s;
    s.tape = expr::Tape(g, make(x, y), 2);
    s.names = {"x", "y"};
    s.domain = Box(2);
    s.domain[0] = {-r, r};
    s.domain[1] = {-r, r};
    return s;
}

// x^2 + y^2 = 1, y = 2x - 1/2: two regular solutions.
solve::System circle_line() {
    return two_unknowns(2.0, [](auto x, auto y) { return std::vector<expr::Expr>{sqr(x) + sqr(y) - 1.0, y - 2.0 * x + 0.5}; });
}

// x^2 + y^2 = 1, x y = 1/4: four solutions, x + y = ±sqrt(3/2), x - y = ±sqrt(1/2).
solve::System circle_hyperbola() {
    return two_unknowns(3.0, [](auto x, auto y) { return std::vector<expr::Expr>{sqr(x) + sqr(y) - 1.0, x * y - 0.25}; });
}

}  // namespace

TEST_CASE("the search certifies both solutions of a circle and a line", "[solve]") {
    const solve::System s = circle_line();
    solve::Search search(s, {});
    const auto r = search.run(s.domain);
    REQUIRE(r.residual.empty());
    REQUIRE(r.solutions.size() == 2);
    const double root = std::sqrt(19.0);
    const double xs[2] = {(2.0 - root) / 10.0, (2.0 + root) / 10.0};  // sorted
    for (int k = 0; k < 2; ++k) {
        const auto& sol = r.solutions[k];
        CHECK(sol.status == solve::SolutionStatus::Certified);
        CHECK(sol.point[0] == Approx(xs[k]).margin(1e-12));
        CHECK(sol.point[1] == Approx(2 * xs[k] - 0.5).margin(1e-12));
        CHECK(sol.enclosure[0].contains(xs[k]));
        CHECK(sol.enclosure.max_width() < 1e-9);
        CHECK(sol.enclosure.subset_of(sol.unique_region));
        CHECK(sol.residual < 1e-12);
    }
}

TEST_CASE("a double root is reported as one uncertain solution, not dropped", "[solve]") {
    // The line y = 1 is tangent to the circle at (0, 1): Newton cannot certify it.
    const solve::System s =
        two_unknowns(2.0, [](auto x, auto y) { return std::vector<expr::Expr>{sqr(x) + sqr(y) - 1.0, y - 1.0}; });
    solve::SearchOptions o;
    o.epsilon = 1e-4;
    solve::Search search(s, o);
    const auto r = search.run(s.domain);
    REQUIRE(r.solutions.size() == 1);
    CHECK(r.solutions[0].status == solve::SolutionStatus::Uncertain);
    CHECK(r.solutions[0].enclosure[0].contains(0.0));
    CHECK(r.solutions[0].enclosure[1].contains(1.0));
}

TEST_CASE("a system without solutions in the domain ends with none", "[solve]") {
    const solve::System s =
        two_unknowns(2.0, [](auto x, auto y) { return std::vector<expr::Expr>{sqr(x) + sqr(y) - 1.0, y - 5.0}; });
    solve::Search search(s, {});
    const auto r = search.run(s.domain);
    CHECK(r.solutions.empty());
    CHECK(r.residual.empty());
}

TEST_CASE("a bisection budget returns residual boxes that, with the solutions, cover the box", "[solve]") {
    const solve::System s = circle_hyperbola();
    std::vector<std::array<double, 2>> roots;
    for (double sp : {-1.0, 1.0})
        for (double sm : {-1.0, 1.0}) {
            const double a = sp * std::sqrt(1.5), b = sm * std::sqrt(0.5);
            roots.push_back({0.5 * (a + b), 0.5 * (a - b)});
        }
    for (int bisector = 0; bisector < 2; ++bisector) {
        solve::SearchOptions o;
        o.bisector = bisector ? solve::Bisector::Smear : solve::Bisector::LargestFirst;
        solve::Search search(s, o);
        const auto r = search.run(s.domain, 2);
        CHECK(r.stats.bisections == 2);
        CHECK_FALSE(r.residual.empty());
        // Every solution of the whole box is either found or inside a residual box.
        for (const auto& p : roots) {
            bool covered = false;
            for (const auto& b : r.residual) covered = covered || b.contains(p);
            for (const auto& sol : r.solutions) covered = covered || sol.enclosure.contains(p);
            CHECK(covered);
        }
        // Continuing from the residual boxes finds exactly the four solutions.
        solve::SerialDriver driver(s, o);
        const auto rest = driver.run({r.residual, {}, {}});
        solve::SolutionSet merged;
        merged.add(r.solutions);
        merged.add(rest.solutions);
        CHECK(merged.sorted().size() == 4);
        CHECK(search.run(s.domain).solutions.size() == 4);
    }
}

TEST_CASE("the serial driver stops at a box limit and keeps the unexplored boxes", "[solve]") {
    const solve::System s = circle_line();
    solve::SerialDriver driver(s, {});
    solve::DriveControl control;
    control.limits.max_boxes = 1;
    const auto r = driver.run({{s.domain}, {}, {}}, control, 1);
    CHECK(r.stopped_by == solve::StopReason::MaxBoxes);
    CHECK_FALSE(r.pending.empty());
    const auto rest = driver.run({r.pending, {}, {}});
    CHECK(rest.complete());
    CHECK(rest.solutions.size() + r.solutions.size() == 2);
}

TEST_CASE("the progress reports the domain's volume left, falling to what the pending boxes cover", "[solve]") {
    const solve::System s = circle_line();
    interval::Box half = s.domain;
    half[0] = {s.domain[0].lo(), s.domain[0].mid()};
    half[1] = {s.domain[1].mid(), s.domain[1].hi()};
    CHECK(solve::volume_share(s.domain, s.domain) == 1.0);
    CHECK(solve::volume_share(s.domain, half) == 0.25);

    solve::SerialDriver driver(s, {});
    solve::DriveControl control;
    control.progress_interval_s = 0.0;  // a report after every chunk
    std::vector<double> left;
    control.on_progress = [&](const solve::Progress& p) { left.push_back(p.volume_left); };
    const auto r = driver.run({{s.domain}, {}, {}}, control, 1);
    REQUIRE(r.complete());
    REQUIRE(left.size() >= 2);
    CHECK(left.front() < 1.0);
    CHECK(left.back() == 0.0);  // nothing pending at the last report
    for (std::size_t i = 1; i < left.size(); ++i) CHECK(left[i] <= left[i - 1]);
}

TEST_CASE("a certified solution's unique region holds that solution only", "[solve]") {
    // Four solutions close enough that a careless unique region (say, a hull of two proved
    // boxes) could swallow a neighbour.
    const solve::System s = circle_hyperbola();
    solve::Search search(s, {});
    const auto all = search.run(s.domain);
    REQUIRE(all.solutions.size() == 4);
    for (const auto& sol : all.solutions) {
        REQUIRE(sol.status == solve::SolutionStatus::Certified);
        CHECK(sol.enclosure.subset_of(sol.unique_region));
        solve::Search inner(s, {});
        const auto r = inner.run(sol.unique_region);
        CHECK(r.solutions.size() == 1);
    }
}

TEST_CASE("a root an ulp below a power of two has the same bits whichever box it is found in", "[solve]") {
    // The enclosures the boxes give differ in their last bits until they are tightened again from
    // a box that depends on the root alone; the root (x within an ulp below 2, y = 1.3) lies where
    // a grid scaled by the point's own exponent would change.
    const double c1 = 4.0 + 2.0 * 1.3 - 0x1p-50, c2 = 1.3 * 1.3 - 2.0 * 1.3 / 3.0;
    const solve::System s = two_unknowns(5.0, [&](auto x, auto y) {
        return std::vector<expr::Expr>{sqr(x) + x * y - c1, sqr(y) - x * y / 3.0 - c2};
    });
    solve::Search whole(s, {});
    const auto all = whole.run(s.domain);
    REQUIRE(!all.solutions.empty());
    const int found = test::check_same_bits_around(s, all.solutions, {1e-12, 1e-9, 1e-6, 1e-3, 1e-1}, 8, 7);
    CHECK(found == static_cast<int>(all.solutions.size()) * 5 * 8);
}

#if defined(__SSE__) || defined(__x86_64__)
TEST_CASE("a host's floating-point state (DAZ, upward rounding) changes nothing in the search", "[solve][ftz]") {
    const solve::System s = circle_hyperbola();
    solve::Search search(s, {});
    const auto plain = search.run(s.domain);
    const unsigned before = _mm_getcsr();
    std::fesetround(FE_UPWARD);
    _mm_setcsr(_mm_getcsr() | 0x40);  // denormals-are-zero
    const unsigned host = _mm_getcsr();
    const auto hosted = search.run(s.domain);
    const unsigned after = _mm_getcsr();
    const int rounding = std::fegetround();
    std::fesetround(FE_TONEAREST);
    _mm_setcsr(before);
    CHECK(after == host);
    CHECK(rounding == FE_UPWARD);
    REQUIRE(hosted.solutions.size() == plain.solutions.size());
    REQUIRE(plain.solutions.size() == 4);
    for (std::size_t k = 0; k < plain.solutions.size(); ++k) {
        CHECK(hosted.solutions[k].point == plain.solutions[k].point);  // bit for bit
        CHECK(hosted.solutions[k].status == plain.solutions[k].status);
    }
    CHECK(hosted.stats.boxes == plain.stats.boxes);
}
#endif

TEST_CASE("the search ends for any epsilon > 0, at the resolution of doubles", "[solve]") {
    solve::SearchOptions tiny;
    tiny.epsilon = 1e-300;
    // Regular roots: certified as usual.
    const solve::System regular = circle_hyperbola();
    const auto r = solve::Search(regular, tiny).run(regular.domain);
    REQUIRE(r.residual.empty());
    CHECK(r.solutions.size() == 4);
    // A double root (x^2 = 0, y = x) cannot be certified: boxes stop at 16 ulps (around 0, where
    // ulps are tiny, at about 2^-1022), become uncertain, and the run ends.
    const solve::System singular = two_unknowns(1.0, [](auto x, auto y) { return std::vector<expr::Expr>{sqr(x), y - x}; });
    const auto s = solve::Search(singular, tiny).run(singular.domain);
    REQUIRE(s.residual.empty());
    REQUIRE_FALSE(s.solutions.empty());
    for (const auto& sol : s.solutions) {
        CHECK(sol.status == solve::SolutionStatus::Uncertain);
        CHECK(sol.enclosure.contains(std::vector<double>{0.0, 0.0}));
    }
}

TEST_CASE("max_residual is infinite where an equation is not a number, not the others' maximum", "[solve]") {
    // At (+inf, 0), y - 1/2 is -1/2 and x y is inf * 0 = NaN: std::max(r, NaN) keeps r, which
    // would report 1/2.
    const solve::System s =
        two_unknowns(2.0, [](auto x, auto y) { return std::vector<expr::Expr>{y - 0.5, x * y}; });
    expr::Workspace w;
    s.tape.prepare(w);
    CHECK(solve::max_residual(s.tape, {1.0, 0.5}, w) == Approx(0.5));
    CHECK(std::isinf(solve::max_residual(s.tape, {std::numeric_limits<double>::infinity(), 0.0}, w)));
    CHECK(std::isinf(solve::max_residual(s.tape, {std::nan(""), 0.0}, w)));
}
