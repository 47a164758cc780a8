#pragma once
// Stability of an equilibrium with all cables taut (Carricato and Merlet): the equilibrium is a
// strict local minimum of the load's potential energy among the poses that keep the three cable
// lengths (and, the tensions being strictly positive, among those that do not lengthen any cable)
// when the Hessian of the Lagrangian, restricted to the tangent space of the length
// constraints, is positive definite.
//
// Everything is in the canonical frame (load +Q e_z at G; cable i from a_i to b_i, length rho_i):
//   U(xi)   = -Q z_g(xi)                                   potential of the load (N m)
//   c_i(xi) = |b_i(xi) - a_i| - rho_i                       length constraints (m)
//   L(xi)   = U(xi) + sum_i tau_i c_i(xi)                   tau_i the solution's tensions (N)
// The sign makes dL = 0 the equilibrium of the platform (load + cable forces, forces and
// moments); the gradient is returned so that callers can check it vanishes.
//
// Pose coordinates: the minimal 6-dof rigid motion about the solution,
//   xi = (v, w'),  w = w' / ell,  b_i(xi) = b_i + v + w x r_i + 1/2 w x (w x r_i),  r_i = b_i - b_1
// (exact to second order: the exponential map of a rotation w about B1 plus a translation v),
// the same for G. ell is the platform's largest side max |B_i' - B_j'| (m), so all six
// coordinates are lengths (m), the Hessian is in N/m in every entry and its eigenvalues compare
// with each other and with the tolerance. The reduced Hessian is Z^T H Z with Z (6x3) an
// orthonormal basis (in these scaled coordinates) of the kernel of the 3x6 constraint Jacobian.
// The eigenvalues depend on this metric (rotations about B1 scaled by ell); their signs do not.
// The canonical frame is a rigid motion of the input frame: it changes nothing here.
//
// Status: stable when eig1 > tol, unstable when eig1 < -tol, undecided otherwise, with
//   tol = 1e-9 * max(|H|_F, Q / ell)    (N/m; |H|_F the Frobenius norm of the 6x6 Hessian)
// and undecided as well when some tension is not strictly positive or the constraint Jacobian
// has rank < 3 (then the test does not apply).
//
// With a slack cable (the two-taut sub-problem, formulation_r1.hpp) only the two taut cables
// constrain the pose: the kernel has four dimensions (four free motions) and four eigenvalues;
// the slack cable must be strictly slack (|b_j - a_j| < rho_j), else undecided.
#include <array>
#include <Eigen/Core>
#include <limits>

#include "cdpr/model/canonical_robot.hpp"

namespace cdpr::model {

enum class Stability { Stable, Unstable, Undecided };
const char* to_string(Stability s);

struct StabilityAnalysis {
    Stability status = Stability::Undecided;
    int free_motions = 3;                  // 6 minus the taut cables
    // Of the reduced Hessian, ascending (N/m); the first free_motions are set, the rest NaN.
    std::array<double, 4> eigenvalues{};
    double tolerance = 0.0;                // tol above (N/m)
    double length_scale = 0.0;             // ell (m)
    Eigen::Matrix<double, 6, 1> gradient;  // dL/dxi at the solution (N); zero at an equilibrium
    Eigen::Matrix<double, 6, 6> hessian;   // d2L/dxi2 (N/m)
    Eigen::MatrixXd constraint_jacobian;  // dc_i/dxi of the taut cables (dimensionless), 3 or 2 x 6
    Eigen::MatrixXd tangent_basis;        // Z: orthonormal kernel of the Jacobian, 6 x free_motions
    Eigen::MatrixXd eigenvectors;         // Z times the eigenvectors, columns as eigenvalues
};

// The platform's largest side max |B_i' - B_j'| (m).
double platform_length_scale(const CanonicalRobot& robot);

// `point`: 12 values x1, y1, z1, x2, ..., z3, tau1, tau2, tau3 in the canonical frame (a polished
// solution); `slack` (0..2, -1: none) the slack cable, whose slot is ignored.
StabilityAnalysis analyse_stability(const CanonicalRobot& robot, const double* point, int slack = -1);

}  // namespace cdpr::model
