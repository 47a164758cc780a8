#pragma once
// Formulation R2 (paper Sec. 3.3): the tensions solved from (10a), (10d), (10e) by Cramer's rule
// and substituted into (10b), (10c), (10f), giving (11b'), (11c'), (11f'), with (5) and (6): 9
// equations in the pose x1, y1, z1, x2, y2, z2, x3, y3, z3 (canonical frame). Denominators are
// cleared (why: minor_equations.hpp); the tensions are recovered afterwards (lift_to_r1.hpp).
#include <string>
#include <vector>

#include "cdpr/model/canonical_robot.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::model {

// The 9 equations in the order (5a-c), (6a-c), (11b'), (11c'), (11f') over `domain` (9
// intervals); with `redundant`, R3's (16) and (17) (two more minors of M) for HC4.
solve::System build_r2(const CanonicalRobot& robot, const interval::Box& domain, bool redundant = false);

// 5a 5b 5c 6a 6b 6c 11b 11c 11f, then with `redundant` 16 17.
std::vector<std::string> r2_equation_names(bool redundant);

// The 9 residuals of R2 at a pose (canonical frame), in double.
std::array<double, 9> r2_residuals(const CanonicalRobot& robot, const double* pose);

}  // namespace cdpr::model
