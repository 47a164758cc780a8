#include "cdpr/model/canonical_robot.hpp"

#include <Eigen/Dense>

namespace cdpr::model {

CanonicalRobot CanonicalRobot::from(const Instance& in, const CanonicalFrame& frame) {
    CanonicalRobot c;
    for (int i = 0; i < 3; ++i) c.a[i] = frame.to_canonical(in.robot.base[i]);
    c.a[0] = Vec3::Zero();  // exactly, by construction of the frame
    const auto& p = in.robot.platform;
    c.d2 = p[1] - p[0];
    c.d3 = p[2] - p[0];
    // Eq. (8): alpha d2 + beta d3 + gamma (d2 x d3) = g' - b1'.
    Eigen::Matrix3d A;
    A.col(0) = c.d2;
    A.col(1) = c.d3;
    A.col(2) = c.d2.cross(c.d3);
    const Vec3 coef = A.fullPivLu().solve(in.robot.center_of_mass - p[0]);
    c.alpha = coef(0);
    c.beta = coef(1);
    c.gamma = coef(2);
    c.load = in.robot.load.norm();
    c.rho = in.lengths;
    return c;
}

Vec3 CanonicalRobot::center_of_mass(const Vec3& b1, const Vec3& b2, const Vec3& b3) const {
    const Vec3 u = b2 - b1, v = b3 - b1;
    return b1 + alpha * u + beta * v + gamma * u.cross(v);
}

}  // namespace cdpr::model
