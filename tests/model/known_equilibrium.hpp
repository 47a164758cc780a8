#pragma once
// Random robot geometries with a known equilibrium (see test_known_equilibrium.cpp).
#include <Eigen/Geometry>
#include <optional>
#include <random>

#include "cdpr/model/dgp_problem.hpp"

namespace cdpr::test {

struct KnownEquilibrium {
    model::ProblemSpec spec;
    std::array<double, 12> pose;  // b1, b2, b3 in the base frame, then tau1..tau3
};

// `k` with its pose set from the points b and the tensions; nullopt when its robot is degenerate.
inline std::optional<KnownEquilibrium> with_pose(KnownEquilibrium k, const std::array<model::Vec3, 3>& b,
                                                 const std::array<double, 3>& tau) {
    for (int i = 0; i < 3; ++i) {
        for (int c = 0; c < 3; ++c) k.pose[3 * i + c] = b[i](c);
        k.pose[9 + i] = tau[i];
    }
    try {
        model::validate(k.spec.instance);
    } catch (const std::invalid_argument&) {
        return std::nullopt;
    }
    return k;
}

inline std::optional<KnownEquilibrium> random_known_equilibrium(std::mt19937_64& rng) {
    using model::Vec3;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto vec = [&](double s) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * s; };  // not an expression template
    std::array<Vec3, 3> a, b;
    for (int i = 0; i < 3; ++i) a[i] = Vec3(6 * u(rng), 6 * u(rng), 0.5 * u(rng));
    // Platform: a random triangle of size about 1-2, hanging 4-7 below the base, randomly turned.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(3.0 * u(rng), vec(1.0).normalized()).toRotationMatrix();
    const Vec3 centre(u(rng), u(rng), 5.5 + 1.5 * u(rng));
    std::array<Vec3, 3> local;
    for (int i = 0; i < 3; ++i) local[i] = vec(1.2);
    for (int i = 0; i < 3; ++i) b[i] = centre + R * local[i];
    // Tensions: tau1, tau2 random > 0; tau3 > 0 from the zero-pitch condition F.M = 0, which is
    // quadratic in tau3 with F = F12 + tau3 f3, M = M12 + tau3 m3 (moments about the origin).
    std::array<Vec3, 3> f, m;
    for (int i = 0; i < 3; ++i) {
        f[i] = (a[i] - b[i]).normalized();
        m[i] = b[i].cross(f[i]);
    }
    const double t1 = 0.3 + 0.7 * std::fabs(u(rng)), t2 = 0.3 + 0.7 * std::fabs(u(rng));
    const Vec3 F12 = t1 * f[0] + t2 * f[1], M12 = t1 * m[0] + t2 * m[1];
    const double qa = f[2].dot(m[2]), qb = F12.dot(m[2]) + f[2].dot(M12), qc = F12.dot(M12);
    double t3 = -1.0;
    if (std::fabs(qa) < 1e-12) {
        t3 = -qc / qb;
    } else {
        const double disc = qb * qb - 4 * qa * qc;
        if (disc < 0) return std::nullopt;
        for (double s : {-1.0, 1.0}) {
            const double root = (-qb + s * std::sqrt(disc)) / (2 * qa);
            if (root > 0.1 && root < 3.0 && (t3 < 0 || root < t3)) t3 = root;
        }
    }
    if (!(t3 > 0.1 && t3 < 3.0)) return std::nullopt;
    const Vec3 F = F12 + t3 * f[2], M = M12 + t3 * m[2];
    if (F.norm() < 0.2) return std::nullopt;
    // G on the line of action {p : p x F = M}, near the platform's centre.
    const Vec3 g0 = F.cross(M) / F.squaredNorm();
    const Vec3 g = g0 + ((centre - g0).dot(F) / F.squaredNorm()) * F;
    if ((g - centre).norm() > 3.0) return std::nullopt;

    KnownEquilibrium k;
    auto& robot = k.spec.instance.robot;
    robot.base = a;
    // Platform coordinates in a frame of the platform's own (any rigid frame will do).
    const Eigen::Matrix3d Rp = Eigen::AngleAxisd(2.0 * u(rng), vec(1.0).normalized()).toRotationMatrix();
    const Vec3 op = vec(0.5);
    for (int i = 0; i < 3; ++i) robot.platform[i] = Rp * (b[i] - centre) + op;
    robot.center_of_mass = Rp * (g - centre) + op;
    robot.load = -F;
    for (int i = 0; i < 3; ++i) k.spec.instance.lengths[i] = (a[i] - b[i]).norm();
    k.spec.tension_max = 2.0 * std::max({F.norm(), t1, t2, t3});
    return with_pose(k, b, {t1, t2, t3});
}

// The pose in the canonical frame of the problem, the tensions in its unit (|load|).
inline std::array<double, 12> to_canonical(const model::DgpProblem& p, const std::array<double, 12>& pose) {
    std::array<double, 12> c = pose;
    for (int i = 0; i < 3; ++i) {
        const model::Vec3 v = p.frame().to_canonical(model::Vec3(pose[3 * i], pose[3 * i + 1], pose[3 * i + 2]));
        for (int k = 0; k < 3; ++k) c[3 * i + k] = v(k);
        c[9 + i] = pose[9 + i] / p.canonical().load_newtons;  // canonical tensions: in units of |load|
    }
    return c;
}

}  // namespace cdpr::test
