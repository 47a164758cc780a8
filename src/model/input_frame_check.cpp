#include "cdpr/model/input_frame_check.hpp"

#include <cmath>

#include "cdpr/interval/fp_state.hpp"
#include "cdpr/model/canonical_robot.hpp"
#include "cdpr/solve/krawczyk.hpp"

namespace cdpr::model {

using expr::Expr;
using interval::Box;
using interval::Interval;

namespace {

expr::Tape build_tape(const Instance& in, const ExactConstants& exact, int slack) {
    const interval::ScopedFpState fp;
    const Robot& r = in.robot;
    expr::Graph g;
    auto c = [&](const Interval& v) { return expr::constant(g, v); };
    Expr y[12];
    for (int i = 0; i < 12; ++i) y[i] = expr::variable(g, i);
    auto b = [&](int i, int k) { return y[3 * i + k]; };
    auto dist2 = [&](int i, int j) { return sqr(b(i, 0) - b(j, 0)) + sqr(b(i, 1) - b(j, 1)) + sqr(b(i, 2) - b(j, 2)); };
    std::vector<Expr> f;
    f.push_back(dist2(1, 0) - c(exact.d2_norm2));
    f.push_back(dist2(2, 0) - c(exact.d3_norm2));
    f.push_back(dist2(2, 1) - c(exact.d32_norm2));
    for (int i = 0; i < 3; ++i) {
        f.push_back(sqr(b(i, 0) - c(r.base[i](0))) + sqr(b(i, 1) - c(r.base[i](1))) + sqr(b(i, 2) - c(r.base[i](2))) -
                    c(exact.rho2[i]));
        if (i == slack) f.back() = f.back() + y[9 + i];  // its slot: s_j = rho_j^2 - |b_j - A_j|^2
    }
    // Cable i pulls with (tau_i / rho_i)(A_i - b_i); the load L acts at g; moments about A1.
    Expr t[3];
    for (int i = 0; i < 3; ++i) t[i] = y[9 + i] * c(exact.inv_rho[i]);
    Expr u[3], v[3], gr[3], pull[3][3], arm[3][3];  // gr = g - A1
    for (int k = 0; k < 3; ++k) {
        u[k] = b(1, k) - b(0, k);
        v[k] = b(2, k) - b(0, k);
    }
    const Expr uv[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    for (int k = 0; k < 3; ++k) {
        gr[k] = (b(0, k) - c(r.base[0](k))) + c(exact.alpha) * u[k] + c(exact.beta) * v[k] + c(exact.gamma) * uv[k];
        for (int i = 0; i < 3; ++i) {
            pull[i][k] = c(r.base[i](k)) - b(i, k);
            arm[i][k] = b(i, k) - c(r.base[0](k));
        }
    }
    for (int k = 0; k < 3; ++k) {
        Expr s = c(r.load(k));
        for (int i = 0; i < 3; ++i)
            if (i != slack) s = s + t[i] * pull[i][k];
        f.push_back(s);
    }
    for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        Expr s = gr[k1] * c(r.load(k2)) - gr[k2] * c(r.load(k1));
        for (int i = 0; i < 3; ++i)
            if (i != slack) s = s + t[i] * (arm[i][k1] * pull[i][k2] - arm[i][k2] * pull[i][k1]);
        f.push_back(s);
    }
    return expr::Tape(g, f, 12);
}

// The constants of every length triple between those of `a` and `b`: rho^2 and 1/rho are
// monotone in rho > 0, so the hull of their enclosures at the two ends holds them all.
ExactConstants hull_of(const Instance& a, const Instance& b) {
    const interval::ScopedFpState fp;
    ExactConstants h = exact_constants(a);
    const ExactConstants e = exact_constants(b);
    for (int i = 0; i < 3; ++i) {
        h.rho2[i] = interval::hull(h.rho2[i], e.rho2[i]);
        h.inv_rho[i] = interval::hull(h.inv_rho[i], e.inv_rho[i]);
    }
    return h;
}

}  // namespace

InputFrameCheck::InputFrameCheck(const Instance& instance, int slack)
    : tape_(build_tape(instance, exact_constants(instance), slack)) {}

InputFrameCheck::InputFrameCheck(const Instance& from, const Instance& to, int slack)
    : tape_(build_tape(from, hull_of(from, to), slack)) {}

bool InputFrameCheck::proves_unique(const Box& box) const {
    const interval::ScopedFpState fp;
    solve::Krawczyk krawczyk(tape_);
    expr::Workspace w;
    tape_.prepare(w);
    return krawczyk.proves_unique(box, w);
}

std::optional<Box> InputFrameCheck::proves_unique_around(const Box& start) const {
    const interval::ScopedFpState fp;
    solve::Krawczyk krawczyk(tape_);
    expr::Workspace w;
    tape_.prepare(w);
    Box x = start;
    for (int it = 0; it < 12; ++it) {
        const std::optional<Box> k = krawczyk.image(x, w);
        if (!k) return std::nullopt;
        bool inside = true;
        for (std::size_t i = 0; i < x.size() && inside; ++i) inside = x[i].interior_contains((*k)[i]);
        if (inside) return x;
        // Epsilon-inflation: the image (with `start`, which the box must hold), widened by a tenth
        // of each width and a little. (Growing the last box instead widens every coordinate each
        // time, and one that the others feed may then never fit.)
        for (std::size_t i = 0; i < x.size(); ++i) {
            const Interval h = interval::hull(start[i], (*k)[i]);
            const double r = 0.1 * h.width() + 1e-12 * (1.0 + std::fabs(h.mid()));
            x[i] = {interval::down(h.lo() - r), interval::up(h.hi() + r)};
        }
    }
    return std::nullopt;
}

std::optional<Box> InputFrameCheck::verify(const Box& enclosure) const {
    const interval::ScopedFpState fp;
    solve::Krawczyk krawczyk(tape_);
    expr::Workspace w;
    tape_.prepare(w);
    // The mapping from the canonical frame widened the box and the canonical problem's root is
    // not exactly this one: try the box as it is, then slightly inflated copies.
    for (const double scale : {0.0, 1e-12, 1e-10, 1e-8, 1e-6}) {
        Box trial = enclosure;
        for (std::size_t i = 0; i < trial.size(); ++i) {
            const double r = std::max(enclosure[i].width(), scale * (1.0 + std::fabs(enclosure[i].mid())));
            if (scale > 0.0) trial[i] = {interval::down(enclosure[i].lo() - r), interval::up(enclosure[i].hi() + r)};
        }
        if (!krawczyk.proves_unique(trial, w)) continue;
        // Exactly one root in trial; Krawczyk steps keep it and narrow the box around it.
        for (int it = 0; it < 8; ++it) {
            Box next = trial;
            if (krawczyk.step(next, w) == solve::Krawczyk::Outcome::NoSolution) return std::nullopt;  // cannot happen
            const bool shrunk = next.max_width() < 0.5 * trial.max_width();
            trial = next;
            if (!shrunk) break;
        }
        return trial;
    }
    return std::nullopt;
}

}  // namespace cdpr::model
