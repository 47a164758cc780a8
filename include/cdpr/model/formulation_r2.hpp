#pragma once
// Formulation R2 (paper Sec. 3.3): the tensions solved from three of the equilibrium equations
// (10) by Cramer's rule and substituted into the other three, with (5) and (6): 9 equations in
// the pose x1, y1, z1, x2, y2, z2, x3, y3, z3 (canonical frame). Denominators are cleared (why:
// minor_equations.hpp); the tensions are recovered afterwards (lift_to_r1.hpp).
#include <string>
#include <vector>

#include "cdpr/model/canonical_robot.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::model {

// Which three rows give the tensions: Forces, (10a)-(10c), substituted into (10d)-(10f) as
// (11d), (11e), (11f) (the default: measured 2.4-5x faster, docs/performance.md "Formulations"); Paper, the
// paper's (10a), (10d), (10e), substituted into (10b), (10c), (10f) as (11b'), (11c'), (11f').
enum class R2Tensions { Forces, Paper };

// The 9 equations (5a-c), (6a-c) and the three substituted ones over `domain` (9 intervals);
// with `redundant`, R3's (16) and (17) (two more minors of M) for HC4.
solve::System build_r2(const CanonicalRobot& robot, const interval::Box& domain, bool redundant, R2Tensions rows);

// 5a 5b 5c 6a 6b 6c, then 11d 11e 11f (Forces) or 11b 11c 11f (Paper), then with `redundant` 16 17.
std::vector<std::string> r2_equation_names(bool redundant, R2Tensions rows);

// The 9 residuals of R2 at a pose (canonical frame), in double.
std::array<double, 9> r2_residuals(const CanonicalRobot& robot, const double* pose, R2Tensions rows);

}  // namespace cdpr::model
