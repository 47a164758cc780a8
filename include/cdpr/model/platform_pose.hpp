#pragma once
// The platform's pose in a form users read: its orientation as a rotation matrix and as
// roll-pitch-yaw angles about the base frame's fixed axes, from the three cable points.
//
// R maps platform-frame vectors to base-frame vectors: b_i = b_1 + R (B_i' - B_1') (and
// g = b_1 + R (G' - B_1')). Roll-pitch-yaw (phi, theta, psi) are the fixed-axis x-y-z angles:
// R = Rz(psi) Ry(theta) Rx(phi) (first roll about the base x axis, then pitch about the base y
// axis, then yaw about the base z axis), with theta in [-pi/2, pi/2], phi and psi in (-pi, pi];
// at theta = +-pi/2 (gimbal lock) phi is set to 0.
#include <array>
#include <numbers>

#include <Eigen/Core>

#include "cdpr/model/robot.hpp"

namespace cdpr::model {

// The rotation that best maps the platform frame's triangle onto the points b (base frame): the
// orthogonal Procrustes (Kabsch) fit of the edges B2' - B1', B3' - B1' and the scaled normal to
// b2 - b1, b3 - b1 and theirs. Exact when the points satisfy the rigid-body constraints.
Eigen::Matrix3d platform_rotation(const std::array<Vec3, 3>& platform, const std::array<Vec3, 3>& b);

inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

// (roll, pitch, yaw) in radians, and back.
Vec3 roll_pitch_yaw(const Eigen::Matrix3d& R);
Eigen::Matrix3d rotation_from_roll_pitch_yaw(const Vec3& rpy);

}  // namespace cdpr::model
