#pragma once
// branches.csv (cables.batch.path): how each equilibrium continues along the path, one row per
// solution of each instance, in the order of solutions.csv: instance, id (its id there), branch
// (from 1, numbered as branches first appear), previous, next, stays, stability, change.
//   previous  the id of the solution at the instance before on the same branch (a proved link,
//             model/path_links.hpp); `appears` when the branch provably begins within that
//             segment; `unmatched` when no link was proved; empty at the first instance
//   next      the same towards the next instance, with `vanishes`
//   stays     with a link to the next: 1 when the proof's boxes lie in the searched set (tensions
//             within their bounds, the user's pose bounds), so the equilibrium stays one all
//             along the segment; 0 when they reach outside (it may leave and come back)
//   change    `stability` when the next solution on the branch is stable where this one is
//             unstable or the other way round (both decided); else empty
// summary.json "path" gives the totals.
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "cdpr/io/summary_json.hpp"
#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/model/path_links.hpp"

namespace cdpr::io {

struct BranchRow {
    std::size_t instance = 0;
    std::size_t id = 0;  // 1-based, within the instance
    std::size_t branch = 0;
    std::string previous, next, stays, change;
    model::Stability stability = model::Stability::Undecided;
};

// `solutions`: per instance, as in solutions.csv; `links`: per segment (instance k to k + 1);
// `complete`: per instance, whether its searches were complete (appears and vanishes need both).
std::vector<BranchRow> branch_rows(const std::vector<std::vector<model::ReportedSolution>>& solutions,
                                   const std::vector<model::SegmentLinks>& links, const std::vector<bool>& complete,
                                   PathSummary& summary);

void write_branches_csv(std::ostream& out, const std::vector<BranchRow>& rows);

}  // namespace cdpr::io
