#pragma once
// Without a cap the tensions of a wide pose box are unbounded (tension_filter.hpp bounds them only
// where the equilibrium rows are regular over the box), and the equilibrium equations (10) with
// unbounded tensions prune nothing. Divided by t1 + t2 + t3 (every t_i >= 0, not all 0: the
// cables hold the load) they read, in the tension directions s_i = t_i / (t1 + t2 + t3) and
// mu = Q / (t1 + t2 + t3) > 0,
//   sum_i s_i (b_i - a_i) = mu e_z,   sum_i s_i (a_i x b_i) = mu (g_y, -g_x, 0),   s1 + s2 + s3 = 1,
// with s on the simplex whatever the tensions: HC4 on these narrows the pose, or proves that no
// equilibrium with any tensions lies in the box. Sound: every equilibrium's (s, mu) solves them.
#include <memory>

#include "cdpr/interval/box.hpp"
#include "cdpr/model/canonical_robot.hpp"

namespace cdpr::model {

class TensionDirectionFilter {
public:
    explicit TensionDirectionFilter(const CanonicalRobot& robot);
    // Narrows the pose (the first 9 intervals of `box`, x1..z3); false when no equilibrium with
    // non-negative tensions has its pose in it. `slack` (0..2, -1: none): that cable's tension
    // is 0 (a two-taut sub-problem: s_slack = 0). Safe to share between threads.
    bool contract(interval::Box& box, int slack = -1) const;

private:
    struct Tape;  // the seven equations over x1..z3, s1..s3, mu, and their HC4
    std::shared_ptr<const Tape> tape_;
};

}  // namespace cdpr::model
