#include "cdpr/solve/search.hpp"

#include <algorithm>
#include <cmath>

#include "cdpr/interval/fp_state.hpp"
#include "cdpr/solve/bisector.hpp"
#include "cdpr/solve/newton_polish.hpp"

namespace cdpr::solve {

using interval::Box;
using interval::Interval;

Search::Search(const System& system, const SearchOptions& options)
    : system_(&system),
      options_(options),
      hc4_(system.tape, system.hc4_equations, options.hc4_ratio),
      shaving_hc4_(system.tape, system.shaving_equations, options.hc4_ratio),
      shaving_(shaving_hc4_, options.shaving_delta),
      newton_(system.tape) {
    system.tape.prepare(w_);
    for (int i = 0; i < system.num_vars(); ++i) {
        const double w = system.domain[i].width(), mag = system.domain[i].mag();
        inverse_domain_width_[i] = w > 0.0 && std::isfinite(w) ? 1.0 / w : 1.0;
        // At most 2^10: a huge cap (tension_max = 1e300) would make every grid box too wide to
        // prove anything in.
        domain_exponent_[i] = mag > 0.0 && std::isfinite(mag) ? std::min(std::ilogb(mag), 10) : 0;
    }
}

// The box's size relative to the domain (sum of relative widths), to judge contraction.
// An unbounded variable (no tension cap) counts as one domain width until bounded, and at most one
// after (its inverse width is 1: tensions are in units of |load|).
double Search::size_of(const Box& box) const {
    double s = 0.0;
    for (std::size_t i = 0; i < box.size(); ++i) {
        const double w = box[i].width();
        s += std::isfinite(w) ? std::min(w * inverse_domain_width_[i], 1.0) : 1.0;
    }
    return s;
}

// Variable k still needs splitting: at least epsilon wide, wider than 16 ulps of its magnitude
// (so any epsilon > 0 ends the search: a variable stops at the resolution of doubles, within
// about 50 halvings of any range), and splittable at all.
bool Search::worth_splitting(const Box& box, std::size_t k) const {
    const Interval& v = box[k];
    return v.width() >= options_.epsilon && v.width() > 0x1p-48 * v.mag() && box.splittable(k);
}

bool Search::is_small(const Box& box) const {
    for (std::size_t i = 0; i < box.size(); ++i)
        if (worth_splitting(box, i)) return false;
    return true;
}

// The loose outer fixpoint: filter, HC4, Newton, repeated while the box shrinks below
// fixpoint_ratio of its size. False when the box holds no solution.
bool Search::contract(Box& box, SearchStats& stats, bool& unique) {
    unique = false;
    for (int round = 0; round < 20; ++round) {
        const double before = size_of(box);
        if (system_->box_filter) {
            ++stats.contractions;
            const FilterResult f = system_->box_filter(box);
            if (f == FilterResult::EmptyBeyondCap) ++stats.beyond_cap;
            if (f != FilterResult::Kept) return false;
        }
        int hc4_rounds = 0;
        const bool feasible = hc4_.contract(box, w_, hc4_rounds);
        stats.contractions += hc4_rounds;
        if (!feasible) return false;
        // Krawczyk needs a bounded box (an unbounded tension, no cap, that the filter could not
        // bound yet: the pose box is too wide); it can neither prove nor narrow anything there.
        if (!box.bounded()) break;
        for (int it = 0; it < options_.newton_iterations; ++it) {
            const double s = size_of(box);
            ++stats.newton_steps;
            ++stats.contractions;
            const Krawczyk::Outcome o = newton_.step(box, w_);
            if (o == Krawczyk::Outcome::NoSolution) return false;
            if (o == Krawczyk::Outcome::Unique) {
                unique = true;
                return true;
            }
            if (size_of(box) > 0.9 * s) break;  // Newton stalls on this box
        }
        if (size_of(box) > options_.fixpoint_ratio * before) break;
    }
    return true;
}

// Krawczyk's steps from a box proved to hold one root, to a tight enclosure (K(X) ⊂ X keeps
// that root), and the point polished from its midpoint.
void Search::tighten(Box e, Solution& s, SearchStats& stats) {
    for (int it = 0; it < 30; ++it) {
        const double w = e.max_width();
        Box next = e;
        ++stats.newton_steps;
        if (newton_.step(next, w_) == Krawczyk::Outcome::NoSolution) break;  // cannot happen: keep e
        e = next;
        if (!(e.max_width() < 0.5 * w)) break;
    }
    s.enclosure = e;
    s.point.resize(e.size());
    e.midpoint(s.point);
    s.residual = newton_polish(system_->tape, e, s.point, w_);
}

// A box on a grid that depends on the root alone: side 32 g around the point rounded to a
// multiple of g = 2^(e_i - bits), e_i the exponent of the variable's domain magnitude (0 where
// unbounded: the canonical frame's units, metres and |load|, make 1 a size; at most 10), fixed
// for the problem so that a point near a power of two changes nothing. The point moves in its
// last bits with the box the root was found in; rounded to g it does not, unless it lies that
// close to the middle between two multiples (odds about 2^(bits - 52) |x| / 2^e_i per
// coordinate). Where g underflows to 0 or m overflows, the box is not finite and proves nothing.
Box Search::canonical_box(const std::vector<double>& point, int bits) const {
    Box c(point.size());
    for (std::size_t i = 0; i < point.size(); ++i) {
        const double g = std::ldexp(1.0, domain_exponent_[i] - bits);
        const double m = std::nearbyint(point[i] / g) * g;
        c[i] = {m - 16.0 * g, m + 16.0 * g};
    }
    return c;
}

// The box is proved to hold one solution: tighten it, polish the point, and inflate a larger
// box around it in which it is still the only one.
Solution Search::certify(const Box& box, SearchStats& stats) {
    Solution s;
    s.status = SolutionStatus::Certified;
    tighten(box, s, stats);
    s.unique_region = box;

    // The same root found in another box (another rank count, a resumed run, another search of
    // the instance) must be reported with the same bits: tighten again from a box that depends on
    // the root alone, when one holds this enclosure and is proved to hold one root. Coarse cells
    // first (the rounding's tie is then least likely), finer ones for roots whose unique region is
    // small; where none is proved the root keeps the enclosure of the box it was found in. The
    // new enclosure is not cut back to the domain, which would depend on the box again (a root
    // certified by epsilon-inflation may lie outside it): it may reach beyond a bound by its
    // width, which the report's boundary flags show.
    for (const int bits : {20, 28, 36}) {
        const Box c = canonical_box(s.point, bits);
        if (!s.enclosure.subset_of(c)) continue;
        ++stats.newton_steps;
        if (!newton_.proves_unique(c, w_)) continue;
        tighten(c, s, stats);
        // The unique region holds the enclosure: the found box may not, as the enclosure from
        // the grid's box need not lie inside the found box.
        if (c.max_width() > s.unique_region.max_width() || !s.enclosure.subset_of(s.unique_region)) s.unique_region = c;
        break;
    }

    // Inflation: grow a box around the point while Krawczyk still proves uniqueness in it. The
    // unique region is one box so proved (the box itself or the widest trial), never a hull of
    // several: a hull of two unique boxes may hold other solutions.
    const Box& e = s.enclosure;
    double r = std::max(4.0 * e.max_width(), 1e-9);
    for (int it = 0; it < 12; ++it, r *= 4.0) {
        Box trial(e.size());
        for (std::size_t i = 0; i < e.size(); ++i)
            trial[i] = interval::hull(Interval(s.point[i] - r, s.point[i] + r), e[i]);
        if (!newton_.proves_unique(trial, w_)) break;
        if (trial.max_width() > s.unique_region.max_width()) s.unique_region = trial;
        if (trial.max_width() > 0.1) break;  // large enough to catch the neighbouring boxes
    }
    return s;
}

Search::Fate Search::process(Box& box, SolutionSet& found, SearchStats& stats) {
    ++stats.boxes;
    if (found.covers(box)) return Fate::Discarded;
    bool unique = false;
    if (!contract(box, stats, unique)) {
        ++stats.discarded;
        return Fate::Discarded;
    }
    if (unique) {
        ++stats.certified;
        found.add(certify(box, stats));
        return Fate::Solved;
    }
    // Every variable below epsilon or at the resolution of doubles (epsilon below a few ulps of
    // the coordinates): the box is as small as it gets, a solution (certified or uncertain).
    if (is_small(box)) {
        // HC4 can shrink a box around a regular root to a few ulps, too thin for K(X) ⊂ int X to
        // show; try the test on slightly inflated copies (epsilon-inflation) before giving up.
        for (const double scale : {1e-9, 1e-6, 1e-3}) {
            if (!box.bounded()) break;  // a tension still unbounded: nothing to prove
            Box inflated = box;
            for (std::size_t i = 0; i < box.size(); ++i) {
                const double r = std::max(box[i].width(), scale * (options_.epsilon + std::fabs(box[i].mid())));
                inflated[i] = {box[i].lo() - r, box[i].hi() + r};
            }
            ++stats.newton_steps;
            if (newton_.proves_unique(inflated, w_)) {
                ++stats.certified;
                found.add(certify(inflated, stats));
                return Fate::Solved;
            }
        }
        ++stats.uncertain;
        Solution s;
        s.status = SolutionStatus::Uncertain;
        s.enclosure = s.unique_region = box;
        s.point.resize(box.size());
        box.midpoint(s.point);
        s.residual = max_residual(system_->tape, s.point, w_);
        found.add(s);
        return Fate::Solved;
    }
    if (options_.shaving) {
        if (!shaving_.contract(box, w_, stats.contractions)) {
            ++stats.discarded;
            return Fate::Discarded;
        }
        // As small as it gets now (not max_width() < epsilon: an unbounded tension's width is
        // infinite): a solution, not a box to split.
        if (is_small(box)) return process(box, found, stats);
    }
    return Fate::Split;
}

SearchResult Search::run(const Box& start, std::uint64_t bisection_budget) {
    const interval::ScopedFpState fp;  // round to nearest, DAZ off, FTZ on (fp_state.hpp)
    SearchResult result;
    SolutionSet found;
    std::vector<Box> stack{start};
    const int m = system_->num_vars();  // rows of the Newton Jacobian
    while (!stack.empty() && result.stats.bisections < bisection_budget) {
        Box box = stack.back();
        stack.pop_back();
        if (process(box, found, result.stats) != Fate::Split) continue;
        const bool smear = options_.bisector == Bisector::Smear && newton_.last_jacobian_valid();
        const Interval* J = smear ? newton_.last_jacobian() : nullptr;  // made on demand (krawczyk.hpp)
        // The candidates: the variables worth splitting, among the first split_first ones while
        // one of those is (System::split_first); process() left at least one.
        bool candidate[interval::kMaxDim];
        bool first_group = false;
        const std::size_t first = static_cast<std::size_t>(system_->split_first);
        for (std::size_t i = 0; i < box.size(); ++i) {
            candidate[i] = worth_splitting(box, i);
            first_group = first_group || (i < first && candidate[i]);
        }
        if (first_group)
            for (std::size_t i = first; i < box.size(); ++i) candidate[i] = false;
        const std::size_t k = choose_bisection_variable(options_.bisector, box, J, m, candidate);
        auto [lower, upper] = box.bisect(k);
        ++result.stats.bisections;
        stack.push_back(upper);
        stack.push_back(lower);  // depth first, lower half next
    }
    result.residual = std::move(stack);
    result.solutions = found.sorted();
    return result;
}

}  // namespace cdpr::solve
