#include "cdpr/model/pose_filter.hpp"

#include "cdpr/model/filter_hc4_ratio.hpp"
#include "cdpr/model/formulation_r1.hpp"
#include "cdpr/model/tension_filter.hpp"
#include "cdpr/solve/hc4_contractor.hpp"
#include "minor_equations.hpp"

namespace cdpr::model {

using interval::Box;
using interval::Interval;

struct PoseBoxFilter::Equilibrium {
    solve::System r1;
    solve::Hc4Contractor hc4;  // points into r1's tape: this struct never moves (held by a shared_ptr)
    Equilibrium(const CanonicalRobot& robot, const Box& domain)
        : r1(build_r1(robot, domain)), hc4(r1.tape, {6, 7, 8, 9, 10, 11}, kFilterHc4Ratio) {}
};

PoseBoxFilter::PoseBoxFilter(const CanonicalRobot& robot, const std::array<Interval, 3>& tension_range, PoseFilter kind,
                             bool only_where_singular)
    : robot_(robot), range_(tension_range), directions_(robot), only_where_singular_(only_where_singular) {
    if (kind == PoseFilter::Equilibrium) equilibrium_ = std::make_shared<const Equilibrium>(robot, Box(12));
}

bool PoseBoxFilter::forces_may_be_singular(const Box& y) const {
    return detail::force_rows_adjugate<Interval>(robot_, y.begin(), [](double c) { return Interval(c); }).det.contains_zero();
}

solve::FilterResult PoseBoxFilter::operator()(Box& pose) const {
    Box y(12);
    for (int i = 0; i < 9; ++i) y[i] = pose[i];
    for (int i = 0; i < 3; ++i) y[9 + i] = range_[i];
    const solve::FilterResult fit = contract_tensions(robot_, y, {range_[0].hi(), range_[1].hi(), range_[2].hi()});
    if (fit != solve::FilterResult::Kept) return fit;
    if (!y.bounded()) {
        if (!directions_.contract(y)) return solve::FilterResult::Empty;
        for (int i = 0; i < 9; ++i) pose[i] = y[i];
    }
    if (!equilibrium_) return fit;
    if (only_where_singular_ && !forces_may_be_singular(y)) {
        for (int i = 0; i < 9; ++i) pose[i] = y[i];
        return fit;
    }
    // One workspace per thread: the filter is const and may be shared by several searches.
    thread_local expr::Workspace w;
    const expr::Tape& tape = equilibrium_->r1.tape;
    if (w.v.size() != static_cast<std::size_t>(tape.num_nodes())) tape.prepare(w);
    int rounds = 0;
    if (!equilibrium_->hc4.contract(y, w, rounds)) return solve::FilterResult::Empty;
    for (int i = 0; i < 9; ++i) pose[i] = y[i];
    return solve::FilterResult::Kept;
}

}  // namespace cdpr::model
