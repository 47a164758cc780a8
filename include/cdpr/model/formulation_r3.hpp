#pragma once
// Formulation R3 (paper Sec. 3.3, Eqs. 12-17): rank M <= 3 written as three 3x3 minors of the
// moment rows of M, the pole at A1, A2, A3 in turn (Eqs. 15, 16, 17), with (5) and (6): 9
// equations in the pose x1, y1, z1, x2, y2, z2, x3, y3, z3 (canonical frame). They vanish at every
// equilibrium and at some poses that are none; the tensions are recovered afterwards
// (lift_to_r1.hpp).
#include <string>
#include <vector>

#include "cdpr/model/canonical_robot.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::model {

// The 9 equations in the order (5a-c), (6a-c), (15), (16), (17) over `domain` (9 intervals); with
// `redundant`, the paper's R2 equations (11b') and (11c') (two more minors of M, see
// formulation_r2.hpp) for HC4.
solve::System build_r3(const CanonicalRobot& robot, const interval::Box& domain, bool redundant = false);

// 5a 5b 5c 6a 6b 6c 15 16 17, then with `redundant` 11b 11c.
std::vector<std::string> r3_equation_names(bool redundant);

// The 9 residuals of R3 at a pose (canonical frame), in double.
std::array<double, 9> r3_residuals(const CanonicalRobot& robot, const double* pose);

}  // namespace cdpr::model
