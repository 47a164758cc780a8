#pragma once
// The paper's canonical base frame (Sec. 3): origin A1, z along the load, A2 in the xz plane.
// p_canonical = R (p_input - A1), with R's rows the canonical axes in input coordinates.
#include <Eigen/Core>

#include "cdpr/interval/box.hpp"
#include "cdpr/model/robot.hpp"

namespace cdpr::model {

class CanonicalFrame {
public:
    explicit CanonicalFrame(const Robot& robot);

    Vec3 to_canonical(const Vec3& p) const { return R_ * (p - origin_); }
    Vec3 to_input(const Vec3& p) const { return R_.transpose() * p + origin_; }
    // Enclosure, in the other frame, of every point of an axis-aligned box (interval arithmetic).
    std::array<interval::Interval, 3> box_to_canonical(const std::array<interval::Interval, 3>& b) const;
    std::array<interval::Interval, 3> box_to_input(const std::array<interval::Interval, 3>& b) const;
    const Eigen::Matrix3d& rotation() const { return R_; }

private:
    Vec3 origin_;
    Eigen::Matrix3d R_;
};

}  // namespace cdpr::model
