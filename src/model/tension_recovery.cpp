#include "cdpr/model/tension_recovery.hpp"

#include <Eigen/Dense>

namespace cdpr::model {

std::array<double, 3> recover_tensions(const CanonicalRobot& r, const double* pose) {
    Eigen::Matrix<double, 6, 3> A;
    Vec3 b[3];
    for (int i = 0; i < 3; ++i) {
        b[i] = Vec3(pose[3 * i], pose[3 * i + 1], pose[3 * i + 2]);
        A.block<3, 1>(0, i) = b[i] - r.a[i];
        A.block<3, 1>(3, i) = r.a[i].cross(b[i]);
    }
    const Vec3 g = r.center_of_mass(b[0], b[1], b[2]);
    Eigen::Matrix<double, 6, 1> rhs;
    rhs << 0.0, 0.0, r.load, r.load * g(1), -r.load * g(0), 0.0;
    const Vec3 t = A.colPivHouseholderQr().solve(rhs);
    return {r.rho[0] * t(0), r.rho[1] * t(1), r.rho[2] * t(2)};
}

}  // namespace cdpr::model
