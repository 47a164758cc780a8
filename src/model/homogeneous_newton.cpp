#include "cdpr/model/homogeneous_newton.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "cdpr/model/filter_hc4_ratio.hpp"
#include "cdpr/model/formulation_r1.hpp"
#include "cdpr/model/tension_filter.hpp"

namespace cdpr::model {

using interval::Box;
using interval::Interval;

namespace {

Box with_unit_w(const Box& pose) {
    Box d(12);
    for (int i = 0; i < 9; ++i) d[i] = pose[i];
    for (int i = 9; i < 12; ++i) d[i] = Interval(0.0, 1.0);
    return d;
}

// HC4 on R1's own selection: (6), (10) and (5), not Newton's rows 5a'-5c' (tape order,
// pose_terms.hpp: 5a' 5b' 5c' 6a 6b 6c 10a .. 10f 5a 5b 5c).
std::vector<int> hc4_equations() {
    std::vector<int> e;
    for (int i = 3; i < 15; ++i) e.push_back(i);
    return e;
}

std::atomic<std::uint64_t> next_id{1};

// w_i over the tension box: w_i = tau_i / (1 + tau_i + others) grows with tau_i and falls with
// the sum of the others, so its bounds are at the corners, each quotient rounded outward.
Interval homogeneous(const Box& b, int i) {
    const Interval& t = b[9 + i];
    Interval others_lo(0.0), others_hi(0.0);
    for (int j = 1; j < 3; ++j) {
        others_lo = others_lo + Interval(b[9 + (i + j) % 3].lo());
        others_hi = others_hi + Interval(b[9 + (i + j) % 3].hi());
    }
    const double lo = t.lo() == 0.0 || !std::isfinite(others_hi.hi())
                          ? 0.0
                          : (Interval(t.lo()) / (Interval(1.0) + Interval(t.lo()) + others_hi)).lo();
    const double hi = !std::isfinite(t.hi()) ? 1.0 : (Interval(t.hi()) / (Interval(1.0) + Interval(t.hi()) + others_lo)).hi();
    return Interval(std::max(lo, 0.0), std::min(hi, 1.0));
}

}  // namespace

HomogeneousNewton::HomogeneousNewton(const CanonicalRobot& robot, const Box& pose)
    : robot_(robot),
      r1h_(build_r1h(robot, with_unit_w(pose))),
      hc4_(r1h_.tape, hc4_equations(), kFilterHc4Ratio),
      newton_(r1h_.tape),
      id_(next_id.fetch_add(1)) {
    for (int i = 0; i < 9; ++i) {
        const double w = pose[i].width();
        inverse_width_[i] = w > 0.0 && std::isfinite(w) ? 1.0 / w : 0.0;
    }
}

bool HomogeneousNewton::applies(const Box& b) const {
    for (int i = 0; i < 9; ++i)
        if (b[i].width() * inverse_width_[i] > kMaxRelativeWidth) return false;
    return true;
}

bool HomogeneousNewton::contract(Box& b) const {
    if (!applies(b)) return true;
    // Each thread's own Krawczyk (its buffers) and workspace, made again when the thread moves on
    // to another problem (the id: a pointer could be that of a destroyed one).
    thread_local std::uint64_t owner = 0;
    thread_local std::optional<solve::Krawczyk> newton;
    thread_local expr::Workspace w;
    if (owner != id_) {
        newton.emplace(newton_);
        r1h_.tape.prepare(w);
        owner = id_;
    }
    Box h = b;
    for (int i = 0; i < 3; ++i) h[9 + i] = homogeneous(b, i);
    if (contract_homogeneous_tensions(robot_, h) != solve::FilterResult::Kept) return false;
    int rounds = 0;
    if (!hc4_.contract(h, w, rounds)) return false;
    if (contract_homogeneous_tensions(robot_, h) != solve::FilterResult::Kept) return false;
    if (newton->step(h, w) == solve::Krawczyk::Outcome::NoSolution) return false;
    if (contract_homogeneous_tensions(robot_, h) != solve::FilterResult::Kept) return false;
    for (int i = 0; i < 9; ++i) b[i] = h[i];
    // tau_i = w_i / w_0 with w_0 = 1 - sum w, at least 1 - sum of the upper bounds and at most
    // 1 - sum of the lower ones.
    const Interval w0_min = Interval(1.0) - (Interval(h[9].hi()) + Interval(h[10].hi()) + Interval(h[11].hi()));
    const Interval w0_max = Interval(1.0) - (Interval(h[9].lo()) + Interval(h[10].lo()) + Interval(h[11].lo()));
    for (int i = 0; i < 3; ++i) {
        const double hi = w0_min.lo() > 0.0 ? (Interval(h[9 + i].hi()) / Interval(w0_min.lo())).hi()
                                            : std::numeric_limits<double>::infinity();
        const double lo = w0_max.hi() > 0.0 ? (Interval(h[9 + i].lo()) / Interval(w0_max.hi())).lo() : 0.0;
        b[9 + i] = interval::intersect(b[9 + i], Interval(std::max(lo, 0.0), hi));
        if (b[9 + i].is_empty()) return false;
    }
    return true;
}

}  // namespace cdpr::model
