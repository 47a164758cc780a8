#include "cdpr/solve/krawczyk.hpp"

#include "cdpr/interval/extended_division.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <utility>
#include <stdexcept>

namespace cdpr::solve {

using interval::Box;
using interval::Interval;
using interval::kMaxDim;

namespace {
using Square = double[kMaxDim][kMaxDim];

// Gauss-Jordan inversion with partial pivoting, in place of a, into inv. False when a pivot is
// below 1e-13 of the largest entry (numerically singular: the preconditioner would be useless).
// Plain loops: for n <= 16 several times cheaper than Eigen's LU + inverse + rcond estimate.
bool invert(Square& a, Square& inv, int n) {
    double scale = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            scale = std::max(scale, std::fabs(a[i][j]));
            inv[i][j] = i == j ? 1.0 : 0.0;
        }
    if (!(scale > 0.0)) return false;
    for (int c = 0; c < n; ++c) {
        int p = c;
        for (int r = c + 1; r < n; ++r)
            if (std::fabs(a[r][c]) > std::fabs(a[p][c])) p = r;
        if (!(std::fabs(a[p][c]) > 1e-13 * scale)) return false;
        if (p != c)
            for (int j = 0; j < n; ++j) {
                std::swap(a[p][j], a[c][j]);
                std::swap(inv[p][j], inv[c][j]);
            }
        const double d = 1.0 / a[c][c];
        for (int j = 0; j < n; ++j) {
            a[c][j] *= d;
            inv[c][j] *= d;
        }
        for (int r = 0; r < n; ++r) {
            if (r == c) continue;
            const double f = a[r][c];
            if (f == 0.0) continue;
            for (int j = 0; j < n; ++j) {
                a[r][j] -= f * a[c][j];
                inv[r][j] -= f * inv[c][j];
            }
        }
    }
    return true;
}
}  // namespace

Krawczyk::Krawczyk(const expr::Tape& tape, bool hansen_sengupta)
    : tape_(&tape), n_(tape.num_vars()), hansen_sengupta_(hansen_sengupta) {
    if (tape.num_equations() < n_) throw std::invalid_argument("Krawczyk needs a square system");
}

bool Krawczyk::krawczyk_image(const Box& box, expr::Workspace& w, bool& excluded, Enclosure enclosure) {
    const int n = n_;
    excluded = false;
    box.midpoint(m_);
    // Where a slope is unbounded (a divisor or root near 0 at the centre, too), the derivative may not be.
    if (enclosure == Enclosure::Slopes && tape_->slopes(box, m_.data(), fm_.data(), J_.data(), w, n)) {
        jacobian_valid_ = true;
    } else {
        jacobian_valid_ = tape_->jacobian(box, fX_.data(), J_.data(), w, n);
        if (!jacobian_valid_) return false;
        Box mbox(n);
        for (int i = 0; i < n; ++i) mbox[i] = Interval(m_[i]);
        tape_->eval(mbox, fm_.data(), w, n);
    }

    // C = mid(J)^-1 in double: any matrix is a valid preconditioner, so no rounding concern.
    Square mid, C;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) mid[i][j] = J_[i * n + j].mid();
    if (!invert(mid, C, n)) return false;

    // X - m lies in [-r_j, r_j] with r_j = mag(X_j - m_j) (m is the midpoint, so this loses
    // nothing but rounding), and then A (X - m) ⊂ ±|A| r for any interval matrix A: the sums below
    // are of non-negative doubles, bounded above by the factor (1 + g) (see below) plus `tiny`.
    // Underflow (the search runs with flush-to-zero, fp_state.hpp): each product and each partial
    // sum of a dot product may lose up to 2^-1022 when flushed (2n - 1 flushes for length n), and
    // a few more in the bound's own operations. `tiny` covers one non-negative sum
    // (2n - 1 flushes + 5 for the scaling and the final additions); `tiny2` the radii that add the
    // error of a signed dot product (2n - 1) to an unsigned one (2n - 1) plus up to 10 operations
    // of their own: (4n + 8) 2^-1022.
    const double g = (n + 4) * 0x1p-52, tiny = (2 * n + 4) * DBL_MIN, tiny2 = (4 * n + 8) * DBL_MIN;
    double r[kMaxDim];
    for (int j = 0; j < n; ++j)
        r[j] = interval::up(std::max(m_[j] - box[j].lo(), box[j].hi() - m_[j]));

    // Mean-value (or slope) form: 0 must lie in f(m) + J(X - m) ⊂ f(m) ± |J| r for every equation.
    for (int e = 0; e < n; ++e) {
        double s = 0.0;
        for (int j = 0; j < n; ++j) s += J_[e * n + j].mag() * r[j];
        s = s * (1.0 + g) + tiny;
        if (fm_[e].lo() > s || fm_[e].hi() < -s) {
            excluded = true;
            return true;
        }
    }

    // I - C J(X) and C f(m) in midpoint-radius form with floating-point matrix products and a
    // rigorous bound on their rounding errors (Rump's method), which is several times cheaper
    // than n^3 interval operations. For a dot product of length n in round-to-nearest (any
    // order, with or without FMA), |fl(a.b) - a.b| <= g_n |a|.|b| with g_n = n u / (1 - n u),
    // u = 2^-53, plus the underflow terms above (tiny2). Below, g = (n + 4) 2^-52 >= 2 g_n covers
    // g_n, the rounding of the bound's own few operations (all on non-negative numbers, so a
    // relative factor (1 + g) covers them), and 2^-52 |mid| the rounding of mid = RN(I - P).
    // The bound B on |C| |Jm| is itself computed in floating point, hence its factor (1 + g).
    double Jm[kMaxDim][kMaxDim], Jr[kMaxDim][kMaxDim], Ca[kMaxDim][kMaxDim];
    double col_max[kMaxDim] = {}, row_sum[kMaxDim] = {};  // max_k |Jm_kj|, sum_k |C_ik|
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j) {
            const Interval& v = J_[k * n + j];
            Jm[k][j] = v.mid();
            Jr[k][j] = interval::up(std::max(v.hi() - Jm[k][j], Jm[k][j] - v.lo()));
            col_max[j] = std::max(col_max[j], std::fabs(Jm[k][j]));
        }
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) {
            Ca[i][k] = std::fabs(C[i][k]);
            row_sum[i] += Ca[i][k];
        }
    for (int i = 0; i < n; ++i) {
        // P = (C Jm)_i., A = (|C| Jr)_i., accumulated row by row (over k, in order) so the loop
        // over j vectorises; |C| |Jm| <= row_sum_i col_max_j bounds the rounding term (it is
        // scaled by g ~ 2^-48, so its looseness does not matter).
        double P[kMaxDim] = {}, A[kMaxDim] = {};
        for (int k = 0; k < n; ++k) {
            const double c = C[i][k], ca = Ca[i][k];
            for (int j = 0; j < n; ++j) {
                P[j] += c * Jm[k][j];
                A[j] += ca * Jr[k][j];
            }
        }
        for (int j = 0; j < n; ++j) {
            const double B = row_sum[i] * col_max[j];
            const double mid = (i == j ? 1.0 : 0.0) - P[j];
            const double rad = (A[j] + g * (1.0 + g) * B) * (1.0 + g) + 0x1p-52 * std::fabs(mid) + tiny2;
            const Interval Mij(interval::down(mid - rad), interval::up(mid + rad));
            M_mag_[i * n + j] = Mij.mag();
            if (i == j) one_minus_M_diag_[i] = Interval(1.0) - Mij;
        }
    }
    for (int i = 0; i < n; ++i) {
        double cf = 0.0, cfa = 0.0, cfr = 0.0;  // C mid(f(m)), |C| |mid f(m)|, |C| rad f(m)
        for (int k = 0; k < n; ++k) {
            const double fmid = fm_[k].mid();
            const double frad = interval::up(std::max(fm_[k].hi() - fmid, fmid - fm_[k].lo()));
            cf += C[i][k] * fmid;
            cfa += Ca[i][k] * std::fabs(fmid);
            cfr += Ca[i][k] * frad;
        }
        const double rad = (cfr + g * cfa) * (1.0 + g) + tiny2;
        Cf_[i] = Interval(interval::down(cf - rad), interval::up(cf + rad));
        // K_i = m_i - (C f(m))_i + sum_j M_ij (X_j - m_j) ⊂ m_i - (C f(m))_i ± |M| r
        double spread = 0.0;
        for (int j = 0; j < n; ++j) spread += M_mag_[i * n + j] * r[j];
        spread = spread * (1.0 + g) + tiny;
        K_[i] = (Interval(m_[i]) - Cf_[i]) + Interval(-spread, spread);
    }
    if (!hansen_sengupta_) return true;
    // Hansen-Sengupta sweep on C J (x - m) = -C f(m), with C J = I - M, started from
    // y = (X ∩ K) - m: y_i <- y_i ∩ (-Cf_i + sum_{j != i} M_ij y_j) / (1 - M_ii). Every zero's
    // y solves the preconditioned linear enclosure, so none is lost. M_ij y_j ⊂ ±|M_ij| |y_j|:
    // M's midpoint is I - C mid(J) ~ 1e-15, so M_ij is all but symmetric about 0 and this loses
    // nothing measurable (Example 1: the same 64,761 boxes) for n^2 products of doubles instead
    // of interval products (2-3 % of the whole search). The sum of non-negative products is
    // bounded by the factor (1 + g) plus `tiny`, as above.
    Interval y[kMaxDim];
    double y_mag[kMaxDim];
    for (int j = 0; j < n; ++j) {
        y[j] = interval::intersect(box[j], K_[j]);
        if (y[j].is_empty()) {
            excluded = true;
            return true;
        }
        y[j] = y[j] - Interval(m_[j]);
        y_mag[j] = y[j].mag();
    }
    for (int i = 0; i < n; ++i) {
        double spread = 0.0;
        for (int j = 0; j < n; ++j)
            if (j != i) spread += M_mag_[i * n + j] * y_mag[j];
        spread = spread * (1.0 + g) + tiny;
        const Interval s = -Cf_[i] + Interval(-spread, spread);
        y[i] = interval::intersect_quotient(y[i], s, one_minus_M_diag_[i]);
        if (y[i].is_empty()) {
            excluded = true;
            return true;
        }
        y_mag[i] = y[i].mag();
        H_[i] = y[i] + Interval(m_[i]);
    }
    return true;
}

Krawczyk::Outcome Krawczyk::step(Box& box, expr::Workspace& w) {
    bool excluded = false;
    if (!krawczyk_image(box, w, excluded, Enclosure::Slopes)) return Outcome::Unknown;
    if (excluded) return Outcome::NoSolution;
    bool inside = true;
    for (int i = 0; i < n_; ++i) {
        inside = inside && box[i].interior_contains(K_[i]);
        box[i] = interval::intersect(box[i], K_[i]);
        if (hansen_sengupta_) box[i] = interval::intersect(box[i], H_[i]);
        if (box[i].is_empty()) return Outcome::NoSolution;
    }
    // The slope image inside the box proves a zero exists; uniqueness needs the derivative.
    // The slopes are kept for the bisector (last_jacobian).
    if (!inside) return Outcome::Unknown;
    const auto slopes = J_;
    const bool unique = proves_unique(box, w);
    J_ = slopes;
    jacobian_valid_ = true;
    return unique ? Outcome::Unique : Outcome::Unknown;
}

bool Krawczyk::proves_unique(const Box& box, expr::Workspace& w) {
    bool excluded = false;
    if (!krawczyk_image(box, w, excluded, Enclosure::Derivatives) || excluded) return false;
    for (int i = 0; i < n_; ++i)
        if (!box[i].interior_contains(K_[i])) return false;
    return true;
}

}  // namespace cdpr::solve
