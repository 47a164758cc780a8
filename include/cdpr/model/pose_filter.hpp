#pragma once
// The box filter of R2 and R3, which have no tension unknowns (filter F1's tension test, paper
// Sec. 4.6), on pose boxes x1 .. z3:
// 1. the tensions within the range searched ([0, tension_max], or [0, +inf) without a cap) that some pose
//    of the box can balance, from the force rows (10a)-(10c) (enclose_tensions); when none can,
//    some tension is certainly negative or above its bound for every pose: the box is discarded;
// 2. (Equilibrium, the default) HC4 of R1's six equilibrium equations (10a)-(10f) over the box
//    times those tensions, which narrows the pose and may prove the box empty.
// Sound: an equilibrium with tensions in range, in the box, satisfies both. Where the tension
// system is singular step 1 narrows nothing, and the box is kept unless step 2 empties it.
// Step 2 costs about 40 % more per box and prunes what the minors of R2 and R3 cannot (docs/performance.md
// "Formulations"): on Example 2, R3 494,119 -> 44,607 boxes, and R2, which with step 1 alone does
// not finish (its cleared equations vanish on whole curves where the tension system is
// singular), 54,615; on Example 1 it saves few boxes (R3 356,895 -> 330,903) and costs 0.5-0.7 s.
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
    PoseBoxFilter(const CanonicalRobot& robot, const std::array<interval::Interval, 3>& tension_range, PoseFilter kind);
    // Narrows the pose box (9 intervals); Empty (or EmptyBeyondCap, tension_filter.hpp) when it
    // holds no equilibrium with tensions in range.
    solve::FilterResult operator()(interval::Box& pose) const;

private:
    struct Equilibrium;  // R1's tape and its HC4 on (10a)-(10f)
    CanonicalRobot robot_;
    std::array<interval::Interval, 3> range_;
    TensionDirectionFilter directions_;  // for a box whose tensions stay unbounded (no cap)
    std::shared_ptr<const Equilibrium> equilibrium_;  // null for PoseFilter::Tensions; shared by copies
};

}  // namespace cdpr::model
