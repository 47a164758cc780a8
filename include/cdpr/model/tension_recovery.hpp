#pragma once
// The tensions at a pose found without them (R2, R3), in double precision: the least-squares
// solution t of all six equilibrium equations (10a)-(10f), [b_i - a_i; a_i x b_i] t = Q [e_z; g x e_z],
// tau_i = rho_i t_i (Eigen, column-pivoting QR). At an equilibrium whose six-row system has full
// rank it is the exact solution, also where three of the rows alone are singular; at a pose that
// is no equilibrium the R1 residuals of the result say so.
#include <array>

#include "cdpr/model/canonical_robot.hpp"

namespace cdpr::model {

// `pose`: x1, y1, z1, ..., z3 in the canonical frame. Returns tau1, tau2, tau3 in its units
// (of |load|: the canonical load is 1).
std::array<double, 3> recover_tensions(const CanonicalRobot& robot, const double* pose);

}  // namespace cdpr::model
