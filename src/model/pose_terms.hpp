#pragma once
// Private to model/: the parts every formulation shares, written for a numeric type T
// (expr::Expr or double) so that the tapes and the double residuals come from one formula.
// `y` holds the pose x1, y1, z1, x2, ..., z3 (canonical frame); `lift` turns a constant (a double
// or an enclosure) into a T.
#include <array>
#include <string>
#include <vector>

#include "cdpr/expr/expr.hpp"

#include "cdpr/model/canonical_robot.hpp"

namespace cdpr::model::detail {

inline double sqr(double v) { return v * v; }

// The lift of the double residuals: a constant is itself, an enclosure its midpoint.
struct PointLift {
    double operator()(double c) const { return c; }
    double operator()(const interval::Interval& c) const { return c.mid(); }
};

// The geometric equations: (5a-c), the rigid platform |b_i - b_j|^2 = |b_i' - b_j'|^2, and
// (6a-c), the cable lengths |b_i - a_i|^2 = rho_i^2.
template <class T, class Lift>
std::array<T, 6> geometric_equations(const CanonicalRobot& r, const T* y, Lift lift) {
    auto p = [&](int i, int k) { return y[3 * i + k]; };
    auto dist2 = [&](int i, int j) { return sqr(p(i, 0) - p(j, 0)) + sqr(p(i, 1) - p(j, 1)) + sqr(p(i, 2) - p(j, 2)); };
    std::array<T, 6> f;
    f[0] = dist2(1, 0) - lift(r.exact.d2_norm2);
    f[1] = dist2(2, 0) - lift(r.exact.d3_norm2);
    f[2] = dist2(2, 1) - lift(r.exact.d32_norm2);
    for (int i = 0; i < 3; ++i)
        f[3 + i] = sqr(p(i, 0) - lift(r.a[i](0))) + sqr(p(i, 1) - lift(r.a[i](1))) + sqr(p(i, 2) - lift(r.a[i](2))) -
                   lift(r.exact.rho2[i]);
    return f;
}

// Newton's rows for (5): (5) minus the cable equations (6) of its two points, times -1/2, i.e.
//   (b_i - a_j) . (b_j - a_i) + (|b_i' - b_j'|^2 + |a_i - a_j|^2 - rho_i^2 - rho_j^2) / 2 = 0,
// with the constants of geometric_equations, folded as intervals. Where (6) holds it is (5), so
// the system keeps its zeros and their multiplicity. It is bilinear: its slopes have one factor
// at the centre and no squares, and the whole slope matrix is narrower than with (5), which cut
// Example 1's boxes by 15 %. HC4 keeps revising (5), whose projections are much sharper (with
// these rows alone, Example 1 takes 20 times as many boxes).
template <class Lift>
std::array<expr::Expr, 3> platform_newton_rows(const CanonicalRobot& r, const expr::Expr* y, Lift lift) {
    auto p = [&](int i, int k) { return y[3 * i + k]; };
    auto row = [&](int i, int j, const interval::Interval& d2) {
        expr::Expr dot = (p(i, 0) - lift(r.a[j](0))) * (p(j, 0) - lift(r.a[i](0)));
        expr::Expr base = sqr(lift(r.a[i](0)) - lift(r.a[j](0)));
        for (int k = 1; k < 3; ++k) {
            dot = dot + (p(i, k) - lift(r.a[j](k))) * (p(j, k) - lift(r.a[i](k)));
            base = base + sqr(lift(r.a[i](k)) - lift(r.a[j](k)));
        }
        return dot + lift(0.5) * (lift(d2) + base - lift(r.exact.rho2[i]) - lift(r.exact.rho2[j]));
    };
    return {row(1, 0, r.exact.d2_norm2), row(2, 0, r.exact.d3_norm2), row(2, 1, r.exact.d32_norm2)};
}

// The tape's equation order, for every formulation: Newton (solve/krawczyk.hpp) uses the first
// num_vars equations, so they are Newton's rows (5a'-5c') and the formulation's equations after
// (5); then (5) itself for HC4, then the redundant ones.
inline std::vector<expr::Expr> tape_order(const std::array<expr::Expr, 3>& newton_rows, const std::vector<expr::Expr>& base,
                                          const std::vector<expr::Expr>& redundant) {
    std::vector<expr::Expr> out(newton_rows.begin(), newton_rows.end());
    out.insert(out.end(), base.begin() + 3, base.end());
    out.insert(out.end(), base.begin(), base.begin() + 3);
    out.insert(out.end(), redundant.begin(), redundant.end());
    return out;
}
inline std::vector<std::string> tape_order_names(const std::vector<std::string>& base, const std::vector<std::string>& redundant) {
    std::vector<std::string> out = {"5a'", "5b'", "5c'"};
    out.insert(out.end(), base.begin() + 3, base.end());
    out.insert(out.end(), base.begin(), base.begin() + 3);
    out.insert(out.end(), redundant.begin(), redundant.end());
    return out;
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
    const auto& e = r.exact;
    return {lift(e.alpha) * u[0] + lift(e.beta) * v[0] + lift(e.gamma) * (u[1] * v[2] - u[2] * v[1]),
            lift(e.alpha) * u[1] + lift(e.beta) * v[1] + lift(e.gamma) * (u[2] * v[0] - u[0] * v[2])};
}

}  // namespace cdpr::model::detail
