#include "cdpr/solve/krawczyk.hpp"

#include "cdpr/interval/extended_division.hpp"
#include "cdpr/interval/simd_clones.hpp"
#include "cdpr/solve/quadratic_terms.hpp"
#include "cdpr/solve/sum_bounds.hpp"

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

// Gauss-Jordan inversion with partial pivoting, in place of a, into inv. False when a pivot is
// below 1e-13 of the largest entry (numerically singular: the preconditioner would be useless).
// Plain loops: for n <= 16 several times cheaper than Eigen's LU + inverse + rcond estimate.
CDPR_SIMD_CLONES bool invert(double (&a)[kMaxDim][kMaxDim], double (&inv)[kMaxDim][kMaxDim], int n) {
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
        // Later steps read only the columns of `a` after c (their pivots, factors and updates):
        // only those are updated.
        const double d = 1.0 / a[c][c];
        for (int j = c + 1; j < n; ++j) a[c][j] *= d;
        for (int j = 0; j < n; ++j) inv[c][j] *= d;
        for (int r = 0; r < n; ++r) {
            if (r == c) continue;
            const double f = a[r][c];
            if (f == 0.0) continue;
            for (int j = c + 1; j < n; ++j) a[r][j] -= f * a[c][j];
            for (int j = 0; j < n; ++j) inv[r][j] -= f * inv[c][j];
        }
    }
    return true;
}

}  // namespace

Krawczyk::Krawczyk(const expr::Tape& tape, bool hansen_sengupta)
    : tape_(&tape), n_(tape.num_vars()), hansen_sengupta_(hansen_sengupta) {
    if (tape.num_equations() < n_) throw std::invalid_argument("Krawczyk needs a square system");
    quadratic_ = QuadraticTerms::of(tape);
    if (quadratic_) {
        const std::size_t size = kMaxDim * quadratic_->pairs.size();
        Q_mag_.assign(size, 0.0);
        Q_pos_.assign(size, 0.0);
        Q_neg_.assign(size, 0.0);
    }
}

// r_j r_l as a factor of a further product: flushed to 0 below 2^-1022, it would lose that much
// times a coefficient that may be huge (flush_bound covers 2^-1022 per product, not that), so it
// is taken no smaller than 2^-1022.
double Krawczyk::radius_product(int j, int l) const { return std::max(r_[j] * r_[l], DBL_MIN); }

void Krawczyk::split_jacobian() {
    for (int k = 0; k < n_ * n_; ++k) {
        const Interval& v = J_[k];
        Jm_[k] = v.mid();
        Jr_[k] = interval::up(std::max(v.hi() - Jm_[k], Jm_[k] - v.lo()));
    }
}

// 0 must lie in f(m) + J(X)(X - m) (or S(X, m)(X - m)) ⊂ f(m) ± |J| r for every equation.
bool Krawczyk::excluded_first_order() const {
    const int n = n_;
    const double g = sum_bound(n), tiny = flush_bound(n);
    for (int e = 0; e < n; ++e) {
        double s = 0.0;
        for (int j = 0; j < n; ++j) s += J_[e * n + j].mag() * r_[j];
        s = s * (1.0 + g) + tiny;
        if (fm_[e].lo() > s || fm_[e].hi() < -s) return true;
    }
    return false;
}

// 0 must lie in f_e(m) + J_e(m) d + sum c_ejl d_j d_l with d_j in [-r_j, r_j] and d_j^2 in
// [0, r_j^2] (quadratic_terms.hpp): the squares are one-sided, which the length and distance
// equations, sums of squares, make the most of.
CDPR_SIMD_CLONES bool Krawczyk::excluded_second_order() const {
    const int n = n_;
    double above[kMaxDim], below[kMaxDim];  // the terms' bounds, upward and downward (>= 0)
    for (int e = 0; e < n; ++e) {
        double s = 0.0;
        if (quadratic_->thin) {  // |J_ej| <= |Jm| + Jr: one more rounding per term, in (1 + g)
            for (int j = 0; j < n; ++j) s += (std::fabs(Jm_[e * n + j]) + Jr_[e * n + j]) * r_[j];
        } else {  // J_ holds the tape's J(m)
            for (int j = 0; j < n; ++j) s += J_[e * n + j].mag() * r_[j];
        }
        above[e] = below[e] = s;
    }
    for (const QuadraticTerms::Term& t : quadratic_->terms) {
        if (t.j == t.l) {
            const double rr = radius_product(t.j, t.j);
            above[t.e] += std::max(t.hi, 0.0) * rr;
            below[t.e] += std::max(-t.lo, 0.0) * rr;
        } else {
            const double v = std::max(-t.lo, t.hi) * radius_product(t.j, t.l);
            above[t.e] += v;
            below[t.e] += v;
        }
    }
    const int terms = n + static_cast<int>(quadratic_->terms.size());
    const double g = sum_bound(terms), tiny = flush_bound(terms);
    for (int e = 0; e < n; ++e)
        if (fm_[e].lo() > below[e] * (1.0 + g) + tiny || fm_[e].hi() < -(above[e] * (1.0 + g) + tiny)) return true;
    return false;
}

// From C and the enclosure of J in Jm_, Jr_ (`point`: of J at a point, so thin): M = I - C J (M_mag_,
// M_diag_) and C f(m) (Cf_), in midpoint-radius form with floating-point matrix products and a rigorous bound on their
// rounding errors (Rump's method), which is several times cheaper than n^3 interval operations.
// For a dot product of length n in round-to-nearest (any order, with or without FMA),
// |fl(a.b) - a.b| <= g_n |a|.|b| with g_n = n u / (1 - n u), u = 2^-53, plus the underflow terms
// (the search runs with flush-to-zero, fp_state.hpp): each product and partial sum may lose up to
// 2^-1022, and tiny2 = (4n + 8) 2^-1022 covers the radii that add the error of a signed dot
// product to an unsigned one plus their own operations. Below, g = (n + 4) 2^-52 >= 2 g_n covers
// g_n, the rounding of the bound's own few operations (all on non-negative numbers, so a relative
// factor (1 + g) covers them), and 2^-52 |mid| the rounding of mid = RN(I - P). The bound B on
// |C| |Jm| is itself computed in floating point, hence its factor (1 + g).
CDPR_SIMD_CLONES void Krawczyk::first_order(const double (&C)[kMaxDim][kMaxDim], bool point) {
    const int n = n_;
    const double g = sum_bound(n), tiny2 = (4 * n + 8) * DBL_MIN;
    double Jm[kMaxDim][kMaxDim], Jr[kMaxDim][kMaxDim], Ca[kMaxDim][kMaxDim];
    // max_k |Jm_kj|, max_k Jr_kj, sum_k |C_ik|
    double col_max[kMaxDim] = {}, col_rad_max[kMaxDim] = {}, row_sum[kMaxDim] = {};
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j) {
            Jm[k][j] = Jm_[k * n + j];
            Jr[k][j] = Jr_[k * n + j];
            col_max[j] = std::max(col_max[j], std::fabs(Jm[k][j]));
            col_rad_max[j] = std::max(col_rad_max[j], Jr[k][j]);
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
        double P[kMaxDim], A[kMaxDim];
        for (int j = 0; j < n; ++j) P[j] = C[i][0] * Jm[0][j];
        for (int k = 1; k < n; ++k)
            for (int j = 0; j < n; ++j) P[j] += C[i][k] * Jm[k][j];
        if (point) {
            // J's radii are rounding errors: A_j <= row_sum_i max_k Jr_kj, exact enough for n^2.
            for (int j = 0; j < n; ++j) A[j] = row_sum[i] * col_rad_max[j];
        } else {
            for (int j = 0; j < n; ++j) A[j] = Ca[i][0] * Jr[0][j];
            for (int k = 1; k < n; ++k)
                for (int j = 0; j < n; ++j) A[j] += Ca[i][k] * Jr[k][j];
        }
        for (int j = 0; j < n; ++j) {
            const double B = row_sum[i] * col_max[j];
            const double mid = (i == j ? 1.0 : 0.0) - P[j];
            const double rad = (A[j] + g * (1.0 + g) * B) * (1.0 + g) + 0x1p-52 * std::fabs(mid) + tiny2;
            const Interval Mij(interval::down(mid - rad), interval::up(mid + rad));
            M_mag_[i * n + j] = Mij.mag();
            if (i == j) M_diag_[i] = Mij;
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
    }
}

// The quadratic terms after preconditioning, Q_ip = sum_e C_ie c_ep for each pair p = (j, l):
// C f(m + d) = C f(m) + C J(m) d + sum_p Q_p d_j d_l. Into lower/upper: bounds (>= 0) of
// -min and max of sum_p Q_ip d_j d_l over the box; and M_mag_, M_diag_ widened from I - C J(m)
// to I - C S(X, m) (slopes: the Hessian term halved) or I - C J(X) (derivatives), with
// J_ej(x) = J_ej(m) + sum_l H_ejl d_l, H_ejj = 2 c_ejj and H_ejl = H_elj = c_ejl.
// Loops run over the rows i innermost, so they vectorise.
CDPR_SIMD_CLONES void Krawczyk::second_order(const double (&C)[kMaxDim][kMaxDim], Enclosure enclosure, double* lower, double* upper) {
    const int n = n_;
    const QuadraticTerms& q = *quadratic_;
    const int P = static_cast<int>(q.pairs.size());
    const double g = sum_bound(n), tiny2 = (4 * n + 8) * DBL_MIN, tiny = flush_bound(n);
    double Ct[kMaxDim][kMaxDim], Cta[kMaxDim][kMaxDim];  // C transposed, and |C|
    for (int i = 0; i < n; ++i)
        for (int e = 0; e < n; ++e) {
            Ct[e][i] = C[i][e];
            Cta[e][i] = std::fabs(C[i][e]);
        }
    for (int p = 0; p < P; ++p) {
        // As C f(m) in first_order, at most n terms; started from the first (every pair has
        // one), which spares zeroing the arrays (a measurable cost at this size).
        double qm[kMaxDim], qa[kMaxDim], qr[kMaxDim];
        {
            const QuadraticTerms::Term& t = q.terms[q.pair_begin[p]];
            const double mid = t.mid, mid_abs = std::fabs(t.mid), rad = t.rad;
            for (int i = 0; i < n; ++i) {
                qm[i] = Ct[t.e][i] * mid;
                qa[i] = Cta[t.e][i] * mid_abs;
                qr[i] = Cta[t.e][i] * rad;
            }
        }
        for (int k = q.pair_begin[p] + 1; k < q.pair_begin[p + 1]; ++k) {
            const QuadraticTerms::Term& t = q.terms[k];
            const double mid = t.mid, mid_abs = std::fabs(t.mid), rad = t.rad;
            for (int i = 0; i < n; ++i) {
                qm[i] += Ct[t.e][i] * mid;
                qa[i] += Cta[t.e][i] * mid_abs;
                qr[i] += Cta[t.e][i] * rad;
            }
        }
        double* mag = &Q_mag_[p * kMaxDim];
        for (int i = 0; i < n; ++i) {
            // |Q_ip| <= |qm| + rad: a sum of two non-negative doubles, >= rad >= 2^-1022 (no
            // flush), whose rounding the (1 + g) of every sum it enters covers.
            const double rad = (qr[i] + g * qa[i]) * (1.0 + g) + tiny2;
            mag[i] = std::fabs(qm[i]) + rad;
        }
        if (q.pairs[p].first == q.pairs[p].second) {
            double* pos = &Q_pos_[p * kMaxDim];
            double* neg = &Q_neg_[p * kMaxDim];
            for (int i = 0; i < n; ++i) {
                const double rad = (qr[i] + g * qa[i]) * (1.0 + g) + tiny2;
                pos[i] = std::max(interval::up(qm[i] + rad), 0.0);
                neg[i] = std::max(-interval::down(qm[i] - rad), 0.0);
            }
        }
    }
    double up[kMaxDim] = {}, down[kMaxDim] = {};
    double Ms[kMaxDim][kMaxDim] = {};  // Ms[j][i] >= sum_l |Q_i(jl)| r_l (H's scale)
    for (int p = 0; p < P; ++p) {
        const auto [j, l] = q.pairs[p];
        const double* mag = &Q_mag_[p * kMaxDim];
        if (j == l) {
            const double rr = radius_product(j, j), r2 = 2.0 * r_[j];
            const double* pos = &Q_pos_[p * kMaxDim];
            const double* neg = &Q_neg_[p * kMaxDim];
            for (int i = 0; i < n; ++i) {
                up[i] += pos[i] * rr;
                down[i] += neg[i] * rr;
                Ms[j][i] += mag[i] * r2;
            }
        } else {
            const double rr = radius_product(j, l), rj = r_[j], rl = r_[l];
            for (int i = 0; i < n; ++i) {
                const double v = mag[i] * rr;
                up[i] += v;
                down[i] += v;
                Ms[j][i] += mag[i] * rl;
                Ms[l][i] += mag[i] * rj;
            }
        }
    }
    // Each term above has up to three roundings (its factors, its product) before the sum.
    const double gP = sum_bound(P), tinyP = flush_bound(P);
    const double half = enclosure == Enclosure::Slopes ? 0.5 : 1.0;
    for (int i = 0; i < n; ++i) {
        upper[i] = up[i] * (1.0 + gP) + tinyP;
        lower[i] = down[i] * (1.0 + gP) + tinyP;
        for (int j = 0; j < n; ++j) {
            const double widen = half * (Ms[j][i] * (1.0 + g) + tiny);  // 0.5 x: exact or flushed (< tiny)
            M_mag_[i * n + j] = (M_mag_[i * n + j] + widen) * (1.0 + g) + tiny;
            if (i == j) M_diag_[i] = M_diag_[i] + Interval(-widen, widen);
        }
    }
}

CDPR_SIMD_CLONES bool Krawczyk::krawczyk_image(const Box& box, expr::Workspace& w, bool& excluded, Enclosure enclosure) {
    const int n = n_;
    excluded = false;
    box.midpoint(m_);
    // X - m lies in [-r_j, r_j] with r_j = mag(X_j - m_j) (m is the midpoint, so this loses
    // nothing but rounding).
    for (int j = 0; j < n; ++j) r_[j] = interval::up(std::max(m_[j] - box[j].lo(), box[j].hi() - m_[j]));
    auto centre = [&] {
        Box mbox(n);
        for (int i = 0; i < n; ++i) mbox[i] = Interval(m_[i]);
        return mbox;
    };
    if (quadratic_) {
        // f(m) and J(m), from the coefficients (no tape pass) where they are thin: the
        // quadratic terms carry the rest, exactly.
        if (quadratic_->thin) {
            jacobian_valid_ = quadratic_->at(m_.data(), fm_.data(), Jm_.data(), Jr_.data());
        } else {
            jacobian_valid_ = tape_->jacobian(centre(), fm_.data(), J_.data(), w, n);
            if (jacobian_valid_) split_jacobian();
        }
        if (!jacobian_valid_) return false;
        slopes_pending_ = true;
        if (excluded_second_order()) {
            excluded = true;
            return true;
        }
    } else {
        slopes_pending_ = false;
        // Where a slope is unbounded (a divisor or root near 0 at the centre, too), the derivative may not be.
        if (enclosure == Enclosure::Slopes && tape_->slopes(box, m_.data(), fm_.data(), J_.data(), w, n)) {
            jacobian_valid_ = true;
        } else {
            jacobian_valid_ = tape_->jacobian(box, fX_.data(), J_.data(), w, n);
            if (!jacobian_valid_) return false;
            tape_->eval(centre(), fm_.data(), w, n);
        }
        if (excluded_first_order()) {
            excluded = true;
            return true;
        }
        split_jacobian();
    }

    // C = mid(J)^-1 in double: any matrix is a valid preconditioner, so no rounding concern.
    double mid[kMaxDim][kMaxDim], C[kMaxDim][kMaxDim];
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) mid[i][j] = Jm_[i * n + j];
    if (!invert(mid, C, n)) return false;
    first_order(C, quadratic_.has_value());

    // K_i = m_i - (C f(m))_i + sum_j M_ij (X_j - m_j) ⊂ m_i - (C f(m))_i ± |M| r, and with the
    // quadratic terms, for slopes, m_i - (C f(m))_i + (I - C J(m))_i. d - sum_p Q_ip d_j d_l.
    // Sums of non-negative products: bounded by the factor (1 + g) plus `tiny`.
    const double g = sum_bound(n), tiny = flush_bound(n);
    double lower[kMaxDim] = {}, upper[kMaxDim] = {};
    const bool second = quadratic_ && enclosure == Enclosure::Slopes;
    double first_spread[kMaxDim];
    if (second)
        for (int i = 0; i < n; ++i) {
            double spread = 0.0;
            for (int j = 0; j < n; ++j) spread += M_mag_[i * n + j] * r_[j];
            first_spread[i] = spread * (1.0 + g) + tiny;
        }
    if (quadratic_) second_order(C, enclosure, lower, upper);
    for (int i = 0; i < n; ++i) {
        double below, above;
        if (second) {
            below = interval::up(first_spread[i] + upper[i]);
            above = interval::up(first_spread[i] + lower[i]);
        } else {
            double spread = 0.0;
            for (int j = 0; j < n; ++j) spread += M_mag_[i * n + j] * r_[j];
            below = above = spread * (1.0 + g) + tiny;
        }
        K_[i] = (Interval(m_[i]) - Cf_[i]) + Interval(-below, above);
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
        y[i] = interval::intersect_quotient(y[i], s, Interval(1.0) - M_diag_[i]);
        if (y[i].is_empty()) {
            excluded = true;
            return true;
        }
        y_mag[i] = y[i].mag();
        H_[i] = y[i] + Interval(m_[i]);
    }
    return true;
}

// With the quadratic terms J(m) is known after a step (in Jm_, Jr_ where the terms are thin,
// else in J_ too); the slope matrix over the box, S_ej = J_ej(m) + sum_l H_ejl d_l / 2, is made
// from it only when asked for (the smear bisector).
const interval::Interval* Krawczyk::last_jacobian() {
    if (slopes_pending_) {
        slopes_pending_ = false;
        const int n = n_;
        if (quadratic_->thin)
            for (int k = 0; k < n * n; ++k)
                J_[k] = Jm_[k] == 0.0 && Jr_[k] == 0.0
                            ? Interval(0.0)  // no term reaches it: exactly 0
                            : Interval(interval::down(Jm_[k] - Jr_[k]), interval::up(Jm_[k] + Jr_[k]));
        for (const QuadraticTerms::Term& t : quadratic_->terms) {
            const Interval c(t.lo, t.hi);
            if (t.j == t.l) {
                J_[t.e * n + t.j] += c * Interval(-r_[t.j], r_[t.j]);
            } else {
                J_[t.e * n + t.j] += Interval(0.5) * c * Interval(-r_[t.l], r_[t.l]);
                J_[t.e * n + t.l] += Interval(0.5) * c * Interval(-r_[t.j], r_[t.j]);
            }
        }
    }
    return J_.data();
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
    const auto slopes_mid = Jm_, slopes_rad = Jr_;
    const auto radii = r_;
    const bool pending = slopes_pending_;
    const bool unique = proves_unique(box, w);
    J_ = slopes;
    Jm_ = slopes_mid;
    Jr_ = slopes_rad;
    r_ = radii;
    slopes_pending_ = pending;
    jacobian_valid_ = true;
    return unique ? Outcome::Unique : Outcome::Unknown;
}

std::optional<Box> Krawczyk::image(const Box& box, expr::Workspace& w) {
    bool excluded = false;
    if (!krawczyk_image(box, w, excluded, Enclosure::Derivatives) || excluded) return std::nullopt;
    Box k = box;
    for (int i = 0; i < n_; ++i) k[i] = K_[i];
    return k;
}

bool Krawczyk::proves_unique(const Box& box, expr::Workspace& w) {
    bool excluded = false;
    if (!krawczyk_image(box, w, excluded, Enclosure::Derivatives) || excluded) return false;
    for (int i = 0; i < n_; ++i)
        if (!box[i].interior_contains(K_[i])) return false;
    return true;
}

}  // namespace cdpr::solve
