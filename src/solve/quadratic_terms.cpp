#include "cdpr/solve/quadratic_terms.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "cdpr/interval/fp_state.hpp"
#include "cdpr/solve/sum_bounds.hpp"

namespace cdpr::solve {

using interval::Box;
using interval::Interval;

std::optional<QuadraticTerms> QuadraticTerms::of(const expr::Tape& tape) {
    const int n = tape.num_vars();
    if (tape.num_equations() < n) return std::nullopt;
    for (int e = 0; e < n; ++e) {
        const int d = tape.polynomial_degree(e);
        if (d < 0 || d > 2) return std::nullopt;
    }
    const interval::ScopedFpState fp;  // the interval operations' rounding rule needs it
    expr::Workspace w;
    tape.prepare(w);
    std::vector<Interval> f(n), J0(static_cast<std::size_t>(n) * n), Jl(J0.size());
    Box point(n);
    for (int i = 0; i < n; ++i) point[i] = Interval(0.0);
    if (!tape.jacobian(point, f.data(), J0.data(), w, n)) return std::nullopt;
    QuadraticTerms q;
    q.n = n;
    auto mid_rad = [](const Interval& c) {
        const double mid = c.mid();
        return std::pair{mid, interval::up(std::max(c.hi() - mid, mid - c.lo()))};
    };
    std::vector<char> used(static_cast<std::size_t>(n) * n, 0);  // J_ej has a term
    std::vector<double> f0_rad;
    for (int e = 0; e < n; ++e) {
        if (!std::isfinite(f[e].lo()) || !std::isfinite(f[e].hi())) return std::nullopt;
        const auto [mid, rad] = mid_rad(f[e]);
        q.f0_mid.push_back(mid);
        f0_rad.push_back(rad);
        for (int j = 0; j < n; ++j) {
            const Interval& c = J0[e * n + j];
            if (!std::isfinite(c.lo()) || !std::isfinite(c.hi())) return std::nullopt;
            if (c.lo() == 0.0 && c.hi() == 0.0) continue;
            const auto [cm, cr] = mid_rad(c);
            q.linear.push_back({e, j, cm, cr});
            used[e * n + j] = 1;
        }
    }
    // H[(e * n + j) * n + l] ⊇ d^2 f_e / dx_j dx_l = (J_ej(t e_l) - J_ej(0)) / t. With t = 2^20
    // (the division is exact) the widening of J(0), on the scale of the robot, is divided by t
    // too: each coefficient is known to about its own rounding, not to that of J(0) (with t = 1,
    // a coefficient 1 next to |J(0)| = 2000 was 1 ± 1e-12).
    constexpr double t = 0x1p20;
    std::vector<Interval> H(static_cast<std::size_t>(n) * n * n);
    for (int l = 0; l < n; ++l) {
        point[l] = Interval(t);
        if (!tape.jacobian(point, f.data(), Jl.data(), w, n)) return std::nullopt;
        point[l] = Interval(0.0);
        for (int k = 0; k < n * n; ++k) H[k * n + l] = (Jl[k] - J0[k]) / Interval(t);
    }
    // Which second derivatives are identically 0, from the formulas (their enclosures above are
    // not exactly 0: the outward rounding widens every difference).
    std::vector<char> depends(static_cast<std::size_t>(n) * n * n, 0);  // d f_e/dx_j depends on x_l
    for (int e = 0; e < n; ++e)
        for (int j = 0; j < n; ++j)
            for (const int l : tape.variables_of_derivative(e, j)) depends[(e * n + j) * n + l] = 1;
    for (int j = 0; j < n; ++j)
        for (int l = j; l < n; ++l) {
            const int first = static_cast<int>(q.terms.size());
            for (int e = 0; e < n; ++e) {
                if (!depends[(e * n + j) * n + l] && !depends[(e * n + l) * n + j]) continue;
                // Both enclose the same exact second derivative; an empty meet cannot happen in
                // exact terms, so it means the tape is not what its degree says: give up.
                Interval c = interval::intersect(H[(e * n + j) * n + l], H[(e * n + l) * n + j]);
                if (c.is_empty() || !std::isfinite(c.lo()) || !std::isfinite(c.hi())) return std::nullopt;
                if (j == l) c = Interval(0.5) * c;  // exact but for underflow, which * rounds outward
                if (c.lo() == 0.0 && c.hi() == 0.0) continue;
                const double mid = c.mid();
                q.terms.push_back({e, j, l, c.lo(), c.hi(), mid, interval::up(std::max(c.hi() - mid, mid - c.lo()))});
                used[e * n + j] = used[e * n + l] = 1;
            }
            if (static_cast<int>(q.terms.size()) > first) {
                q.pairs.emplace_back(j, l);
                q.pair_begin.push_back(first);
            }
        }
    q.pair_begin.push_back(static_cast<int>(q.terms.size()));
    std::vector<int> slot(used.size(), -1);
    for (int k = 0; k < n * n; ++k)
        if (used[k]) {
            slot[k] = static_cast<int>(q.slot_entry.size());
            q.slot_entry.push_back(k);
            q.slot_row.push_back(k / n);
        }
    // The rounding bounds of at(), per equation (its comment gives the argument).
    std::vector<int> summands(n, 1);
    for (const Linear& a : q.linear) ++summands[a.e];
    for (const Term& t : q.terms) ++summands[t.e];
    for (int e = 0; e < n; ++e) {
        q.row_g.push_back(sum_bound(summands[e]));
        q.row_tiny.push_back((4 * summands[e] + 8) * DBL_MIN);
    }
    // Thin: each row's radii within 2^-40 of its largest coefficient (relative to the row, as a
    // coefficient near 0 after cancellation keeps the rounding of the larger ones).
    std::vector<double> row_mid(n, 0.0), row_rad(n, 0.0);
    auto weight = [&](int e, double mid, double rad) {
        row_mid[e] = std::max(row_mid[e], std::fabs(mid));
        row_rad[e] = std::max(row_rad[e], rad);
        return interval::up(rad + interval::up(q.row_g[e] * std::fabs(mid)));
    };
    for (int e = 0; e < n; ++e) q.f0_weight.push_back(weight(e, q.f0_mid[e], f0_rad[e]));
    for (Linear& a : q.linear) {
        a.slot = slot[a.e * n + a.j];
        a.weight = weight(a.e, a.mid, a.rad);
    }
    q.row_flush.assign(n, 0.0);
    for (Term& t : q.terms) {
        t.slot_j = slot[t.e * n + t.j];
        t.slot_l = slot[t.e * n + t.l];
        t.weight = weight(t.e, t.mid, t.rad);
        q.row_flush[t.e] = interval::up(q.row_flush[t.e] + interval::up(std::fabs(t.mid) + t.weight));
    }
    for (int e = 0; e < n; ++e) q.thin = q.thin && row_rad[e] <= 0x1p-40 * row_mid[e] + DBL_MIN;
    return q;
}

// Each sum below, f_e(m) and J_ej(m) (whose summands are among those of row e), is
// sum_k c_k P_k with c_k in [mid_k - rad_k, mid_k + rad_k] and P_k a product of at most two
// coordinates of m (or the factor 2 x_j of a square's derivative). It computes p_k = fl(P_k),
// S = fl(sum fl(mid_k p_k)) and B = fl(sum w_k |p_k|) with w_k >= rad_k + g |mid_k| (weight, set
// in of()), g = sum_bound(N) for the N summands of the row. Then |S - sum mid_k P_k| <=
// g sum |mid_k| |P_k| (at most three roundings per summand, sum_bounds.hpp), the coefficients add
// sum rad_k |P_k|, and B (1 + g) >= sum w_k |P_k| (non-negative terms, rounded). Under
// flush-to-zero a product may lose 2^-1022: a summand then loses at most |mid_k| 2^-1022 (p_k
// flushed before mid_k multiplies it) and its bound w_k 2^-1022, which row_flush (the sum of
// |mid_k| + w_k over the row's terms of degree 2: their products of two coordinates, and 2 m_j
// of a square's derivative, which flushes for a subnormal m_j) times 2^-1022 covers; row_tiny =
// (4 N + 8) 2^-1022 covers every other flushed product and partial sum, as Krawczyk's tiny2
// (krawczyk.cpp). The few roundings of rad itself fall within g's margin over gamma_{N+1}.
bool QuadraticTerms::at(const double* m, Interval* f, double* J_mid, double* J_rad) const {
    using interval::kMaxDim;
    const int slots = static_cast<int>(slot_entry.size());
    double fs[kMaxDim], fb[kMaxDim];                      // S and B of f_e
    double Js[kMaxDim * kMaxDim], Jb[kMaxDim * kMaxDim];  // S and B of each slot of J
    for (int e = 0; e < n; ++e) {
        fs[e] = f0_mid[e];
        fb[e] = f0_weight[e];
    }
    for (int k = 0; k < slots; ++k) Js[k] = Jb[k] = 0.0;
    for (const Linear& a : linear) {
        const double x = m[a.j];
        fs[a.e] += a.mid * x;
        fb[a.e] += a.weight * std::fabs(x);
        Js[a.slot] += a.mid;
        Jb[a.slot] += a.weight;
    }
    for (const Term& t : terms) {
        const double mj = m[t.j], ml = m[t.l];
        const double p = mj * ml;
        fs[t.e] += t.mid * p;
        fb[t.e] += t.weight * std::fabs(p);
        if (t.j == t.l) {  // d/dx_j c x_j^2 = c (2 x_j)
            const double d = 2.0 * mj;
            Js[t.slot_j] += t.mid * d;
            Jb[t.slot_j] += t.weight * std::fabs(d);
        } else {  // d/dx_j c x_j x_l = c x_l, d/dx_l = c x_j
            Js[t.slot_j] += t.mid * ml;
            Jb[t.slot_j] += t.weight * std::fabs(ml);
            Js[t.slot_l] += t.mid * mj;
            Jb[t.slot_l] += t.weight * std::fabs(mj);
        }
    }
    double absolute[kMaxDim];
    bool finite = true;
    for (int e = 0; e < n; ++e) {
        absolute[e] = row_tiny[e] + row_flush[e] * DBL_MIN;
        const double rad = fb[e] * (1.0 + row_g[e]) + absolute[e];
        f[e] = Interval(interval::down(fs[e] - rad), interval::up(fs[e] + rad));
        finite = finite && std::isfinite(f[e].lo()) && std::isfinite(f[e].hi());
    }
    for (int k = 0; k < n * n; ++k) J_mid[k] = J_rad[k] = 0.0;
    for (int k = 0; k < slots; ++k) {
        const int entry = slot_entry[k], e = slot_row[k];
        J_mid[entry] = Js[k];
        J_rad[entry] = interval::up(Jb[k] * (1.0 + row_g[e]) + absolute[e]);
        finite = finite && std::isfinite(std::fabs(Js[k]) + J_rad[entry]);
    }
    return finite;
}

}  // namespace cdpr::solve
