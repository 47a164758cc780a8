#include "cdpr/model/canonical_frame.hpp"

#include <Eigen/Geometry>

namespace cdpr::model {

using interval::Interval;

CanonicalFrame::CanonicalFrame(const Robot& robot) : origin_(robot.base[0]) {
    const Vec3 z = robot.load.normalized();
    // x: the part of A2 - A1 across the load; if A2 lies on the load line through A1, any x
    // puts A2 in the xz plane, so take A3's.
    Vec3 x = Vec3::Zero();
    for (int k = 1; k <= 2 && x.norm() == 0.0; ++k) {
        const Vec3 d = robot.base[k] - robot.base[0];
        const Vec3 across = d - d.dot(z) * z;
        if (across.norm() > 1e-12 * d.norm()) x = across.normalized();
    }
    if (x.norm() == 0.0) x = z.unitOrthogonal();
    const Vec3 y = z.cross(x);
    R_.row(0) = x.transpose();
    R_.row(1) = y.transpose();
    R_.row(2) = z.transpose();
}

namespace {
std::array<Interval, 3> affine(const Eigen::Matrix3d& M, const std::array<Interval, 3>& b, const Vec3& shift_before,
                               const Vec3& shift_after) {
    std::array<Interval, 3> out;
    for (int i = 0; i < 3; ++i) {
        Interval s(shift_after(i));
        for (int j = 0; j < 3; ++j) s += M(i, j) * (b[j] - Interval(shift_before(j)));
        out[i] = s;
    }
    return out;
}
}  // namespace

std::array<Interval, 3> CanonicalFrame::box_to_canonical(const std::array<Interval, 3>& b) const {
    return affine(R_, b, origin_, Vec3::Zero());
}
std::array<Interval, 3> CanonicalFrame::box_to_input(const std::array<Interval, 3>& b) const {
    return affine(R_.transpose(), b, Vec3::Zero(), origin_);
}

}  // namespace cdpr::model
