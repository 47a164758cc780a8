#include "cdpr/model/lift_to_r1.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "cdpr/model/formulation_r1.hpp"
#include "cdpr/model/tension_filter.hpp"
#include "cdpr/model/tension_recovery.hpp"
#include "cdpr/solve/newton_polish.hpp"
#include "cdpr/solve/search.hpp"

namespace cdpr::model {

using interval::Box;
using interval::Interval;
using solve::Solution;
using solve::SolutionStatus;

namespace {

// The certified R1 solution at a certified pose root, or nullopt when the fast path fails.
std::optional<Solution> certify_root(const Solution& s, const CanonicalRobot& robot, const solve::System& r1,
                                     solve::Search& search) {
    std::vector<double> y(s.point.begin(), s.point.end());
    const std::array<double, 3> tau = recover_tensions(robot, y.data());
    y.insert(y.end(), tau.begin(), tau.end());
    expr::Workspace w;
    r1.tape.prepare(w);
    Box region(12);
    for (int i = 0; i < 12; ++i) region[i] = {y[i] - 1e-3 * (1.0 + std::fabs(y[i])), y[i] + 1e-3 * (1.0 + std::fabs(y[i]))};
    solve::newton_polish(r1.tape, region, y, w);
    // All twelve equations must hold (relative to their size: rho^2 for (5), (6), |c| t for (10)).
    const std::array<double, 12> f = r1_residuals(robot, y.data());
    double scale = robot.load;
    for (double rho : robot.rho) scale = std::max(scale, rho * rho);
    for (double v : f)
        if (!(std::fabs(v) <= 1e-9 * scale)) return std::nullopt;
    Box around(12);
    for (int i = 0; i < 12; ++i) {
        const double r = 1e-8 * (1.0 + std::fabs(y[i]));
        around[i] = interval::intersect(Interval(y[i] - r, y[i] + r), r1.domain[i]);
    }
    if (around.is_empty()) return std::nullopt;
    const solve::SearchResult found = search.run(around);
    if (found.solutions.size() != 1 || found.solutions[0].status != SolutionStatus::Certified) return std::nullopt;
    // Newton may have walked to a neighbouring equilibrium: the R1 root is this pose root only
    // when its pose lies in the pose root's unique region (which holds no other pose root).
    const Box& e = found.solutions[0].enclosure;
    for (int i = 0; i < 9; ++i)
        if (!e[i].subset_of(s.unique_region[i])) return std::nullopt;
    return found.solutions[0];
}

}  // namespace

std::optional<std::vector<Solution>> lift_to_r1(const std::vector<Solution>& pose_solutions, const CanonicalRobot& robot,
                                                const solve::System& r1, const solve::SearchOptions& options,
                                                const LiftStop& stop) {
    solve::Search search(r1, options);
    solve::SolutionSet lifted;
    std::uint64_t boxes = 0;
    for (const Solution& s : pose_solutions) {
        if (stop && stop(boxes)) return std::nullopt;
        std::array<Interval, 3> tensions = {r1.domain[9], r1.domain[10], r1.domain[11]};
        if (enclose_tensions(robot, s.enclosure, tensions) != solve::FilterResult::Kept) continue;
        if (s.status == SolutionStatus::Certified)
            if (const std::optional<Solution> c = certify_root(s, robot, r1, search)) {
                lifted.add(*c);
                continue;
            }
        Box sound(12);
        for (int i = 0; i < 9; ++i) sound[i] = interval::intersect(s.enclosure[i], r1.domain[i]);
        for (int i = 0; i < 3; ++i) sound[9 + i] = tensions[i];
        if (sound.is_empty()) continue;
        // The R1 search in pieces, so that a limit or a signal can stop it (depth first, as one run).
        std::vector<Box> todo{sound};
        while (!todo.empty()) {
            if (stop && stop(boxes)) return std::nullopt;
            const Box box = todo.back();
            todo.pop_back();
            solve::SearchResult r = search.run(box, kLiftChunk);
            boxes += r.stats.boxes;
            lifted.add(r.solutions);
            todo.insert(todo.end(), r.residual.begin(), r.residual.end());  // its back is the next box
        }
    }
    return lifted.sorted();
}

}  // namespace cdpr::model
