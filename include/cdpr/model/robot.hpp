#pragma once
// The input of one DGP instance, in the user's frames: base points A1..A3 (base frame),
// platform points B1'..B3' and centre of mass G' (platform frame), the load on the platform at
// G as a force vector in the base frame (N), and the three cable lengths (m).
#include <array>

#include <Eigen/Core>

namespace cdpr::model {

using Vec3 = Eigen::Vector3d;

struct Robot {
    std::array<Vec3, 3> base;
    std::array<Vec3, 3> platform;
    Vec3 center_of_mass;
    Vec3 load;
};

struct Instance {
    Robot robot;
    std::array<double, 3> lengths{};
};

// Throws std::invalid_argument with a readable message on degenerate input: non-finite values,
// non-positive lengths, zero load, collinear base or platform points.
void validate(const Instance& instance);

}  // namespace cdpr::model
