#pragma once
// Branch and contract on one box (paper Sec. 2 and 4.1): a depth-first stack of boxes; each box
// is contracted (box filter, HC4, mean-value test and Krawczyk, repeated while it shrinks
// well), certified when Krawczyk proves it holds one solution, reported as uncertain when it is
// narrower than epsilon, shaved by 3B if enabled, and otherwise bisected.
// run(box, budget) stops after `budget` bisections and returns the boxes left on the stack, so
// the same call serves the serial solver (unlimited budget) and every MPI worker.
#include <cstdint>
#include <limits>
#include <vector>

#include "cdpr/solve/hc4_contractor.hpp"
#include "cdpr/solve/krawczyk.hpp"
#include "cdpr/solve/search_options.hpp"
#include "cdpr/solve/search_stats.hpp"
#include "cdpr/solve/shaving_contractor.hpp"
#include "cdpr/solve/solution_set.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::solve {

struct SearchResult {
    std::vector<interval::Box> residual;  // boxes not finished (the budget ran out)
    std::vector<Solution> solutions;      // found in this run, de-duplicated, sorted
    SearchStats stats;
};

class Search {
public:
    static constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();

    Search(const System& system, const SearchOptions& options);
    SearchResult run(const interval::Box& box, std::uint64_t bisection_budget = kUnlimited);

private:
    enum class Fate { Discarded, Solved, Split };
    Fate process(interval::Box& box, SolutionSet& found, SearchStats& stats);
    bool contract(interval::Box& box, SearchStats& stats, bool& unique);
    Solution certify(const interval::Box& box, SearchStats& stats);
    void tighten(interval::Box e, Solution& s, SearchStats& stats);
    interval::Box canonical_box(const std::vector<double>& point, int bits) const;
    double size_of(const interval::Box& box) const;
    bool worth_splitting(const interval::Box& box, std::size_t k) const;
    bool is_small(const interval::Box& box) const;  // no variable is worth splitting

    const System* system_;
    SearchOptions options_;
    Hc4Contractor hc4_;
    Hc4Contractor shaving_hc4_;
    ShavingContractor shaving_;
    Krawczyk newton_;
    expr::Workspace w_;
    double inverse_domain_width_[interval::kMaxDim];
    int domain_exponent_[interval::kMaxDim];  // of the domain's magnitude, for canonical_box
};

}  // namespace cdpr::solve
