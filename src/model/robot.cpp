#include "cdpr/model/robot.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

namespace cdpr::model {

namespace {
bool finite(const Vec3& v) { return v.allFinite(); }
void require_triangle(const std::array<Vec3, 3>& p, const char* what) {
    const Vec3 u = p[1] - p[0], v = p[2] - p[0];
    const double scale = std::max({u.norm(), v.norm(), (p[2] - p[1]).norm()});
    if (!(scale > 0.0) || u.cross(v).norm() <= 1e-9 * scale * scale)
        throw std::invalid_argument(std::string(what) + " points are collinear or coincide: the three points must form a triangle");
}
}  // namespace

void validate(const Instance& in) {
    for (int i = 0; i < 3; ++i) {
        if (!finite(in.robot.base[i])) throw std::invalid_argument("base point A" + std::to_string(i + 1) + " is not finite");
        if (!finite(in.robot.platform[i])) throw std::invalid_argument("platform point B" + std::to_string(i + 1) + "' is not finite");
        if (!std::isfinite(in.lengths[i]) || !(in.lengths[i] > 0.0))
            throw std::invalid_argument("cable length " + std::to_string(i + 1) + " must be a finite number > 0");
    }
    if (!finite(in.robot.center_of_mass)) throw std::invalid_argument("center_of_mass is not finite");
    if (!finite(in.robot.load)) throw std::invalid_argument("load is not finite");
    if (!(in.robot.load.norm() > 0.0)) throw std::invalid_argument("load must be a non-zero force vector");
    if (!std::isfinite(in.robot.load.norm())) throw std::invalid_argument("load is too large: its magnitude is not a finite number");
    require_triangle(in.robot.base, "base");
    require_triangle(in.robot.platform, "platform");
}

}  // namespace cdpr::model
