// De-duplication and merging rules of the solution list.
#include <catch2/catch.hpp>

#include "cdpr/solve/krawczyk.hpp"
#include "cdpr/solve/solution_set.hpp"

using namespace cdpr;
using interval::Box;
using interval::Interval;

namespace {
Box box2(double xlo, double xhi, double ylo, double yhi) {
    Box b(2);
    b[0] = {xlo, xhi};
    b[1] = {ylo, yhi};
    return b;
}
solve::Solution certified(double x, double y, double tight, double unique) {
    solve::Solution s;
    s.status = solve::SolutionStatus::Certified;
    s.enclosure = box2(x - tight, x + tight, y - tight, y + tight);
    s.unique_region = box2(x - unique, x + unique, y - unique, y + unique);
    s.point = {x, y};
    return s;
}
solve::Solution uncertain(double xlo, double xhi, double ylo, double yhi) {
    solve::Solution s;
    s.status = solve::SolutionStatus::Uncertain;
    s.enclosure = s.unique_region = box2(xlo, xhi, ylo, yhi);
    s.point = {0.5 * (xlo + xhi), 0.5 * (ylo + yhi)};
    return s;
}
}  // namespace

TEST_CASE("the same certified solution found twice is reported once", "[solve]") {
    solve::SolutionSet set;
    set.add(certified(1.0, 2.0, 1e-12, 1e-3));
    set.add(certified(1.0 + 1e-13, 2.0, 1e-11, 1e-4));  // inside the first one's unique region
    REQUIRE(set.size() == 1);
    CHECK(set.sorted()[0].enclosure.max_width() < 3e-12);  // the tighter enclosure is kept
    set.add(certified(1.5, 2.0, 1e-12, 1e-3));  // a different solution
    CHECK(set.size() == 2);
}

TEST_CASE("touching uncertain boxes merge into their hull, and certified regions absorb them", "[solve]") {
    solve::SolutionSet set;
    set.add(uncertain(0.0, 1.0, 0.0, 1.0));
    set.add(uncertain(1.0, 2.0, 0.5, 1.5));  // touches the first
    set.add(uncertain(5.0, 6.0, 5.0, 6.0));  // apart
    REQUIRE(set.size() == 2);
    const auto all = set.sorted();
    CHECK(all[0].enclosure[0].lo() == 0.0);
    CHECK(all[0].enclosure[0].hi() == 2.0);
    CHECK(all[0].enclosure[1].hi() == 1.5);
    // An uncertain box bridging both merges everything, whatever the order.
    set.add(uncertain(2.0, 5.0, 1.0, 5.0));
    CHECK(set.size() == 1);
    // A certified solution whose unique region holds an uncertain box absorbs it.
    solve::SolutionSet s2;
    s2.add(uncertain(0.9, 1.1, 1.9, 2.1));
    s2.add(certified(1.0, 2.0, 1e-12, 0.5));
    CHECK(s2.size() == 1);
    CHECK(s2.sorted()[0].status == solve::SolutionStatus::Certified);
    s2.add(uncertain(0.95, 1.05, 1.95, 2.05));
    CHECK(s2.size() == 1);
    // One that only overlaps it may hold another solution: it stays.
    s2.add(uncertain(1.4, 1.8, 1.9, 2.1));
    CHECK(s2.size() == 2);
    CHECK(s2.covers(box2(0.8, 1.2, 1.8, 2.2)));
    CHECK_FALSE(s2.covers(box2(0.8, 1.6, 1.8, 2.2)));
}

TEST_CASE("one root reached from two boxes is reported once, and two roots stay two", "[solve]") {
    // Roots of x^2 = 1e-12, y = x: (+-1e-6, +-1e-6). Krawczyk with the interval Jacobian decides.
    expr::Graph g;
    const auto x = expr::variable(g, 0), y = expr::variable(g, 1);
    const expr::Tape t(g, {sqr(x) - 1e-12, y - x}, 2);
    expr::Workspace w;
    t.prepare(w);
    solve::Krawczyk k(t);
    const auto unique = [&](const Box& b) { return k.proves_unique(b, w); };
    // The root (1e-6, 1e-6) from two sides: enclosures that overlap, each only its own unique region.
    solve::Solution left = certified(1e-6, 1e-6, 1e-9, 1e-9), right = left;
    left.enclosure = box2(1e-6 - 3e-9, 1e-6 + 1e-9, 1e-6 - 3e-9, 1e-6 + 1e-9);
    right.enclosure = box2(1e-6 - 1e-9, 1e-6 + 3e-9, 1e-6 - 1e-9, 1e-6 + 3e-9);
    left.unique_region = left.enclosure;
    right.unique_region = right.enclosure;
    right.point = {1e-6 + 1e-10, 1e-6 + 1e-10};
    solve::SolutionSet set;
    set.add(left);
    set.add(right);
    REQUIRE(set.size() == 2);  // neither lies in the other's unique region
    const auto merged = solve::merge_duplicate_roots(set.sorted(), unique);
    REQUIRE(merged.size() == 1);
    CHECK(merged[0].enclosure.contains(std::vector<double>{1e-6, 1e-6}.data()));
    CHECK(merged[0].enclosure.max_width() <= 2e-9 + 1e-15);  // the intersection
    CHECK(k.proves_unique(merged[0].unique_region, w));
    // Two roots in boxes that meet between them (marked certified): the hull holds both, the test
    // fails, and both stay.
    solve::Solution neg = certified(-1e-6, -1e-6, 1e-9, 1e-9), pos = certified(1e-6, 1e-6, 1e-9, 1e-9);
    neg.enclosure = neg.unique_region = box2(-1.5e-6, 1e-7, -1.5e-6, 1e-7);
    pos.enclosure = pos.unique_region = box2(-1e-7, 1.5e-6, -1e-7, 1.5e-6);
    CHECK(solve::merge_duplicate_roots({neg, pos}, unique).size() == 2);
}
