// Outward-rounding rule benchmark (not a CTest test; run build/tests/bench/bench_rounding).
//
// Same workload for each rule: N interval multiply-adds (default 10^7), evaluating the quadratic
// p(x) = (c2*x + c1)*x + c0 by Horner's scheme (two multiply-adds per evaluation) over a fixed
// set of random boxes x with interval coefficients. The results are accumulated into sums that
// are printed, so nothing is optimised away. Rules compared:
//   project    : cdpr::interval::down/up (rounding.hpp): r -/+ (|r|*2^-51 + 2^-1022)
//   nextafter  : std::nextafter(r, -inf) / std::nextafter(r, +inf) on each bound
//   upward     : the processor's rounding mode set to upward once per run (as a search would set
//                it once), each lower bound computed by negation, -((-a) - b) and -max((-a) b);
//                this file is compiled with -frounding-math so that GCC keeps the negations
//   none       : no widening at all (unsound, round to nearest): the floor any rule's cost is
//                measured against
// all through the same local Interval-like type (the formulas of interval.hpp), plus the
// project's own cdpr::interval::Interval as a check that the local copy is representative.
// Prints the median of 7 repeats (the rules interleaved within each repeat), ns per
// multiply-add, the ratios to the project rule, and (untimed) how much wider the project rule's
// enclosures of p(x) are than nextafter's.
//
// Usage: bench_rounding [multiply-adds]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cfenv>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include "cdpr/interval/interval.hpp"
#include "cdpr/interval/rounding.hpp"

namespace {

struct ProjectRule {
    static double down(double r) { return cdpr::interval::down(r); }
    static double up(double r) { return cdpr::interval::up(r); }
};
struct NextafterRule {
    static double down(double r) { return std::nextafter(r, -std::numeric_limits<double>::infinity()); }
    static double up(double r) { return std::nextafter(r, std::numeric_limits<double>::infinity()); }
};
struct NoRule {  // unsound: the cost of the operations alone
    static double down(double r) { return r; }
    static double up(double r) { return r; }
};
struct UpwardRule {};  // its own operations below; needs FE_UPWARD (UpwardMode)

// The operations of interval.hpp with the widening rule as a parameter.
template <class Rule>
struct Iv {
    double lo, hi;
};
template <class Rule>
inline Iv<Rule> operator+(Iv<Rule> a, Iv<Rule> b) {
    return {Rule::down(a.lo + b.lo), Rule::up(a.hi + b.hi)};
}
template <class Rule>
inline Iv<Rule> operator*(Iv<Rule> a, Iv<Rule> b) {
    const double p1 = a.lo * b.lo, p2 = a.lo * b.hi;
    const double p3 = a.hi * b.lo, p4 = a.hi * b.hi;
    return {Rule::down(std::min(std::min(p1, p2), std::min(p3, p4))),
            Rule::up(std::max(std::max(p1, p2), std::max(p3, p4)))};
}

// Upward rounding: an upper bound is the rounded result, a lower bound the negated upper bound
// of the negated operation. Branch-free like the rules above (eight products, not four).
inline Iv<UpwardRule> operator+(Iv<UpwardRule> a, Iv<UpwardRule> b) {
    return {-((-a.lo) - b.lo), a.hi + b.hi};
}
inline Iv<UpwardRule> operator*(Iv<UpwardRule> a, Iv<UpwardRule> b) {
    const double na = -a.lo, nb = -a.hi;
    const double lo = std::max(std::max(na * b.lo, na * b.hi), std::max(nb * b.lo, nb * b.hi));
    const double hi = std::max(std::max(a.lo * b.lo, a.lo * b.hi), std::max(a.hi * b.lo, a.hi * b.hi));
    return {-lo, hi};
}

// The rounding mode upward for a scope, as a search would set it once at its entry.
struct UpwardMode {
    int saved = std::fegetround();
    UpwardMode() { std::fesetround(FE_UPWARD); }
    ~UpwardMode() { std::fesetround(saved); }
};

struct Workload;
Iv<UpwardRule> horner_upward(const Workload& w, double lo, double hi);

struct Workload {
    std::vector<double> lo, hi;  // boxes (one variable each)
    double c[3][2];              // coefficients c0, c1, c2 as [lo, hi]
};

Workload make_workload(std::size_t boxes) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> centre(-4.0, 4.0), radius(0.0, 0.5);
    Workload w;
    w.lo.resize(boxes);
    w.hi.resize(boxes);
    for (std::size_t i = 0; i < boxes; ++i) {
        const double m = centre(rng), r = radius(rng);
        w.lo[i] = m - r;
        w.hi[i] = m + r;
    }
    const double c[3] = {0.3, -1.7, 0.9};
    for (int k = 0; k < 3; ++k) {
        w.c[k][0] = c[k] - 1e-3;
        w.c[k][1] = c[k] + 1e-3;
    }
    return w;
}

struct Sums {
    double lo = 0.0, hi = 0.0;
};

template <class I>
Sums run(const Workload& w, std::size_t evaluations, I c0, I c1, I c2, auto make, auto lo_of,
         auto hi_of) {
    Sums s;
    const std::size_t n = w.lo.size();
    for (std::size_t i = 0, j = 0; i < evaluations; ++i, j = (j + 1 == n ? 0 : j + 1)) {
        const I x = make(w.lo[j], w.hi[j]);
        const I p = (c2 * x + c1) * x + c0;  // two multiply-adds
        s.lo += lo_of(p);
        s.hi += hi_of(p);
    }
    return s;
}

template <class Rule>
Iv<Rule> horner(const Workload& w, double lo, double hi) {
    using I = Iv<Rule>;
    const I c0{w.c[0][0], w.c[0][1]}, c1{w.c[1][0], w.c[1][1]}, c2{w.c[2][0], w.c[2][1]}, x{lo, hi};
    return (c2 * x + c1) * x + c0;
}

// Not inlined, so that no product computed in round to nearest before the mode changed is reused.
[[gnu::noinline]] Iv<UpwardRule> horner_upward(const Workload& w, double lo, double hi) {
    const UpwardMode mode;
    return horner<UpwardRule>(w, lo, hi);
}

template <class Rule>
Sums run_local(const Workload& w, std::size_t evaluations) {
    using I = Iv<Rule>;
    return run<I>(
        w, evaluations, I{w.c[0][0], w.c[0][1]}, I{w.c[1][0], w.c[1][1]}, I{w.c[2][0], w.c[2][1]},
        [](double l, double h) { return I{l, h}; }, [](const I& p) { return p.lo; },
        [](const I& p) { return p.hi; });
}

Sums run_core(const Workload& w, std::size_t evaluations) {
    using cdpr::interval::Interval;
    return run<Interval>(
        w, evaluations, Interval{w.c[0][0], w.c[0][1]}, Interval{w.c[1][0], w.c[1][1]},
        Interval{w.c[2][0], w.c[2][1]}, [](double l, double h) { return Interval{l, h}; },
        [](const Interval& p) { return p.lo(); }, [](const Interval& p) { return p.hi(); });
}

template <class F>
double time_ns(F&& f, Sums& out) {
    const auto t0 = std::chrono::steady_clock::now();
    out = f();
    const auto t1 = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::nano>(t1 - t0).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
    const std::size_t mul_adds = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 10000000ull;
    const std::size_t evaluations = std::max<std::size_t>(1, mul_adds / 2);
    const double ops = 2.0 * (double)evaluations;
    constexpr int kRepeats = 7;
    const Workload w = make_workload(4096);  // fits in L1/L2: the arithmetic is what is timed

    // Warm-up (page faults, frequency ramp).
    Sums warm = run_local<ProjectRule>(w, evaluations / 10 + 1);

    std::vector<double> t_project, t_next, t_upward, t_none, t_core;
    Sums s_project, s_next, s_upward, s_none, s_core;
    for (int r = 0; r < kRepeats; ++r) {
        t_project.push_back(time_ns([&] { return run_local<ProjectRule>(w, evaluations); }, s_project));
        t_next.push_back(time_ns([&] { return run_local<NextafterRule>(w, evaluations); }, s_next));
        t_upward.push_back(time_ns([&] {
            const UpwardMode mode;
            return run_local<UpwardRule>(w, evaluations);
        }, s_upward));
        t_none.push_back(time_ns([&] { return run_local<NoRule>(w, evaluations); }, s_none));
        t_core.push_back(time_ns([&] { return run_core(w, evaluations); }, s_core));
    }
    const double project = median(t_project) / ops, next = median(t_next) / ops,
                 upward = median(t_upward) / ops, none = median(t_none) / ops,
                 core = median(t_core) / ops;

    std::printf("bench_rounding: %.0f interval multiply-adds per run ((c2*x+c1)*x+c0 over %zu boxes), "
                "median of %d runs\n",
                ops, w.lo.size(), kRepeats);
    std::printf("  %-34s %8.3f ns/op\n", "project rule (down/up, local type)", project);
    std::printf("  %-34s %8.3f ns/op\n", "std::nextafter on each bound", next);
    std::printf("  %-34s %8.3f ns/op\n", "upward mode, lower bounds negated", upward);
    std::printf("  %-34s %8.3f ns/op\n", "no widening (unsound floor)", none);
    std::printf("  %-34s %8.3f ns/op\n", "cdpr::interval::Interval (core)", core);
    std::printf("  ratio to project: nextafter %.2f, upward %.2f, none %.2f\n", next / project,
                upward / project, none / project);
    // Precision (untimed): how much wider the project rule's enclosures of p(x) are than
    // nextafter's, relative to nextafter's width, over the boxes.
    double excess = 0.0, excess_max = 0.0;
    for (std::size_t j = 0; j < w.lo.size(); ++j) {
        const auto a = horner<ProjectRule>(w, w.lo[j], w.hi[j]);
        const auto b = horner<NextafterRule>(w, w.lo[j], w.hi[j]);
        const double e = ((a.hi - a.lo) - (b.hi - b.lo)) / (b.hi - b.lo);
        excess += e;
        excess_max = std::max(excess_max, e);
    }
    // The upward rule's figures count only if it is what it claims (else exit status 1). By
    // inclusion monotonicity (each operation's lower bound RD(x) lies between nextafter's below
    // RN(x) and RN(x) itself) its enclosure lies inside nextafter's and holds the unwidened
    // round-to-nearest one, and it differs from the latter on some box: built without
    // -frounding-math, GCC folds the negations and this check fails.
    bool directed = false;
    for (std::size_t j = 0; j < w.lo.size(); ++j) {
        const auto b = horner<NextafterRule>(w, w.lo[j], w.hi[j]);
        const auto n = horner<NoRule>(w, w.lo[j], w.hi[j]);
        const auto u = horner_upward(w, w.lo[j], w.hi[j]);
        if (!(b.lo <= u.lo && u.lo <= n.lo && n.hi <= u.hi && u.hi <= b.hi)) {
            std::fprintf(stderr, "bench_rounding: the upward rule's p(x) [%g, %g] is not between [%g, %g] and [%g, %g]\n",
                         u.lo, u.hi, n.lo, n.hi, b.lo, b.hi);
            return 1;
        }
        directed = directed || u.lo != n.lo || u.hi != n.hi;
    }
    if (!directed) {
        std::fprintf(stderr, "bench_rounding: the upward rule rounded to nearest\n");
        return 1;
    }
    std::printf("  width of p(x), project / nextafter - 1: mean %.3g, max %.3g\n",
                excess / (double)w.lo.size(), excess_max);
    // The sums keep the timed work observable.
    std::printf("  checksums: %.6e %.6e %.6e %.6e %.6e %.6e %.6e %.6e %.6e %.6e %g\n", s_project.lo,
                s_project.hi, s_next.lo, s_next.hi, s_upward.lo, s_upward.hi, s_none.lo, s_none.hi,
                s_core.lo, s_core.hi, warm.lo + warm.hi);
    return 0;
}
