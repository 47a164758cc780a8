#include "cdpr/model/canonical_robot.hpp"

#include <Eigen/Dense>
#include <stdexcept>

#include "cdpr/interval/fp_state.hpp"
#include "cdpr/interval/tight_ops.hpp"
#include "cdpr/interval/verified_solve3.hpp"

namespace cdpr::model {

ExactConstants exact_constants(const Instance& in) {
    using interval::Interval;
    const interval::ScopedFpState fp;
    const auto& p = in.robot.platform;
    using interval::tight_add, interval::tight_sqr, interval::tight_sub;
    auto diff = [](const Vec3& a, const Vec3& b) {
        return interval::Vector3I{tight_sub(a(0), b(0)), tight_sub(a(1), b(1)), tight_sub(a(2), b(2))};
    };
    auto norm2 = [](const interval::Vector3I& u) { return tight_add(tight_add(tight_sqr(u[0]), tight_sqr(u[1])), tight_sqr(u[2])); };
    // Eq. (8): alpha d2 + beta d3 + gamma (d2 x d3) = g' - b1'.
    const interval::Vector3I u = diff(p[1], p[0]), v = diff(p[2], p[0]), g = diff(in.robot.center_of_mass, p[0]);
    const interval::Vector3I n = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    interval::Matrix3I A;
    for (int k = 0; k < 3; ++k) A[k] = {u[k], v[k], n[k]};
    const std::optional<interval::Vector3I> coef = interval::verified_solve3(A, g);
    if (!coef) throw std::invalid_argument("the platform points B1', B2', B3' are collinear to within rounding");
    ExactConstants c;
    c.alpha = (*coef)[0];
    c.beta = (*coef)[1];
    c.gamma = (*coef)[2];
    c.d2_norm2 = norm2(u);
    c.d3_norm2 = norm2(v);
    c.d32_norm2 = norm2(diff(p[2], p[1]));
    for (int i = 0; i < 3; ++i) {
        c.rho2[i] = interval::tight_sqr(in.lengths[i]);
        c.inv_rho[i] = interval::tight_div(1.0, in.lengths[i]);
    }
    return c;
}

CanonicalRobot CanonicalRobot::from(const Instance& in, const CanonicalFrame& frame) {
    CanonicalRobot c;
    for (int i = 0; i < 3; ++i) c.a[i] = frame.to_canonical(in.robot.base[i]);
    c.a[0] = Vec3::Zero();  // exactly, by construction of the frame
    const auto& p = in.robot.platform;
    c.d2 = p[1] - p[0];
    c.d3 = p[2] - p[0];
    c.exact = exact_constants(in);
    c.alpha = c.exact.alpha.mid();
    c.beta = c.exact.beta.mid();
    c.gamma = c.exact.gamma.mid();
    c.load = 1.0;
    c.load_newtons = in.robot.load.norm();
    c.rho = in.lengths;
    return c;
}

Vec3 CanonicalRobot::center_of_mass(const Vec3& b1, const Vec3& b2, const Vec3& b3) const {
    const Vec3 u = b2 - b1, v = b3 - b1;
    return b1 + alpha * u + beta * v + gamma * u.cross(v);
}

}  // namespace cdpr::model
