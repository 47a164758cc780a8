#pragma once
// The tensions enter the force equations (10a)-(10c) linearly: A(X) t = Q e_z with
// A = [b1 - a1, b2 - a2, b3 - a3] and t_i = tau_i / rho_i. Over a pose box this is an interval
// linear system in t; one preconditioned interval Gauss-Seidel sweep (C = mid(A)^-1) narrows the
// tension intervals to those some pose of the box can balance. Sound: every solution's t solves
// the system for its own pose, which lies in the box. (PERFORMANCE-NOTES: only the three force
// rows pay; the moment rows carry a loose enclosure of g.)
#include <array>

#include "cdpr/interval/box.hpp"
#include "cdpr/model/canonical_robot.hpp"

namespace cdpr::model {

// R1 layout: pose x1..z3 at 0..8, tensions at 9..11. False when no tension fits.
bool contract_tensions(const CanonicalRobot& robot, interval::Box& box);

// Pose layout (R2, R3: x1..z3 at 0..8, no tension unknowns): narrows `tensions` (N, in: the
// range searched, [0, tension_max] by default) to those some pose of the box can balance, by the
// same sweep. False when none can: for every pose of the box some tension would have to lie below
// or above its range. Where mid(A) is singular nothing is narrowed and the box is kept.
bool enclose_tensions(const CanonicalRobot& robot, const interval::Box& pose, std::array<interval::Interval, 3>& tensions);

}  // namespace cdpr::model
