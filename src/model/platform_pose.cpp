#include "cdpr/model/platform_pose.hpp"

#include <cmath>

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace cdpr::model {

namespace {

// Columns: the two edges from the first point and their normal scaled to the edges' size.
Eigen::Matrix3d edge_frame(const std::array<Vec3, 3>& p) {
    const Vec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const Vec3 n = e1.cross(e2);
    Eigen::Matrix3d m;
    m.col(0) = e1;
    m.col(1) = e2;
    m.col(2) = n / std::sqrt(n.norm());  // a length, like the edges
    return m;
}

}  // namespace

Eigen::Matrix3d platform_rotation(const std::array<Vec3, 3>& platform, const std::array<Vec3, 3>& b) {
    // argmin over rotations R of |R P - M|_F: R = U diag(1, 1, det(U V^T)) V^T, U S V^T = M P^T.
    const Eigen::Matrix3d P = edge_frame(platform), M = edge_frame(b);
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(M * P.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    return svd.matrixU() * D * svd.matrixV().transpose();
}

Vec3 roll_pitch_yaw(const Eigen::Matrix3d& R) {
    // R = Rz(psi) Ry(theta) Rx(phi): R(2,0) = -sin theta, R(2,1) = cos theta sin phi,
    // R(2,2) = cos theta cos phi, R(1,0) = sin psi cos theta, R(0,0) = cos psi cos theta.
    const double c = std::hypot(R(0, 0), R(1, 0));
    const double theta = std::atan2(-R(2, 0), c);
    if (c > 1e-12) return Vec3(std::atan2(R(2, 1), R(2, 2)), theta, std::atan2(R(1, 0), R(0, 0)));
    // Gimbal lock: only phi -+ psi is defined; take phi = 0, then R(0,1) = -sin psi, R(1,1) = cos psi.
    return Vec3(0.0, theta, std::atan2(-R(0, 1), R(1, 1)));
}

Eigen::Matrix3d rotation_from_roll_pitch_yaw(const Vec3& rpy) {
    return (Eigen::AngleAxisd(rpy(2), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy(1), Vec3::UnitY()) *
            Eigen::AngleAxisd(rpy(0), Vec3::UnitX()))
        .toRotationMatrix();
}

}  // namespace cdpr::model
