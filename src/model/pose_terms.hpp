#pragma once
// Private to model/: the parts every formulation shares, written for a numeric type T
// (expr::Expr or double) so that the tapes and the double residuals come from one formula.
// `y` holds the pose x1, y1, z1, x2, ..., z3 (canonical frame); `lift` turns a constant into a T.
#include <array>

#include "cdpr/model/canonical_robot.hpp"

namespace cdpr::model::detail {

inline double sqr(double v) { return v * v; }

// The geometric equations: (5a-c), the rigid platform |b_i - b_j|^2 = |b_i' - b_j'|^2, and
// (6a-c), the cable lengths |b_i - a_i|^2 = rho_i^2.
template <class T, class Lift>
std::array<T, 6> geometric_equations(const CanonicalRobot& r, const T* y, Lift lift) {
    auto p = [&](int i, int k) { return y[3 * i + k]; };
    auto dist2 = [&](int i, int j) { return sqr(p(i, 0) - p(j, 0)) + sqr(p(i, 1) - p(j, 1)) + sqr(p(i, 2) - p(j, 2)); };
    std::array<T, 6> f;
    f[0] = dist2(1, 0) - lift(r.d2.squaredNorm());
    f[1] = dist2(2, 0) - lift(r.d3.squaredNorm());
    f[2] = dist2(2, 1) - lift((r.d3 - r.d2).squaredNorm());
    for (int i = 0; i < 3; ++i)
        f[3 + i] = sqr(p(i, 0) - lift(r.a[i](0))) + sqr(p(i, 1) - lift(r.a[i](1))) + sqr(p(i, 2) - lift(r.a[i](2))) -
                   lift(r.rho[i] * r.rho[i]);
    return f;
}

// g - b1 in x and y (Eq. 7): alpha u + beta v + gamma (u x v), u = b2 - b1, v = b3 - b1. The load
// acts along z, so only these two components of G enter any equation.
template <class T, class Lift>
std::array<T, 2> center_of_mass_xy_from_b1(const CanonicalRobot& r, const T* y, Lift lift) {
    T u[3], v[3];
    for (int k = 0; k < 3; ++k) {
        u[k] = y[3 + k] - y[k];
        v[k] = y[6 + k] - y[k];
    }
    return {lift(r.alpha) * u[0] + lift(r.beta) * v[0] + lift(r.gamma) * (u[1] * v[2] - u[2] * v[1]),
            lift(r.alpha) * u[1] + lift(r.beta) * v[1] + lift(r.gamma) * (u[2] * v[0] - u[0] * v[2])};
}

}  // namespace cdpr::model::detail
