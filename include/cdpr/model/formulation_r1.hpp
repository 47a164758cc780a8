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
//
// `slack` (0, 1, 2; -1: none) builds the two-taut sub-problem of the full problem
// (search.slack_cables): that cable is slack (tension 0, |b_j - a_j| <= rho_j), the other two
// taut. Its tension slot y[9 + slack] holds the slack variable s_j = rho_j^2 - |b_j - a_j|^2 (m^2,
// named slack<j>_sq) instead: the inequality becomes the equation (6_j) + s_j = 0 over
// s_j in [0, rho_j^2], which HC4 narrows and Krawczyk certifies like the others, so the system
// stays square (12 x 12) and every driver, filter and writer keeps its 12 unknowns. The
// equilibrium rows hold the two taut cables only; no redundant equations.
solve::System build_r1(const CanonicalRobot& robot, const interval::Box& domain, bool redundant = false,
                       int slack = -1);

// R1 in homogeneous tensions ("R1h", homogeneous_newton.hpp; not a formulation a config can
// choose): the tension slots hold w_i = tau_i / (1 + tau_1 + tau_2 + tau_3) (tau in units of
// |load|), so every unknown is bounded ([0, 1], with w_1 + w_2 + w_3 <= 1) even without a tension
// cap, and the equilibrium rows are multiplied by w_0 = 1 - w_1 - w_2 - w_3 = 1 / (1 + sum tau)
// > 0: on w_0 > 0 their zeros are those of R1 (tau_i = w_i / w_0). Not quadratic where G is off
// the platform's plane (w_0 times g, which is quadratic in the pose there), so Krawczyk uses its
// slope form on it. Names w1 w2 w3; the equations are named as R1's (no redundant ones).
// `domain`: 12 intervals, w_i within [0, 1].
solve::System build_r1h(const CanonicalRobot& robot, const interval::Box& domain);
// Its 12 residuals at a point (x1..z3, w1..w3), in double.
std::array<double, 12> r1h_residuals(const CanonicalRobot& robot, const double* y);

// The names of the equations of build_r1, in tape order: 5a 5b 5c 6a 6b 6c 10a .. 10f, then, with
// `redundant`, axis23 axis13 axis12 (the moment about the axis through B2 B3, B1 B3, B1 B2).
std::vector<std::string> r1_equation_names(bool redundant);

// The 12 R1 residuals at a canonical-frame point (x1..z3, tau1..tau3; the slack cable's s_j in
// its slot), in double.
std::array<double, 12> r1_residuals(const CanonicalRobot& robot, const double* y, int slack = -1);
// The three redundant moment equations at a point (zero at every equilibrium).
std::array<double, 3> r1_screw_residuals(const CanonicalRobot& robot, const double* y);

}  // namespace cdpr::model
