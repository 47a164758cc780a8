#include "cdpr/model/tension_filter.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "cdpr/interval/extended_division.hpp"
#include "pose_terms.hpp"

namespace cdpr::model {

using interval::Interval;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A bound r with |t_i| <= r for every solution t of the interval system M t = rhs (n rows, m
// unknowns), preconditioned by C (m x n): t = C rhs + (I - C M) t, so ||t|| <= ||C rhs|| / (1 - beta)
// with beta >= ||I - C M|| (infinity norm) when beta < 1; +inf otherwise. Bounds rounded upward.
template <int n, int m = 3>
double tension_bound(const Eigen::Matrix<double, m, n>& C, const Interval (&M)[n][m], const Interval (&rhs)[n]) {
    double beta = 0.0, cb = 0.0;
    for (int i = 0; i < m; ++i) {
        Interval row(0.0), c(0.0);
        for (int j = 0; j < m; ++j) {
            Interval cm(i == j ? 1.0 : 0.0);
            for (int k = 0; k < n; ++k) cm -= C(i, k) * M[k][j];
            row += Interval(cm.mag());
        }
        for (int k = 0; k < n; ++k) c += C(i, k) * rhs[k];
        beta = std::max(beta, row.hi());
        cb = std::max(cb, c.mag());
    }
    if (!(beta < 1.0)) return kInf;
    return (Interval(cb) / (Interval(1.0) - Interval(beta))).hi();
}

// The bound from all six equilibrium rows (10a)-(10f), for the tensions of the cables `cols`
// (all three, or the two taut ones of a two-taut sub-problem).
template <int m>
double six_row_bound(const CanonicalRobot& r, const interval::Box& box, const int (&cols)[m]) {
    Interval y[9];
    for (int i = 0; i < 9; ++i) y[i] = box[i];
    const auto lift = [](const auto& v) { return Interval(v); };
    const auto gb1 = detail::center_of_mass_xy_from_b1<Interval>(r, y, lift);
    const Interval Q(r.load);
    Interval W[6][m], w[6];
    for (int c = 0; c < m; ++c) {
        const int i = cols[c];
        const Vec3& a = r.a[i];
        for (int k = 0; k < 3; ++k) {
            W[k][c] = y[3 * i + k] - Interval(a(k));
            const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;  // (a_i x b_i)_k
            W[3 + k][c] = Interval(a(k1)) * y[3 * i + k2] - Interval(a(k2)) * y[3 * i + k1];
        }
    }
    w[0] = w[1] = w[5] = Interval(0.0);
    w[2] = Q;
    w[3] = Q * (y[1] + gb1[1]);
    w[4] = -(Q * (y[0] + gb1[0]));
    Eigen::Matrix<double, 6, m> mid;
    for (int k = 0; k < 6; ++k)
        for (int c = 0; c < m; ++c) mid(k, c) = W[k][c].mid();
    if (!mid.allFinite()) return kInf;
    const Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix<double, 6, m>> cod(mid);
    if (cod.rank() < m) return kInf;
    const Eigen::Matrix<double, m, 6> C = cod.pseudoInverse();
    if (!C.allFinite()) return kInf;
    return tension_bound<6, m>(C, W, w);
}

double tension_bound_six_rows(const CanonicalRobot& r, const interval::Box& box) {
    return six_row_bound<3>(r, box, {0, 1, 2});
}

double force_bound(const CanonicalRobot& r, const Eigen::Matrix3d& C, const Interval (&A)[3][3]) {
    return tension_bound<3>(C, A, {Interval(0.0), Interval(0.0), Interval(r.load)});
}

// A[k][i]: component k of b_i - a_i over the box; C = mid(A)^-1 when regular.
bool force_rows(const CanonicalRobot& r, const interval::Box& box, Interval (&A)[3][3], Eigen::Matrix3d& C) {
    Eigen::Matrix3d mid;
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
            A[k][i] = box[3 * i + k] - Interval(r.a[i](k));
            mid(k, i) = A[k][i].mid();
        }
    if (!mid.allFinite()) return false;
    Eigen::FullPivLU<Eigen::Matrix3d> lu(mid);
    if (!lu.isInvertible()) return false;
    C = lu.inverse();
    return true;
}

// One preconditioned Gauss-Seidel sweep on A t = (0, 0, Q), narrowing t in place: every solution
// has t = C b + (I - C A) t. False when some t_i becomes empty.
bool gauss_seidel(const CanonicalRobot& r, const Eigen::Matrix3d& C, const Interval (&A)[3][3], Interval (&t)[3]) {
    Interval CA[3][3], Cb[3];
    for (int i = 0; i < 3; ++i) {
        Cb[i] = C(i, 2) * Interval(r.load);  // the right-hand side is (0, 0, Q)
        for (int j = 0; j < 3; ++j) {
            Interval s(0.0);
            for (int k = 0; k < 3; ++k) s += C(i, k) * A[k][j];
            CA[i][j] = s;
        }
    }
    for (int i = 0; i < 3; ++i) {
        Interval s = Cb[i];
        for (int j = 0; j < 3; ++j)
            if (j != i) s -= CA[i][j] * t[j];
        t[i] = interval::intersect_quotient(t[i], s, CA[i][i]);
        if (t[i].is_empty()) return false;
    }
    return true;
}

// One sweep on box (R1 layout); false when some tension interval becomes empty.
bool sweep(const CanonicalRobot& r, interval::Box& box) {
    Interval t[3];
    for (int i = 0; i < 3; ++i) t[i] = box[9 + i] * r.exact.inv_rho[i];
    const bool unbounded = !(std::isfinite(t[0].hi()) && std::isfinite(t[1].hi()) && std::isfinite(t[2].hi()));

    Interval A[3][3];
    Eigen::Matrix3d C;
    const bool regular = force_rows(r, box, A, C);
    if (unbounded) {
        double bound = regular ? force_bound(r, C, A) : kInf;
        if (!std::isfinite(bound)) bound = tension_bound_six_rows(r, box);
        for (int i = 0; i < 3; ++i) t[i] = interval::intersect(t[i], Interval(-bound, bound));
    }
    if (regular && !gauss_seidel(r, C, A, t)) return false;
    for (int i = 0; i < 3; ++i) {
        box[9 + i] = interval::intersect(box[9 + i], t[i] * Interval(r.rho[i]));  // tau = rho t, exact rho
        if (box[9 + i].is_empty()) return false;
    }
    return true;
}

}  // namespace

double equilibrium_tension_bound(const CanonicalRobot& r, const interval::Box& pose, TensionRows rows) {
    if (rows == TensionRows::All) return tension_bound_six_rows(r, pose);
    Interval A[3][3];
    Eigen::Matrix3d C;
    return force_rows(r, pose, A, C) ? force_bound(r, C, A) : kInf;
}

solve::FilterResult contract_tensions(const CanonicalRobot& r, interval::Box& box, const std::array<double, 3>& cap) {
    if (sweep(r, box)) return solve::FilterResult::Kept;
    if (!(std::isfinite(cap[0]) || std::isfinite(cap[1]) || std::isfinite(cap[2]))) return solve::FilterResult::Empty;
    // Would the pose box balance the load with tensions uncapped, all above the cap for some cable?
    // (The sweep left the pose as it was; the box is discarded either way, so its tensions are reused.)
    for (int i = 0; i < 3; ++i) box[9 + i] = Interval(0.0, kInf);
    if (!sweep(r, box)) return solve::FilterResult::Empty;
    for (int i = 0; i < 3; ++i)
        if (box[9 + i].lo() > cap[i]) return solve::FilterResult::EmptyBeyondCap;
    return solve::FilterResult::Empty;
}

solve::FilterResult contract_two_tensions(const CanonicalRobot& r, interval::Box& box, const std::array<double, 3>& cap,
                                          int slack) {
    const int taut[2] = {slack == 0 ? 1 : 0, slack == 2 ? 1 : 2};
    Interval t[2], A[3][2];
    Eigen::Matrix<double, 3, 2> mid;
    for (int c = 0; c < 2; ++c) {
        const int i = taut[c];
        t[c] = box[9 + i] * r.exact.inv_rho[i];
        for (int k = 0; k < 3; ++k) {
            A[k][c] = box[3 * i + k] - Interval(r.a[i](k));
            mid(k, c) = A[k][c].mid();
        }
    }
    bool regular = mid.allFinite();
    Eigen::Matrix<double, 2, 3> C;
    if (regular) {
        const Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix<double, 3, 2>> cod(mid);
        regular = cod.rank() == 2;
        if (regular) C = cod.pseudoInverse();
        regular = regular && C.allFinite();
    }
    const Interval rhs[3] = {Interval(0.0), Interval(0.0), Interval(r.load)};
    if (!(std::isfinite(t[0].hi()) && std::isfinite(t[1].hi()))) {
        // From the force rows; where they do not bound (the cables parallel or opposed over the
        // box), from all six: the moments of two opposed cables are a couple.
        double bound = regular ? tension_bound<3, 2>(C, A, rhs) : kInf;
        if (!std::isfinite(bound)) bound = six_row_bound<2>(r, box, taut);
        for (int c = 0; c < 2; ++c) t[c] = interval::intersect(t[c], Interval(-bound, bound));
        for (int c = 0; c < 2; ++c)
            if (t[c].is_empty()) return solve::FilterResult::Empty;
    }
    if (!regular) {  // nothing more to narrow
        for (int c = 0; c < 2; ++c) box[9 + taut[c]] = interval::intersect(box[9 + taut[c]], t[c] * Interval(r.rho[taut[c]]));
        return solve::FilterResult::Kept;
    }
    // Gauss-Seidel on the preconditioned system: every solution has t = C rhs + (I - C A) t.
    Interval CA[2][2], Cb[2];
    for (int c = 0; c < 2; ++c) {
        Cb[c] = C(c, 2) * Interval(r.load);
        for (int d = 0; d < 2; ++d) {
            Interval v(0.0);
            for (int k = 0; k < 3; ++k) v += C(c, k) * A[k][d];
            CA[c][d] = v;
        }
    }
    for (int c = 0; c < 2; ++c) {
        const Interval s = Cb[c] - CA[c][1 - c] * t[1 - c];
        t[c] = interval::intersect_quotient(t[c], s, CA[c][c]);
        if (t[c].is_empty()) break;
    }
    bool beyond_cap = false;
    for (int c = 0; c < 2; ++c) {
        const int i = taut[c];
        const Interval tau = t[c].is_empty() ? t[c] : interval::intersect(box[9 + i], t[c] * Interval(r.rho[i]));
        if (tau.is_empty()) {
            // Only because of the cap? The sweep without it, on the same pose.
            if (std::isfinite(cap[i])) {
                interval::Box uncapped = box;
                uncapped[9 + taut[0]] = uncapped[9 + taut[1]] = Interval(0.0, kInf);
                std::array<double, 3> none{kInf, kInf, kInf};
                beyond_cap = contract_two_tensions(r, uncapped, none, slack) == solve::FilterResult::Kept &&
                             (uncapped[9 + taut[0]].lo() > cap[taut[0]] || uncapped[9 + taut[1]].lo() > cap[taut[1]]);
            }
            return beyond_cap ? solve::FilterResult::EmptyBeyondCap : solve::FilterResult::Empty;
        }
        box[9 + i] = tau;
    }
    return solve::FilterResult::Kept;
}

solve::FilterResult contract_homogeneous_tensions(const CanonicalRobot& r, interval::Box& box) {
    // w_1 + w_2 + w_3 <= 1, each against the others.
    for (int i = 0; i < 3; ++i) {
        const double rest = (Interval(1.0) - box[9 + (i + 1) % 3] - box[9 + (i + 2) % 3]).hi();
        if (!(rest >= 0.0)) return solve::FilterResult::Empty;
        box[9 + i] = interval::intersect(box[9 + i], Interval(0.0, rest));
        if (box[9 + i].is_empty()) return solve::FilterResult::Empty;
    }
    // The force rows times w_0 = 1 - sum w: sum_i (b_i - a_i) u_i + Q e_z sum_i rho_i u_i = Q e_z
    // with u_i = w_i / rho_i, a linear system M u = Q e_z over the pose box.
    Interval u[3], M[3][3];
    Eigen::Matrix3d mid;
    for (int i = 0; i < 3; ++i) {
        u[i] = box[9 + i] * r.exact.inv_rho[i];
        for (int k = 0; k < 3; ++k) {
            M[k][i] = box[3 * i + k] - Interval(r.a[i](k));
            if (k == 2) M[k][i] += Interval(r.load) * Interval(r.rho[i]);
            mid(k, i) = M[k][i].mid();
        }
    }
    if (!mid.allFinite()) return solve::FilterResult::Kept;
    Eigen::FullPivLU<Eigen::Matrix3d> lu(mid);
    if (!lu.isInvertible()) return solve::FilterResult::Kept;
    if (!gauss_seidel(r, lu.inverse(), M, u)) return solve::FilterResult::Empty;
    for (int i = 0; i < 3; ++i) {
        box[9 + i] = interval::intersect(box[9 + i], u[i] * Interval(r.rho[i]));
        if (box[9 + i].is_empty()) return solve::FilterResult::Empty;
    }
    return solve::FilterResult::Kept;
}

solve::FilterResult enclose_tensions(const CanonicalRobot& r, const interval::Box& pose, std::array<Interval, 3>& tensions) {
    interval::Box box(12);
    for (int i = 0; i < 9; ++i) box[i] = pose[i];
    for (int i = 0; i < 3; ++i) box[9 + i] = tensions[i];
    const solve::FilterResult fit = contract_tensions(r, box, {tensions[0].hi(), tensions[1].hi(), tensions[2].hi()});
    if (fit == solve::FilterResult::Kept)
        for (int i = 0; i < 3; ++i) tensions[i] = box[9 + i];
    return fit;
}

}  // namespace cdpr::model
