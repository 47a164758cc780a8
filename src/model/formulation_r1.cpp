#include "cdpr/model/formulation_r1.hpp"

#include <algorithm>
#include <stdexcept>

#include "pose_terms.hpp"

namespace cdpr::model {

using expr::Expr;
using interval::Interval;

namespace {

// Equations of R1 for a numeric type T (expr::Expr or double), so the tape and the double
// residuals come from one formula.
// `slack` (0..2, or -1: none): that cable is slack, its tension 0 and its slot y[9 + slack]
// the slack variable s = rho^2 - |b - a|^2 (formulation_r1.hpp).
// `homogeneous`: the tension slots hold w_i = tau_i / (1 + tau_1 + tau_2 + tau_3) instead
// (formulation_r1.hpp, build_r1h), and the equilibrium rows are multiplied by
// w_0 = 1 - w_1 - w_2 - w_3 = 1 / (1 + sum tau): the load terms carry w_0.
template <class T, class Lift>
std::array<T, 12> r1_equations(const CanonicalRobot& r, const T* y, Lift lift, int slack = -1, bool homogeneous = false) {
    const T x[3][3] = {{y[0], y[1], y[2]}, {y[3], y[4], y[5]}, {y[6], y[7], y[8]}};
    const T* tau = y + 9;
    std::array<T, 12> f;
    const auto geometric = detail::geometric_equations<T>(r, y, lift);  // (5), (6)
    std::copy(geometric.begin(), geometric.end(), f.begin());
    if (slack >= 0) f[3 + slack] = f[3 + slack] + y[9 + slack];
    // (10): sum_i (tau_i / rho_i) [b_i - a_i; a_i x b_i] = Q [e_z; g x e_z], g x e_z = (g_y, -g_x, 0).
    T t[3];
    for (int i = 0; i < 3; ++i) t[i] = tau[i] * lift(r.exact.inv_rho[i]);
    const int first = slack == 0 ? 1 : 0;  // the first taut cable: the sums start with it
    const auto gb1 = detail::center_of_mass_xy_from_b1<T>(r, y, lift);
    const T gx = x[0][0] + gb1[0];
    const T gy = x[0][1] + gb1[1];
    const T Q = homogeneous ? lift(r.load) * (lift(1.0) - tau[0] - tau[1] - tau[2]) : lift(r.load);
    for (int k = 0; k < 3; ++k) {
        T s = (x[first][k] - lift(r.a[first](k))) * t[first];
        for (int i = first + 1; i < 3; ++i)
            if (i != slack) s = s + (x[i][k] - lift(r.a[i](k))) * t[i];
        f[6 + k] = k == 2 ? s - Q : s;
    }
    // Moments about the canonical origin A1: (a_i x b_i) for each cable.
    auto moment = [&](int i, int k) {
        const Vec3& a = r.a[i];
        const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        return lift(a(k1)) * x[i][k2] - lift(a(k2)) * x[i][k1];
    };
    for (int k = 0; k < 3; ++k) {
        T s = moment(first, k) * t[first];
        for (int i = first + 1; i < 3; ++i)
            if (i != slack) s = s + moment(i, k) * t[i];
        if (k == 0) s = s - Q * gy;
        if (k == 1) s = s + Q * gx;
        f[9 + k] = s;
    }
    return f;
}

// Redundant consequences of (10): the moment of all forces about the axis through two platform
// points, on which two cables act, involves only the third cable and the load. About b_j b_k:
//   t_i [(b_i - b_j) x (a_i - b_i)] . (b_k - b_j) + Q [(g - b_j) x e_z] . (b_k - b_j) = 0,
// one tension against the pose alone: with t_i >= 0 it fixes the sign of the load's moment.
template <class T, class Lift>
std::array<T, 3> screw_equations(const CanonicalRobot& r, const T* y, Lift lift) {
    auto p = [&](int i, int k) { return y[3 * i + k]; };
    const auto gb1 = detail::center_of_mass_xy_from_b1<T>(r, y, lift);  // (g - b1)_x, (g - b1)_y
    const double Q = r.load;
    // i: the cable whose tension the equation isolates; axis from point j to point k.
    auto equation = [&](int i, int j, int k) {
        T bi_bj[3], ai_bi[3], axis[3];
        for (int c = 0; c < 3; ++c) {
            bi_bj[c] = p(i, c) - p(j, c);
            ai_bi[c] = lift(r.a[i](c)) - p(i, c);
            axis[c] = p(k, c) - p(j, c);
        }
        const T cable = (bi_bj[1] * ai_bi[2] - bi_bj[2] * ai_bi[1]) * axis[0] +
                        (bi_bj[2] * ai_bi[0] - bi_bj[0] * ai_bi[2]) * axis[1] +
                        (bi_bj[0] * ai_bi[1] - bi_bj[1] * ai_bi[0]) * axis[2];
        // g - b_j = (g - b1) - (b_j - b1)
        const T gx = j == 0 ? gb1[0] : gb1[0] - (p(j, 0) - p(0, 0));
        const T gy = j == 0 ? gb1[1] : gb1[1] - (p(j, 1) - p(0, 1));
        const T load = gy * axis[0] - gx * axis[1];
        return cable * (y[9 + i] * lift(r.exact.inv_rho[i])) + lift(Q) * load;
    };
    return {equation(0, 1, 2), equation(1, 0, 2), equation(2, 0, 1)};
}

solve::System build(const CanonicalRobot& robot, const interval::Box& domain, bool redundant, int slack, bool homogeneous) {
    expr::Graph graph;  // the tape copies what it needs
    Expr y[12];
    for (int i = 0; i < 12; ++i) y[i] = expr::variable(graph, i);
    auto lift = [&](const auto& c) { return expr::constant(graph, c); };
    const auto f = r1_equations<Expr>(robot, y, lift, slack, homogeneous);
    std::vector<Expr> extra;
    if (redundant && slack < 0) {
        const auto screws = screw_equations<Expr>(robot, y, lift);
        extra.assign(screws.begin(), screws.end());
    }
    // Newton's rows are (5) minus the two (6) of its points, times -1/2 (pose_terms.hpp): the
    // slack cable's (6) has + s, so its rows get + s / 2.
    std::array<Expr, 3> newton = detail::platform_newton_rows(robot, y, lift);
    const int pairs[3][2] = {{1, 0}, {2, 0}, {2, 1}};
    for (int k = 0; k < 3; ++k)
        if (slack == pairs[k][0] || slack == pairs[k][1]) newton[k] = newton[k] + lift(0.5) * y[9 + slack];
    const auto equations = detail::tape_order(newton, std::vector<Expr>(f.begin(), f.end()), extra);
    solve::System s;
    s.tape = expr::Tape(graph, equations, 12);
    s.names = {"x1", "y1", "z1", "x2", "y2", "z2", "x3", "y3", "z3", "tau1", "tau2", "tau3"};
    if (slack >= 0) s.names[9 + slack] = "slack" + std::to_string(slack + 1) + "_sq";
    if (homogeneous) s.names = {"x1", "y1", "z1", "x2", "y2", "z2", "x3", "y3", "z3", "w1", "w2", "w3"};
    s.domain = domain;
    s.split_first = 9;  // the pose before the tensions (solve/system.hpp)
    return s;
}

}  // namespace

solve::System build_r1(const CanonicalRobot& robot, const interval::Box& domain, bool redundant, int slack) {
    if (slack < -1 || slack > 2) throw std::invalid_argument("build_r1: the slack cable is 0, 1, 2 or -1 (none)");
    return build(robot, domain, redundant, slack, false);
}

solve::System build_r1h(const CanonicalRobot& robot, const interval::Box& domain) {
    return build(robot, domain, false, -1, true);
}

std::array<double, 12> r1h_residuals(const CanonicalRobot& robot, const double* y) {
    return r1_equations<double>(robot, y, detail::PointLift{}, -1, true);
}

std::vector<std::string> r1_equation_names(bool redundant) {
    return detail::tape_order_names({"5a", "5b", "5c", "6a", "6b", "6c", "10a", "10b", "10c", "10d", "10e", "10f"},
                                    redundant ? std::vector<std::string>{"axis23", "axis13", "axis12"}
                                              : std::vector<std::string>{});
}

std::array<double, 12> r1_residuals(const CanonicalRobot& robot, const double* y, int slack) {
    return r1_equations<double>(robot, y, detail::PointLift{}, slack);
}

std::array<double, 3> r1_screw_residuals(const CanonicalRobot& robot, const double* y) {
    return screw_equations<double>(robot, y, detail::PointLift{});
}

}  // namespace cdpr::model
