// De-duplication and merging rules of the solution list.
#include <catch2/catch.hpp>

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

TEST_CASE("touching uncertain boxes merge into their hull; certified regions absorb them", "[solve]") {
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
