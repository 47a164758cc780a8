#pragma once
// The robot in the canonical frame, with the constants the equations need: base points a_i,
// platform differences d2 = b2' - b1', d3 = b3' - b1' (so Eq. (8) holds for any B1'), the
// coefficients alpha, beta, gamma of G (Eq. 8), the load magnitude Q and the cable lengths.
#include <array>

#include "cdpr/model/canonical_frame.hpp"

namespace cdpr::model {

struct CanonicalRobot {
    std::array<Vec3, 3> a;
    Vec3 d2, d3;
    double alpha = 0, beta = 0, gamma = 0;
    double load = 0;                // Q = |load|, acting along +z
    std::array<double, 3> rho{};

    static CanonicalRobot from(const Instance& instance, const CanonicalFrame& frame);
    // g = b1 + alpha (b2 - b1) + beta (b3 - b1) + gamma (b2 - b1) x (b3 - b1)   (Eq. 7)
    Vec3 center_of_mass(const Vec3& b1, const Vec3& b2, const Vec3& b3) const;
};

}  // namespace cdpr::model
