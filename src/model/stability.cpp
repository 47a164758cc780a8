#include "cdpr/model/stability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace cdpr::model {

namespace {

using Mat3 = Eigen::Matrix3d;
using Mat36 = Eigen::Matrix<double, 3, 6>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

Mat3 skew(const Vec3& r) {
    Mat3 m;
    m << 0, -r(2), r(1), r(2), 0, -r(0), -r(1), r(0), 0;
    return m;
}

// d b / d xi for the point b = b1 + r moved rigidly: [I, -[r]x] (unscaled rotation w).
Mat36 motion_jacobian(const Vec3& r) {
    Mat36 j;
    j.leftCols<3>() = Mat3::Identity();
    j.rightCols<3>() = -skew(r);
    return j;
}

// Hessian in w of e . (1/2 w x (w x r)): 1/2 (e r^T + r e^T) - (e . r) I.
Mat3 second_order(const Vec3& e, const Vec3& r) {
    return 0.5 * (e * r.transpose() + r * e.transpose()) - e.dot(r) * Mat3::Identity();
}

}  // namespace

const char* to_string(Stability s) {
    switch (s) {
        case Stability::Stable: return "stable";
        case Stability::Unstable: return "unstable";
        case Stability::Undecided: return "undecided";
    }
    return "undecided";
}

double platform_length_scale(const CanonicalRobot& robot) {
    return std::max({robot.d2.norm(), robot.d3.norm(), (robot.d3 - robot.d2).norm()});
}

StabilityAnalysis analyse_stability(const CanonicalRobot& robot, const double* point, int slack) {
    std::array<Vec3, 3> b;
    for (int i = 0; i < 3; ++i) b[i] = Vec3(point[3 * i], point[3 * i + 1], point[3 * i + 2]);
    const Vec3 g = robot.center_of_mass(b[0], b[1], b[2]);
    const Vec3 ez = Vec3::UnitZ();
    const double Q = robot.load;
    const int constraints = slack >= 0 ? 2 : 3;  // the taut cables' lengths
    const int free = 6 - constraints;

    // Unscaled coordinates (v, w) first.
    Vec6 grad = Vec6::Zero();
    Mat6 hess = Mat6::Zero();
    Eigen::MatrixXd jac(constraints, 6);
    const Mat36 jg = motion_jacobian(g - b[0]);
    grad -= Q * jg.transpose() * ez;
    hess.bottomRightCorner<3, 3>() -= Q * second_order(ez, g - b[0]);
    bool taut = true;
    for (int i = 0, row = 0; i < 3; ++i) {
        if (i == slack) {
            // Strictly slack, or the test does not apply (the cable may start to pull).
            taut = taut && (b[i] - robot.a[i]).norm() < robot.rho[i];
            continue;
        }
        const double tau = point[9 + i];
        taut = taut && tau > 0.0;
        const Vec3 r = b[i] - b[0], w = b[i] - robot.a[i];
        const double n = w.norm();
        const Vec3 u = w / n;
        const Mat36 ji = motion_jacobian(r);
        const Vec6 dc = ji.transpose() * u;
        jac.row(row++) = dc.transpose();
        grad += tau * dc;
        hess += tau * (ji.transpose() * ((Mat3::Identity() - u * u.transpose()) / n) * ji);
        hess.bottomRightCorner<3, 3>() += tau * second_order(u, r);
    }

    // Scale the rotation: w = w' / ell.
    StabilityAnalysis a;
    a.length_scale = platform_length_scale(robot);
    Vec6 t;
    t << 1, 1, 1, 1 / a.length_scale, 1 / a.length_scale, 1 / a.length_scale;
    a.gradient = t.asDiagonal() * grad;
    a.hessian = t.asDiagonal() * hess * t.asDiagonal();
    a.hessian = 0.5 * (a.hessian + a.hessian.transpose()).eval();
    a.constraint_jacobian = jac * t.asDiagonal();

    // Orthonormal kernel of the constraint Jacobian: the last `free` right singular vectors.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a.constraint_jacobian, Eigen::ComputeFullV);
    const auto& sv = svd.singularValues();
    const bool full_rank = sv(constraints - 1) > 1e-10 * sv(0);
    a.free_motions = free;
    a.tangent_basis = svd.matrixV().rightCols(free);
    Eigen::MatrixXd reduced = a.tangent_basis.transpose() * a.hessian * a.tangent_basis;
    reduced = 0.5 * (reduced + reduced.transpose()).eval();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(reduced);
    a.eigenvalues.fill(std::numeric_limits<double>::quiet_NaN());
    for (int k = 0; k < free; ++k) a.eigenvalues[k] = eig.eigenvalues()(k);
    a.eigenvectors = a.tangent_basis * eig.eigenvectors();

    a.tolerance = 1e-9 * std::max(a.hessian.norm(), Q / a.length_scale);
    if (!taut || !full_rank || !std::isfinite(a.eigenvalues[0]))
        a.status = Stability::Undecided;
    else if (a.eigenvalues[0] > a.tolerance)
        a.status = Stability::Stable;
    else if (a.eigenvalues[0] < -a.tolerance)
        a.status = Stability::Unstable;
    else
        a.status = Stability::Undecided;
    return a;
}

}  // namespace cdpr::model
