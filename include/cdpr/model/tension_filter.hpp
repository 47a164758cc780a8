#pragma once
// The tensions enter the force equations (10a)-(10c) linearly: A(X) t = Q e_z with
// A = [b1 - a1, b2 - a2, b3 - a3] and t_i = tau_i / rho_i. Over a pose box this is an interval
// linear system in t; one preconditioned interval Gauss-Seidel sweep (C = mid(A)^-1) narrows the
// tension intervals to those some pose of the box can balance. Sound: every solution's t solves
// the system for its own pose, which lies in the box. (PERFORMANCE-NOTES: only the three force
// rows pay; the moment rows carry a loose enclosure of g.)
// Unbounded tensions (no search.tension_max) are first bounded from the system itself: every
// solution satisfies t = C b + (I - C A) t, so ||t|| <= ||C b|| / (1 - beta) when
// beta >= ||I - C A|| (infinity norm) is below 1. Where it is not (the pose box is too wide, or
// the tension system singular on it), a tension may stay unbounded.
#include <array>

#include "cdpr/interval/box.hpp"
#include "cdpr/model/canonical_robot.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::model {

enum class TensionRows { Forces, All };  // (10a)-(10c), or all six equilibrium rows (10a)-(10f)

// A bound r >= |tau_i / rho_i| (canonical units) for every equilibrium whose pose lies in the box
// (x1..z3 at 0..8), from the force rows or from all six rows (where the force rows are
// singular, e.g. three cables in one plane, the moments still fix the tensions); +inf when the
// rows are not regular enough over the box.
double equilibrium_tension_bound(const CanonicalRobot& robot, const interval::Box& pose, TensionRows rows);

// R1 layout: pose x1..z3 at 0..8, tensions at 9..11, narrowed in place. Kept: the tensions some
// pose of the box can balance; Empty: none in range; EmptyBeyondCap: none, and only because of
// `cap` (the upper bound of each tension searched, canonical units, +inf: none): without it,
// some tension would be above its cap for every pose of the box.
solve::FilterResult contract_tensions(const CanonicalRobot& robot, interval::Box& box, const std::array<double, 3>& cap);

// The two-taut sub-problem with cable `slack` slack (R1 layout; its slot holds the slack
// variable and is left alone): the two taut tensions from the force rows, preconditioned by the
// pseudo-inverse of the 3 x 2 midpoint matrix (the slack cable plays no part: its direction over
// a box inside its ball may be anything), bounded first when unbounded as above, then one
// Gauss-Seidel sweep. Kept with nothing narrowed where the two cables are parallel over the box.
solve::FilterResult contract_two_tensions(const CanonicalRobot& robot, interval::Box& box, const std::array<double, 3>& cap,
                                          int slack);

// R1h layout (formulation_r1.hpp: w_i = tau_i / (1 + sum tau) at 9..11): w_1 + w_2 + w_3 <= 1,
// then one Gauss-Seidel sweep on the force rows multiplied by w_0 = 1 - sum w, linear in w.
solve::FilterResult contract_homogeneous_tensions(const CanonicalRobot& robot, interval::Box& box);

// Pose layout (R2, R3: x1..z3 at 0..8, no tension unknowns): narrows `tensions` (in: the
// range searched) to those some pose of the box can balance, by the same sweep. Where mid(A) is
// singular nothing is narrowed and the box is kept.
solve::FilterResult enclose_tensions(const CanonicalRobot& robot, const interval::Box& pose, std::array<interval::Interval, 3>& tensions);

}  // namespace cdpr::model
