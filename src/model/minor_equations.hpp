#pragma once
// Private to model/: the tension-free equations of R2 and R3, for a numeric type T (expr::Expr,
// double or Interval). All of them are minors of M(P) (Eq. 4), so they vanish at every
// equilibrium, whatever its tensions; each formulation uses three and may add the others as
// redundant equations. Also the force rows' adjugate and determinant, which R2's are built from.
//
// Notation (canonical frame, a1 = 0 exactly): c_i = b_i - a_i, the direction of cable i;
// m_i(P) = (a_i - P) x (b_i - P), the moment about P of cable i's line (up to its tension);
// m_g(P) = (g - P) x e_z = ((g - P)_y, -(g - P)_x, 0), the load's.
#include <array>

#include "cdpr/interval/tight_ops.hpp"
#include "pose_terms.hpp"

namespace cdpr::model::detail {

template <class T, class Lift>
std::array<T, 3> line_moment(const CanonicalRobot& r, const T* y, Lift lift, int cable, const Vec3& pole) {
    interval::Interval d[3];  // a_cable - pole, enclosed
    T c[3];
    for (int k = 0; k < 3; ++k) {
        d[k] = interval::tight_sub(r.a[cable](k), pole(k));
        c[k] = y[3 * cable + k] - lift(pole(k));
    }
    return {lift(d[1]) * c[2] - lift(d[2]) * c[1], lift(d[2]) * c[0] - lift(d[0]) * c[2],
            lift(d[0]) * c[1] - lift(d[1]) * c[0]};
}

// Eqs. (15)-(17): with the pole at A_p the moment of cable p vanishes, so the 4x4 minors of M
// over rows (j, 4, 5, 6) are (b_p - a_p)_j times the 3x3 minor of the moment rows of the other
// two cables and the load; b_p != a_p, so that minor vanishes:
//   det[m_i(A_p), m_j(A_p), m_g(A_p)] = m_g . (m_i x m_j) = 0.
// pole 0: Eq. (15), det M_456,234(A1); pole 1: (16), det M_456,134(A2); pole 2: (17), det M_456,124(A3).
// The 4x4 minors themselves are not used: their factor (b_p - a_p)_j vanishes on whole planes.
template <class T, class Lift>
T moment_minor(const CanonicalRobot& r, const T* y, Lift lift, int pole) {
    const Vec3& P = r.a[pole];
    const int i = pole == 0 ? 1 : 0, j = pole == 2 ? 1 : 2;
    const std::array<T, 3> mi = line_moment<T>(r, y, lift, i, P), mj = line_moment<T>(r, y, lift, j, P);
    const std::array<T, 2> gb1 = center_of_mass_xy_from_b1<T>(r, y, lift);
    const T gx = (y[0] - lift(P(0))) + gb1[0], gy = (y[1] - lift(P(1))) + gb1[1];
    return gy * (mi[1] * mj[2] - mi[2] * mj[1]) - gx * (mi[2] * mj[0] - mi[0] * mj[2]);
}

// R2 (Sec. 3.3): three equilibrium equations solved for t_i = tau_i / rho_i by Cramer's rule and
// put into the other three. Denominators are cleared: kept, the quotients are unbounded on every
// box where the determinant may vanish, which is a large part of any domain, and there HC4 could
// narrow nothing and Krawczyk would have no bounded Jacobian; cleared, the equations are
// polynomials, bounded on every box. The price is extra roots where the tension system is
// singular, which are not equilibria in general: the lift to R1 (lift_to_r1.hpp) rejects them,
// and the tension filter keeps, rather than discards, the boxes where that system is singular.
// On Example 2 such roots fill whole curves (docs/development.md "How the formulations are solved"), which the pose filter's
// step 2 removes.
//
// The paper's rows (10a), (10d), (10e). With the pole at A1 = 0, m_1 = 0 and the system is
//   [c1x c2x c3x; 0 m2x m3x; 0 m2y m3y] t = Q (0, g_y, -g_x),   determinant x1 D,
//   D = m2x m3y - m3x m2y,   t2 = Q N2 / D,   t3 = Q N3 / D,   t1 = -(c2x t2 + c3x t3) / x1,
//   N2 = g_y m3y + g_x m3x,  N3 = -(g_x m2x + g_y m2y).
// (10b) and (10c) are multiplied by x1 D / Q, (10f), which lacks t1, by D / Q only:
//   (11b')  (x1 c2y - y1 c2x) N2 + (x1 c3y - y1 c3x) N3 = 0
//   (11c')  (x1 c2z - z1 c2x) N2 + (x1 c3z - z1 c3x) N3 - x1 D = 0
//   (11f')  m2z N2 + m3z N3 = 0        (= -(15): the same minor, built from N2, N3)
// of degree 5, 5, 4.
template <class T, class Lift>
std::array<T, 3> r2_paper_equations(const CanonicalRobot& r, const T* y, Lift lift) {
    const Vec3 origin = Vec3::Zero();
    const std::array<T, 3> m2 = line_moment<T>(r, y, lift, 1, origin), m3 = line_moment<T>(r, y, lift, 2, origin);
    const std::array<T, 2> gb1 = center_of_mass_xy_from_b1<T>(r, y, lift);
    const T gx = y[0] + gb1[0], gy = y[1] + gb1[1];
    const T D = m2[0] * m3[1] - m3[0] * m2[1];
    const T N2 = gy * m3[1] + gx * m3[0];
    const T N3 = -(gx * m2[0] + gy * m2[1]);
    T c2[3], c3[3];
    for (int k = 0; k < 3; ++k) {
        c2[k] = y[3 + k] - lift(r.a[1](k));
        c3[k] = y[6 + k] - lift(r.a[2](k));
    }
    const T &x1 = y[0], &y1 = y[1], &z1 = y[2];
    return {(x1 * c2[1] - y1 * c2[0]) * N2 + (x1 * c3[1] - y1 * c3[0]) * N3,
            (x1 * c2[2] - z1 * c2[0]) * N2 + (x1 * c3[2] - z1 * c3[0]) * N3 - x1 * D,
            m2[2] * N2 + m3[2] * N3};
}

// The force rows (10a)-(10c): A t = Q e_z with A = [c1 c2 c3], so t_i = Q n_i / det A with
// n = ((c2 x c3)_z, (c3 x c1)_z, (c1 x c2)_z) (A's adjugate times e_z) and det A = sum_i c_iz n_i,
// singular only where the three cable directions are parallel to one plane.
template <class T>
struct ForceRows {
    T n[3];
    T det;
};

template <class T, class Lift>
ForceRows<T> force_rows_adjugate(const CanonicalRobot& r, const T* y, Lift lift) {
    T c[3][3];
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) c[i][k] = y[3 * i + k] - lift(r.a[i](k));
    auto cross_z = [&](int i, int j) { return c[i][0] * c[j][1] - c[i][1] * c[j][0]; };
    ForceRows<T> f{{cross_z(1, 2), cross_z(2, 0), cross_z(0, 1)}, T{}};
    f.det = c[0][2] * f.n[0] + c[1][2] * f.n[1] + c[2][2] * f.n[2];
    return f;
}

// R2 with the force rows: t into the moment rows (10d)-(10f) (about A1, so m_1 = 0), times
// det A / Q:
//   (11d)  m2x n2 + m3x n3 - g_y det A = 0
//   (11e)  m2y n2 + m3y n3 + g_x det A = 0
//   (11f)  m2z n2 + m3z n3 = 0
// of degree 5, 5, 3. Where det A does not vanish they are the equilibrium equations with
// t = Q n / det A; their extra roots lie where it does, among them the curves where n = 0: where
// the three cables project onto parallel lines of the horizontal plane (pose_filter.hpp skips
// its equilibrium step on boxes where det A keeps one sign).
template <class T, class Lift>
std::array<T, 3> r2_force_equations(const CanonicalRobot& r, const T* y, Lift lift) {
    const ForceRows<T> f = force_rows_adjugate<T>(r, y, lift);
    const T &n2 = f.n[1], &n3 = f.n[2], &det = f.det;
    const Vec3 origin = Vec3::Zero();
    const std::array<T, 3> m2 = line_moment<T>(r, y, lift, 1, origin), m3 = line_moment<T>(r, y, lift, 2, origin);
    const std::array<T, 2> gb1 = center_of_mass_xy_from_b1<T>(r, y, lift);
    const T gx = y[0] + gb1[0], gy = y[1] + gb1[1];
    return {m2[0] * n2 + m3[0] * n3 - gy * det, m2[1] * n2 + m3[1] * n3 + gx * det, m2[2] * n2 + m3[2] * n3};
}

}  // namespace cdpr::model::detail
