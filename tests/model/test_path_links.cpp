// Links along a path (model/path_links.hpp): a segment's equations enclose those of every length
// triple between its ends; the links proved on a path of Example 2 are the branches that Newton
// continuation in small steps follows; no link is proved between two branches; and branches.csv's
// rules (appears and vanishes only where proved, else unmatched).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "cdpr/interval/fp_state.hpp"
#include "cdpr/io/branches_csv.hpp"
#include "cdpr/model/input_frame_check.hpp"
#include "cdpr/model/path_links.hpp"
#include "cdpr/solve/newton_polish.hpp"
#include "paper_examples.hpp"
#include "solve_and_report.hpp"

using namespace cdpr;
using interval::Box;
using interval::Interval;

namespace {

model::Instance example2_at(std::array<double, 3> lengths) {
    model::Instance in = test::paper_example(2).instance;
    in.lengths = lengths;
    return in;
}

// The box searched on the paper's Example 2: tensions in [0, 2] N, the pose unbounded.
Box searched_box() {
    Box b(12);
    for (int i = 0; i < 12; ++i) b[i] = i < 9 ? Interval::entire() : Interval(0.0, 2.0);
    return b;
}

// Newton continuation in `steps` steps from x at `from` to `to`'s lengths (doubles only); the
// least and the largest tension on the way.
std::vector<double> continued(const model::Instance& from, const model::Instance& to, std::vector<double> x, int steps,
                              double* least = nullptr, double* largest = nullptr) {
    double lo = 1e300, hi = -1e300;
    for (int s = 1; s <= steps; ++s) {
        model::Instance at = from;
        for (int i = 0; i < 3; ++i) at.lengths[i] = from.lengths[i] + (to.lengths[i] - from.lengths[i]) * s / steps;
        const model::InputFrameCheck check(at);
        expr::Workspace w;
        check.tape().prepare(w);
        Box region(12);
        for (int i = 0; i < 12; ++i) region[i] = {x[i] - 1.0, x[i] + 1.0};
        solve::newton_polish(check.tape(), region, x, w, 30);
        for (int i = 9; i < 12; ++i) lo = std::min(lo, x[i]), hi = std::max(hi, x[i]);
    }
    if (least) *least = lo;
    if (largest) *largest = hi;
    return x;
}

double distance(const std::vector<double>& x, const std::array<double, 12>& y) {
    double d = 0.0;
    for (int i = 0; i < 12; ++i) d = std::max(d, std::fabs(x[i] - y[i]));
    return d;
}

}  // namespace

TEST_CASE("a segment's equations enclose those of every length triple between its ends", "[model]") {
    const interval::ScopedFpState fp;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> length(6.0, 13.0), coordinate(-5.0, 10.0), t(0.0, 1.0);
    for (int trial = 0; trial < 40; ++trial) {
        const model::Instance a = example2_at({length(rng), length(rng), length(rng)});
        const model::Instance b = example2_at({length(rng), length(rng), length(rng)});
        const int slack = trial % 4 - 1;
        const model::InputFrameCheck segment(a, b, slack);
        Box x(12);
        for (int i = 0; i < 12; ++i) {
            const double c = coordinate(rng);
            x[i] = trial % 2 ? Interval(c) : Interval(c, c + 0.01);
        }
        expr::Workspace ws, wp;
        segment.tape().prepare(ws);
        std::vector<Interval> fs(15), fp_(15);
        segment.tape().eval(x, fs.data(), ws);
        for (const double s : {0.0, t(rng), t(rng), 1.0}) {
            model::Instance p = a;
            for (int i = 0; i < 3; ++i) p.lengths[i] = a.lengths[i] + s * (b.lengths[i] - a.lengths[i]);
            const model::InputFrameCheck thin(p, slack);
            thin.tape().prepare(wp);
            thin.tape().eval(x, fp_.data(), wp);
            for (int e = 0; e < segment.tape().num_vars(); ++e) {
                INFO("trial " << trial << " equation " << e << " at t = " << s);
                CHECK(fs[e].lo() <= fp_[e].lo());
                CHECK(fp_[e].hi() <= fs[e].hi());
            }
        }
    }
}

TEST_CASE("links proved along a path of Example 2 are the branches Newton continuation follows", "[model]") {
    std::vector<model::Instance> path;
    std::vector<std::vector<model::ReportedSolution>> solutions;
    for (int k = 0; k <= 5; ++k) {
        path.push_back(example2_at({7.0 + 0.1 * k, 10.0, 9.5}));
        model::ProblemSpec spec = test::paper_example(2);
        spec.instance = path.back();
        solutions.push_back(test::solve_and_report(spec).solutions);
    }
    std::size_t links = 0, staying = 0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        const model::SegmentLinks l = model::link_segment(path[k], solutions[k], path[k + 1], solutions[k + 1], searched_box());
        REQUIRE(l.next.size() == solutions[k].size());
        REQUIRE(l.previous.size() == solutions[k + 1].size());
        for (std::size_t i = 0; i < l.next.size(); ++i) {
            if (l.next[i] < 0) continue;
            ++links;
            const std::size_t j = static_cast<std::size_t>(l.next[i]);
            CHECK(l.previous[j] == static_cast<int>(i));
            const auto& p = solutions[k][i].point;
            double least = 0.0, largest = 0.0;
            const std::vector<double> end = continued(path[k], path[k + 1], {p.begin(), p.end()}, 40, &least, &largest);
            INFO("segment " << k << ": solution " << i << " -> " << j);
            CHECK(distance(end, solutions[k + 1][j].point) < 1e-6);
            // A link that stays: the tensions on the way are within [0, 2] N.
            staying += l.stays[i];
            if (l.stays[i]) CHECK((least >= 0.0 && largest <= 2.0));
            for (std::size_t other = 0; other < solutions[k + 1].size(); ++other)
                if (other != j) CHECK(distance(end, solutions[k + 1][other].point) > 1e-3);
            // Two branches are never linked: the solution with each other one alone.
            for (std::size_t other = 0; other < solutions[k + 1].size(); ++other) {
                if (other == j) continue;
                const model::SegmentLinks wrong =
                    model::link_segment(path[k], {solutions[k][i]}, path[k + 1], {solutions[k + 1][other]}, searched_box());
                CHECK(wrong.next[0] == -1);
            }
        }
        // Where the count stays, every solution continues (a path this fine needs no guess).
        if (solutions[k].size() == solutions[k + 1].size())
            for (int n : l.next) CHECK(n >= 0);
    }
    CHECK(links >= 25);
    CHECK(staying >= links - 2);  // all but those near a tension of 0 or the cap
}

TEST_CASE("branch rows: appears and vanishes only where the links prove them, else unmatched", "[model]") {
    model::ReportedSolution c;
    c.status = solve::SolutionStatus::Certified;
    c.stability = model::Stability::Stable;
    model::ReportedSolution u = c;
    u.status = solve::SolutionStatus::Uncertain;
    model::ReportedSolution flip = c;
    flip.stability = model::Stability::Unstable;
    // Instance 0: two solutions; 1: three (the third appears); 2: two (the second vanished before).
    std::vector<std::vector<model::ReportedSolution>> s = {{c, c}, {c, flip, c}, {c, c}};
    std::vector<model::SegmentLinks> links = {{{0, 1}, {0, 1, -1}, {true, false}}, {{0, -1, 1}, {0, 2}, {true, false, true}}};
    io::PathSummary sum;
    std::vector<io::BranchRow> rows = io::branch_rows(s, links, {true, true, true}, sum);
    REQUIRE(rows.size() == 7);
    CHECK(rows[0].previous.empty());
    CHECK(rows[0].next == "1");
    CHECK(rows[0].stays == "1");
    CHECK(rows[1].stays == "0");
    CHECK(rows[3].stays.empty());  // no link
    CHECK(rows[1].change == "stability");  // stable -> unstable along the link
    CHECK(rows[4].previous == "appears");
    CHECK(rows[3].next == "vanishes");
    CHECK(rows[6].previous == "3");
    CHECK(rows[6].branch == rows[4].branch);
    CHECK(rows[2].branch == 1);
    CHECK(sum.branches == 3);
    CHECK(sum.links == 4);
    CHECK(sum.links_staying == 3);
    CHECK(sum.appears == 1);
    CHECK(sum.vanishes == 1);
    CHECK(sum.unmatched == 0);
    CHECK(sum.stability_changes == 1);
    // An incomplete instance, or an uncertain solution on either side: nothing is proved to end.
    // So does a solution straddling a bound (it may lie outside, or be listed once for two searches).
    for (int variant = 0; variant < 3; ++variant) {
        std::vector<std::vector<model::ReportedSolution>> t = s;
        std::vector<model::SegmentLinks> l = links;
        std::vector<bool> complete = {true, true, true};
        if (variant == 0) complete[2] = false;
        else if (variant == 1) t[2].push_back(u), l[1].previous.push_back(-1);
        else t[2][0].boundary = "tau3>=0;slack3>=0";
        INFO("variant " << variant);
        rows = io::branch_rows(t, l, complete, sum);
        CHECK(rows[3].next == "unmatched");
        CHECK(rows[4].previous == "appears");  // segment 0 is still proved
        CHECK(sum.vanishes == 0);
    }
}

TEST_CASE("two-taut solutions are linked too, each to its nearest on the next point", "[model]") {
    std::vector<model::Instance> path;
    std::vector<std::vector<model::ReportedSolution>> solutions;
    for (int k = 0; k <= 3; ++k) {
        path.push_back(example2_at({7.5 + 0.02 * k, 10.0, 9.5}));
        solutions.emplace_back();
        for (int slack = 0; slack < 3; ++slack) {
            model::ProblemSpec spec = test::paper_example(2);
            spec.instance = path.back();
            spec.slack_cable = slack;
            for (const model::ReportedSolution& s : test::solve_and_report(spec).solutions) solutions.back().push_back(s);
        }
    }
    REQUIRE(solutions[0].size() >= 6);
    std::size_t links = 0, inside = 0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        const model::SegmentLinks l = model::link_segment(path[k], solutions[k], path[k + 1], solutions[k + 1], searched_box());
        for (std::size_t i = 0; i < l.next.size(); ++i) {
            inside += solutions[k][i].boundary.empty();
            INFO("segment " << k << " solution " << i << " (slack cable " << solutions[k][i].slack_cable + 1 << ")");
            // On a bound (here the platform hanging on one cable, a tension 0): the proof may fail.
            if (!solutions[k][i].boundary.empty()) continue;
            REQUIRE(l.next[i] >= 0);  // 2 cm steps: every one continues
            ++links;
            const model::ReportedSolution& there = solutions[k + 1][static_cast<std::size_t>(l.next[i])];
            CHECK(there.slack_cable == solutions[k][i].slack_cable);
            const std::vector<double> p(solutions[k][i].point.begin(), solutions[k][i].point.end());
            for (const model::ReportedSolution& other : solutions[k + 1])
                if (&other != &there) CHECK(distance(p, other.point) > distance(p, there.point));
        }
    }
    CHECK(links == inside);
    CHECK(links >= 12);
}
