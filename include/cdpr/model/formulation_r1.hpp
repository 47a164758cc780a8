#pragma once
// Formulation R1 (paper Sec. 3.3): the rigid-body constraints (5), the cable-length constraints
// (6) and the six equilibrium equations (10a)-(10f), written for any base points in the
// canonical frame; unknowns x1, y1, z1, x2, y2, z2, x3, y3, z3, tau1, tau2, tau3.
#include "cdpr/model/canonical_robot.hpp"
#include "cdpr/solve/system.hpp"

#include <string>
#include <vector>

namespace cdpr::model {

// Builds the 12 equations in the order (5a-c), (6a-c), (10a-f) into a System over `domain`;
// with `redundant`, three more (moments about the axes b2b3, b1b3, b1b2, each isolating one
// tension) that HC4 uses and Newton does not.
solve::System build_r1(const CanonicalRobot& robot, const interval::Box& domain, bool redundant = false);

// The names of the equations of build_r1, in tape order: 5a 5b 5c 6a 6b 6c 10a .. 10f, then, with
// `redundant`, axis23 axis13 axis12 (the moment about the axis through B2 B3, B1 B3, B1 B2).
std::vector<std::string> r1_equation_names(bool redundant);

// The 12 R1 residuals at a canonical-frame point (x1..z3, tau1..tau3), in double.
std::array<double, 12> r1_residuals(const CanonicalRobot& robot, const double* y);
// The three redundant moment equations at a point (zero at every equilibrium).
std::array<double, 3> r1_screw_residuals(const CanonicalRobot& robot, const double* y);

}  // namespace cdpr::model
