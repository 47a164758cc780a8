#include "cdpr/solve/quadratic_terms.hpp"

#include <algorithm>
#include <cmath>

#include "cdpr/interval/fp_state.hpp"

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
    // H[(e * n + j) * n + l] ⊇ d^2 f_e / dx_j dx_l
    std::vector<Interval> H(static_cast<std::size_t>(n) * n * n);
    for (int l = 0; l < n; ++l) {
        point[l] = Interval(1.0);
        if (!tape.jacobian(point, f.data(), Jl.data(), w, n)) return std::nullopt;
        point[l] = Interval(0.0);
        for (int k = 0; k < n * n; ++k) H[k * n + l] = Jl[k] - J0[k];
    }
    // Which second derivatives are identically 0, from the formulas (their enclosures above are
    // not exactly 0: the outward rounding widens every difference).
    std::vector<char> depends(static_cast<std::size_t>(n) * n * n, 0);  // d f_e/dx_j depends on x_l
    for (int e = 0; e < n; ++e)
        for (int j = 0; j < n; ++j)
            for (const int l : tape.variables_of_derivative(e, j)) depends[(e * n + j) * n + l] = 1;
    QuadraticTerms q;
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
            }
            if (static_cast<int>(q.terms.size()) > first) {
                q.pairs.emplace_back(j, l);
                q.pair_begin.push_back(first);
            }
        }
    q.pair_begin.push_back(static_cast<int>(q.terms.size()));
    return q;
}

}  // namespace cdpr::solve
