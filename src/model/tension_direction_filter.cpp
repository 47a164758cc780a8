#include "cdpr/model/tension_direction_filter.hpp"

#include <limits>

#include "cdpr/expr/expr.hpp"
#include "cdpr/expr/graph.hpp"
#include "cdpr/expr/tape.hpp"
#include "cdpr/model/filter_hc4_ratio.hpp"
#include "cdpr/solve/hc4_contractor.hpp"
#include "pose_terms.hpp"

namespace cdpr::model {

using expr::Expr;
using interval::Box;
using interval::Interval;

namespace {

constexpr int kVars = 13;  // x1..z3, s1..s3, mu

expr::Tape direction_tape(const CanonicalRobot& r) {
    expr::Graph graph;
    Expr y[kVars];
    for (int i = 0; i < kVars; ++i) y[i] = expr::variable(graph, i);
    auto lift = [&](const auto& c) { return expr::constant(graph, c); };
    const Expr* s = y + 9;
    const Expr& mu = y[12];
    std::vector<Expr> f;
    for (int k = 0; k < 3; ++k) {  // forces
        Expr sum = (y[k] - lift(r.a[0](k))) * s[0];
        for (int i = 1; i < 3; ++i) sum = sum + (y[3 * i + k] - lift(r.a[i](k))) * s[i];
        f.push_back(k == 2 ? sum - mu : sum);
    }
    const auto gb1 = detail::center_of_mass_xy_from_b1<Expr>(r, y, lift);
    const Expr gx = y[0] + gb1[0], gy = y[1] + gb1[1];
    for (int k = 0; k < 3; ++k) {  // moments about the origin A1: (a_i x b_i)_k
        const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        auto moment = [&](int i) { return lift(r.a[i](k1)) * y[3 * i + k2] - lift(r.a[i](k2)) * y[3 * i + k1]; };
        Expr sum = moment(0) * s[0] + moment(1) * s[1] + moment(2) * s[2];
        if (k == 0) sum = sum - mu * gy;
        if (k == 1) sum = sum + mu * gx;
        f.push_back(sum);
    }
    f.push_back(s[0] + s[1] + s[2] - 1.0);
    return expr::Tape(graph, f, kVars);
}

}  // namespace

struct TensionDirectionFilter::Tape {
    expr::Tape tape;
    solve::Hc4Contractor hc4;  // points into `tape`: this struct never moves (held by a shared_ptr)
    explicit Tape(const CanonicalRobot& robot)
        : tape(direction_tape(robot)), hc4(tape, {0, 1, 2, 3, 4, 5, 6}, kFilterHc4Ratio) {}
};

TensionDirectionFilter::TensionDirectionFilter(const CanonicalRobot& robot) : tape_(std::make_shared<const Tape>(robot)) {}

bool TensionDirectionFilter::contract(Box& box, int slack) const {
    thread_local expr::Workspace w;  // one per thread: the filter is const and may be shared
    if (w.v.size() != static_cast<std::size_t>(tape_->tape.num_nodes())) tape_->tape.prepare(w);
    Box y(kVars);
    for (int i = 0; i < 9; ++i) y[i] = box[i];
    for (int i = 9; i < 12; ++i) y[i] = Interval(0.0, i == 9 + slack ? 0.0 : 1.0);
    y[12] = Interval(0.0, std::numeric_limits<double>::infinity());
    int rounds = 0;
    if (!tape_->hc4.contract(y, w, rounds)) return false;
    for (int i = 0; i < 9; ++i) box[i] = y[i];
    return true;
}

}  // namespace cdpr::model
