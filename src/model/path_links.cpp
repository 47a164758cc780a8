#include "cdpr/model/path_links.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <tuple>

#include "cdpr/interval/fp_state.hpp"
#include "cdpr/interval/tight_ops.hpp"
#include "cdpr/model/input_frame_check.hpp"
#include "cdpr/solve/newton_polish.hpp"

namespace cdpr::model {

using interval::Box;
using interval::Interval;

namespace {

// A solution as the segment's equations see it: its enclosure and point, and for a two-taut one
// the slack variable s_j = rho_j^2 - |b_j - A_j|^2 in its slot (the report puts the slack
// cable's tension, 0, there), enclosed over the enclosure of b_j.
struct Linkable {
    Box box = Box(kUnknowns);
    std::vector<double> point = std::vector<double>(kUnknowns);
};

Linkable linkable(const Instance& in, const ReportedSolution& s) {
    Linkable out;
    for (int i = 0; i < kUnknowns; ++i) out.box[i] = s.enclosure[i], out.point[i] = s.point[i];
    const int j = s.slack_cable;
    if (j >= 0) {
        Interval gap = interval::tight_sqr(in.lengths[j]);
        double at = in.lengths[j] * in.lengths[j];
        for (int k = 0; k < 3; ++k) {
            gap = gap - sqr(s.enclosure[3 * j + k] - Interval(in.robot.base[j](k)));
            at -= (s.point[3 * j + k] - in.robot.base[j](k)) * (s.point[3 * j + k] - in.robot.base[j](k));
        }
        out.box[9 + j] = gap;
        out.point[9 + j] = at;
    }
    return out;
}

// The hull of two boxes, widened on each side by `share` of its largest width plus a little: the
// roots of the segment spread in every coordinate, not only in those that differ at its ends.
Box widened_hull(const Box& a, const Box& b, double share) {
    Box x(kUnknowns);
    double widest = 0.0;
    for (int i = 0; i < kUnknowns; ++i) widest = std::max(widest, interval::hull(a[i], b[i]).width());
    for (int i = 0; i < kUnknowns; ++i) {
        const Interval h = interval::hull(a[i], b[i]);
        const double r = share * widest + 1e-9 * (1.0 + std::fabs(h.mid()));
        x[i] = {interval::down(h.lo() - r), interval::up(h.hi() + r)};
    }
    return x;
}

// Where a proof's box must lie for the root to stay in the searched set: `searched`, with a
// slack cable's slot s_j >= 0 in place of its tension.
Box stay_bounds(const Box& searched, int slack) {
    Box b = searched;
    if (slack >= 0) b[9 + slack] = Interval(0.0, std::numeric_limits<double>::infinity());
    return b;
}

bool within(const Box& x, const Box& bounds) {
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!(bounds[i].lo() <= x[i].lo() && x[i].hi() <= bounds[i].hi())) return false;
    return true;
}

// Krawczyk's test on boxes grown from the hull of the two enclosures (epsilon-inflation);
// `stays` becomes false when the proved box leaves `bounds`.
bool proved_directly(const InputFrameCheck& segment, const Box& a, const Box& b, const Box& bounds, bool& stays) {
    const std::optional<Box> x = segment.proves_unique_around(widened_hull(a, b, 0.0));
    if (x && !within(*x, bounds)) stays = false;
    return x.has_value();
}

Instance at_lengths(const Instance& in, const std::array<double, 3>& lengths) {
    Instance out = in;
    out.lengths = lengths;
    return out;
}

// The root at the middle triple of the segment near the middle of the two ends, certified.
std::optional<std::pair<Box, std::vector<double>>> middle_root(const Instance& middle, int slack, const Box& a,
                                                                const std::vector<double>& pa, const Box& b,
                                                                const std::vector<double>& pb) {
    const InputFrameCheck check(middle, slack);
    std::vector<double> x(kUnknowns);
    for (int i = 0; i < kUnknowns; ++i) x[i] = 0.5 * (pa[i] + pb[i]);
    expr::Workspace w;
    check.tape().prepare(w);
    solve::newton_polish(check.tape(), widened_hull(a, b, 0.5), x, w, 30);
    Box around(kUnknowns);
    for (int i = 0; i < kUnknowns; ++i) around[i] = Interval(x[i]);
    std::optional<Box> proved = check.verify(around);
    if (!proved) return std::nullopt;
    return std::make_pair(*proved, x);
}

// `x` moved `steps` doubles towards `towards` (not at all when equal).
double nudged(double x, double towards, int steps) {
    for (int k = 0; k < steps && x != towards; ++k) x = std::nextafter(x, towards);
    return x;
}

// A piece of the straight segment between two triples: it lies in the box between `lo` and `hi`
// (the triples whose constants the piece's equations hold), and roots are certified in `a` at
// `la` and in `b` at `lb`, both in that box. Proved whole, or cut at the middle triple of la and
// lb: that double is within an ulp or so of the segment's true point, so each half's box reaches
// 4 doubles past it and the two halves cover the segment, not a path bent by rounding.
bool linked(const Instance& base, const std::array<double, 3>& lo, const std::array<double, 3>& hi,
            const std::array<double, 3>& la, const Box& a, const std::vector<double>& pa,
            const std::array<double, 3>& lb, const Box& b, const std::vector<double>& pb, int slack, int cuts_left,
            const Box& bounds, bool& stays) {
    if (proved_directly(InputFrameCheck(at_lengths(base, lo), at_lengths(base, hi), slack), a, b, bounds, stays)) return true;
    if (cuts_left == 0) return false;
    std::array<double, 3> mid, first_end, second_start;
    for (int i = 0; i < 3; ++i) {
        mid[i] = 0.5 * (la[i] + lb[i]);
        first_end[i] = nudged(mid[i], lb[i], 4);
        second_start[i] = nudged(mid[i], la[i], 4);
    }
    const auto m = middle_root(at_lengths(base, mid), slack, a, pa, b, pb);
    return m && linked(base, lo, first_end, la, a, pa, mid, m->first, m->second, slack, cuts_left - 1, bounds, stays) &&
           linked(base, second_start, hi, mid, m->first, m->second, lb, b, pb, slack, cuts_left - 1, bounds, stays);
}

}  // namespace

SegmentLinks link_segment(const Instance& from, const std::vector<ReportedSolution>& a, const Instance& to,
                          const std::vector<ReportedSolution>& b, const Box& searched) {
    const interval::ScopedFpState fp;
    SegmentLinks out{std::vector<int>(a.size(), -1), std::vector<int>(b.size(), -1), std::vector<bool>(a.size(), false)};
    // Candidate pairs, nearest first (largest coordinate difference of the points).
    std::vector<std::tuple<double, int, int>> pairs;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (std::size_t j = 0; j < b.size(); ++j) {
            if (a[i].status != solve::SolutionStatus::Certified || b[j].status != solve::SolutionStatus::Certified ||
                a[i].slack_cable != b[j].slack_cable)
                continue;
            double d = 0.0;
            for (int k = 0; k < kUnknowns; ++k) d = std::max(d, std::fabs(a[i].point[k] - b[j].point[k]));
            pairs.emplace_back(d, static_cast<int>(i), static_cast<int>(j));
        }
    std::sort(pairs.begin(), pairs.end());
    std::vector<Linkable> la, lb;
    for (const ReportedSolution& s : a) la.push_back(linkable(from, s));
    for (const ReportedSolution& s : b) lb.push_back(linkable(to, s));
    std::map<int, std::unique_ptr<InputFrameCheck>> segment;  // per taut set
    // First the whole segment for every pair; then, for a solution still without a link, the
    // segment cut in pieces, nearest partners first, at most kCutTries times per solution.
    for (const auto& [d, i, j] : pairs) {
        if (out.next[i] >= 0 || out.previous[j] >= 0) continue;
        std::unique_ptr<InputFrameCheck>& check = segment[a[i].slack_cable];
        if (!check) check = std::make_unique<InputFrameCheck>(from, to, a[i].slack_cable);
        bool stays = true;
        if (proved_directly(*check, la[i].box, lb[j].box, stay_bounds(searched, a[i].slack_cable), stays))
            out.next[i] = j, out.previous[j] = i, out.stays[i] = stays;
    }
    constexpr int kCutTries = 2;
    std::vector<int> tries_a(a.size(), 0), tries_b(b.size(), 0);
    for (const auto& [d, i, j] : pairs) {
        if (out.next[i] >= 0 || out.previous[j] >= 0 || tries_a[i] >= kCutTries || tries_b[j] >= kCutTries) continue;
        ++tries_a[i], ++tries_b[j];
        bool stays = true;
        if (linked(from, from.lengths, to.lengths, from.lengths, la[i].box, la[i].point, to.lengths, lb[j].box, lb[j].point,
                   a[i].slack_cable, kMaxLinkCuts, stay_bounds(searched, a[i].slack_cable), stays))
            out.next[i] = j, out.previous[j] = i, out.stays[i] = stays;
    }
    return out;
}

}  // namespace cdpr::model
