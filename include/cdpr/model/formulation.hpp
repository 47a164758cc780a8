#pragma once
// The three equation sets of the paper (Sec. 3.3): R1 (pose and tensions, 12 unknowns), R2 and
// R3 (the tensions eliminated, 9 pose unknowns), and the System each builds.
#include <string>
#include <vector>

#include "cdpr/model/canonical_robot.hpp"
#include "cdpr/model/formulation_r2.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::model {

enum class Formulation { R1, R2, R3 };

const char* to_string(Formulation f);
bool parse_formulation(const std::string& s, Formulation& out);

// The formulation's equations over `domain` (12 intervals for R1, the 9 pose ones for R2 and
// R3); with `redundant`, the extra equations HC4 uses and Newton does not (see each
// formulation's header). `r2`: which rows give R2's tensions (ignored by R1 and R3).
solve::System build_system(Formulation f, const CanonicalRobot& robot, const interval::Box& domain, bool redundant,
                           R2Tensions r2);

// The names of the equations of build_system, in tape order (the names the config uses).
std::vector<std::string> equation_names(Formulation f, bool redundant, R2Tensions r2);

// The equations HC4 revises when the config names none: all of R1's; for R2 and R3 only (5) and
// (6), measured fastest (docs/performance.md "Formulations"): HC4 on the degree 4-5 minors prunes almost
// nothing, as the paper found (Sec. 4.6); Newton uses them. With `redundant`, also the
// redundant equations (they are there for HC4).
std::vector<std::string> default_hc4_equations(Formulation f, bool redundant, R2Tensions r2);

}  // namespace cdpr::model
