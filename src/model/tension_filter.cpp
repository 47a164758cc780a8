#include "cdpr/model/tension_filter.hpp"

#include <Eigen/Dense>

#include "cdpr/interval/extended_division.hpp"

namespace cdpr::model {

using interval::Interval;

bool contract_tensions(const CanonicalRobot& r, interval::Box& box) {
    Interval A[3][3];  // A[k][i]: component k of b_i - a_i
    Eigen::Matrix3d mid;
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) {
            A[k][i] = box[3 * i + k] - Interval(r.a[i](k));
            mid(k, i) = A[k][i].mid();
        }
    Eigen::FullPivLU<Eigen::Matrix3d> lu(mid);
    if (!lu.isInvertible()) return true;
    const Eigen::Matrix3d C = lu.inverse();

    Interval t[3];
    for (int i = 0; i < 3; ++i) t[i] = box[9 + i] * r.exact.inv_rho[i];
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
    for (int i = 0; i < 3; ++i) {
        box[9 + i] = interval::intersect(box[9 + i], t[i] * Interval(r.rho[i]));  // tau = rho t, exact rho
        if (box[9 + i].is_empty()) return false;
    }
    return true;
}

bool enclose_tensions(const CanonicalRobot& r, const interval::Box& pose, std::array<Interval, 3>& tensions) {
    interval::Box box(12);
    for (int i = 0; i < 9; ++i) box[i] = pose[i];
    for (int i = 0; i < 3; ++i) box[9 + i] = tensions[i];
    if (!contract_tensions(r, box)) return false;
    for (int i = 0; i < 3; ++i) tensions[i] = box[9 + i];
    return true;
}

}  // namespace cdpr::model
