#pragma once
// The robot in the canonical frame, with the constants the equations need: base points a_i,
// platform differences d2 = b2' - b1', d3 = b3' - b1' (so Eq. (8) holds for any B1'), the
// coefficients alpha, beta, gamma of G (Eq. 8), the load magnitude Q and the cable lengths.
// The base points and Q are the canonical problem's data (rounded results of the frame change;
// the final check, input_frame_check.hpp, re-proves every solution on the input's numbers). The
// constants derived from them are enclosures of their exact values, one per quantity, used by
// every equation and filter (`ExactConstants`); the doubles are for the point computations (Newton,
// tension recovery, stability).
#include <array>

#include "cdpr/interval/interval.hpp"
#include "cdpr/model/canonical_frame.hpp"

namespace cdpr::model {

// Enclosures of the exact values of the constants derived from the input's numbers, one per
// quantity: rho_i^2, 1 / rho_i, |b2' - b1'|^2, |b3' - b1'|^2, |b3' - b2'|^2 and alpha, beta,
// gamma of Eq. (8) by a verified 3x3 solve. None depends on the base frame.
struct ExactConstants {
    std::array<interval::Interval, 3> rho2, inv_rho;
    interval::Interval d2_norm2, d3_norm2, d32_norm2;
    interval::Interval alpha, beta, gamma;
};
// Throws std::invalid_argument when Eq. (8) cannot be solved with a proof (platform points
// collinear to within rounding).
ExactConstants exact_constants(const Instance& instance);

struct CanonicalRobot {
    std::array<Vec3, 3> a;
    Vec3 d2, d3;
    double alpha = 0, beta = 0, gamma = 0;
    // The canonical problem is in units of the load: the load is 1, acting along +z, and the
    // tensions are tau / |load| (load_newtons), so a robot costs the same whatever its load's
    // unit or size (a load scaled by 2^k gives exactly the same search).
    double load = 1.0;
    double load_newtons = 0;        // |load| in the input's units (the canonical force unit)
    std::array<double, 3> rho{};

    ExactConstants exact;  // alpha, beta, gamma above are their midpoints

    // Throws as exact_constants does.
    static CanonicalRobot from(const Instance& instance, const CanonicalFrame& frame);
    // g = b1 + alpha (b2 - b1) + beta (b3 - b1) + gamma (b2 - b1) x (b3 - b1)   (Eq. 7)
    Vec3 center_of_mass(const Vec3& b1, const Vec3& b2, const Vec3& b3) const;
};

}  // namespace cdpr::model
