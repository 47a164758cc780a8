#pragma once
// The box filter of R2 and R3, which have no tension unknowns (filter F1's tension test, paper
// Sec. 4.6), on pose boxes x1 .. z3:
// 1. the tensions within the range searched ([0, tension_max], or [0, +inf) without a cap) that some pose
//    of the box can balance, from the force rows (10a)-(10c) (enclose_tensions); when none can,
//    some tension is certainly negative or above its bound for every pose: the box is discarded;
// 2. (Equilibrium, the default) HC4 of R1's six equilibrium equations (10a)-(10f) over the box
//    times those tensions, which narrows the pose and may prove the box empty. For R2 with the
//    force rows only where det A of those rows may vanish on the box: elsewhere R2's cleared
//    equations are the equilibrium equations (minor_equations.hpp), their extra roots lie where it
//    vanishes, and on the robot population the step there cost more than the boxes it saved
//    (docs/performance.md, "R2's equilibrium step only where the force rows may be singular").
// Sound: an equilibrium with tensions in range, in the box, satisfies both, and skipping step 2
// only keeps more. Where the tension system is singular step 1 narrows nothing, and the box is
// kept unless step 2 empties it.
// Step 2 prunes what the minors of R2 and R3 cannot: with step 1 alone R2 does not finish
// Example 2 (its cleared equations vanish on whole curves where the tension system is singular),
// and R3 takes 6x the boxes there (148,769 instead of 24,185, `bench_formulations
// --tension-filter-only`).
// solver.tension_filter chooses (PoseFilter).
#include <array>
#include <memory>

#include "cdpr/interval/box.hpp"
#include "cdpr/model/canonical_robot.hpp"
#include "cdpr/model/tension_direction_filter.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::model {

enum class PoseFilter { Tensions, Equilibrium };

class PoseBoxFilter {
public:
    // `only_where_singular` (R2 with the force rows): step 2 only on boxes where det A of the force
    // rows may vanish.
    PoseBoxFilter(const CanonicalRobot& robot, const std::array<interval::Interval, 3>& tension_range, PoseFilter kind,
                  bool only_where_singular = false);
    // Narrows the pose box (9 intervals); Empty (or EmptyBeyondCap, tension_filter.hpp) when it
    // holds no equilibrium with tensions in range.
    solve::FilterResult operator()(interval::Box& pose) const;

private:
    struct Equilibrium;  // R1's tape and its HC4 on (10a)-(10f)
    CanonicalRobot robot_;
    std::array<interval::Interval, 3> range_;
    TensionDirectionFilter directions_;  // for a box whose tensions stay unbounded (no cap)
    std::shared_ptr<const Equilibrium> equilibrium_;  // null for PoseFilter::Tensions; shared by copies
    bool only_where_singular_ = false;
    // Whether det A of the force rows may vanish on the pose box (its enclosure holds 0).
    bool forces_may_be_singular(const interval::Box& pose) const;
};

}  // namespace cdpr::model
