#pragma once
// An enclosure of the solution of a 3x3 linear system A x = b whose entries are intervals (the
// solution for every A in A, b in b), or nullopt when A is not proved regular.
//
// How: x~ = C mid(b) with C = mid(A)^-1 in double (any C would do), then every solution is
// x~ + e with e = C r + (I - C A) e for r = b - A x~ (interval arithmetic). With
// d = || I - C A ||_inf < 1 (an upper bound), |e|_inf <= || C r ||_inf / (1 - d) =: eps, so e lies
// in E = [-eps, eps]^3, and then in C r + (I - C A) E (one refinement). This is Krawczyk's
// operator for a linear system; d < 1 also proves every A in A regular.
#include <array>
#include <optional>

#include <Eigen/Dense>

#include "cdpr/interval/interval.hpp"

namespace cdpr::interval {

using Matrix3I = std::array<std::array<Interval, 3>, 3>;
using Vector3I = std::array<Interval, 3>;

inline std::optional<Vector3I> verified_solve3(const Matrix3I& A, const Vector3I& b) {
    Eigen::Matrix3d mid;
    Eigen::Vector3d bmid;
    for (int i = 0; i < 3; ++i) {
        bmid(i) = b[i].mid();
        for (int j = 0; j < 3; ++j) mid(i, j) = A[i][j].mid();
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(mid);
    if (!lu.isInvertible()) return std::nullopt;
    const Eigen::Matrix3d C = lu.inverse();
    const Eigen::Vector3d x = lu.solve(bmid);
    Vector3I Cr;
    Matrix3I D;  // I - C A
    double d = 0.0, cr = 0.0;
    Vector3I r;
    for (int i = 0; i < 3; ++i) {
        r[i] = b[i];
        for (int j = 0; j < 3; ++j) r[i] -= A[i][j] * Interval(x(j));
    }
    for (int i = 0; i < 3; ++i) {
        Cr[i] = Interval(0.0);
        Interval row(0.0);
        for (int k = 0; k < 3; ++k) Cr[i] += C(i, k) * r[k];
        for (int j = 0; j < 3; ++j) {
            Interval s(i == j ? 1.0 : 0.0);
            for (int k = 0; k < 3; ++k) s -= C(i, k) * A[k][j];
            D[i][j] = s;
            row += Interval(s.mag());
        }
        d = std::max(d, row.hi());
        cr = std::max(cr, Cr[i].mag());
    }
    if (!(d < 1.0)) return std::nullopt;
    const double eps = (Interval(cr) / (Interval(1.0) - Interval(d))).hi();
    Vector3I out;
    for (int i = 0; i < 3; ++i) {
        Interval e = Cr[i];
        for (int j = 0; j < 3; ++j) e += D[i][j] * Interval(-eps, eps);
        out[i] = Interval(x(i)) + intersect(e, Interval(-eps, eps));
    }
    return out;
}

}  // namespace cdpr::interval
