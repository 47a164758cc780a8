#pragma once
// pending.csv: the boxes a limit left unexplored, in the canonical frame the search works in,
// one row per box, columns <name>_lo,<name>_hi for each unknown (17 significant digits); a
// batch run's file has a first column `instance` (from 0).
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "cdpr/interval/box.hpp"

namespace cdpr::io {

void write_pending_csv(std::ostream& out, const std::vector<std::string>& names,
                       const std::vector<interval::Box>& boxes);
// The pending boxes of each instance of a batch.
// `boxes(k)` gives instance k's (of `count`), so the boxes are never all held at once.
using BoxesOf = std::function<std::vector<interval::Box>(std::size_t)>;
void write_batch_pending_csv(std::ostream& out, const std::vector<std::string>& names, std::size_t count,
                             const BoxesOf& boxes);
// With slack cables (search.slack_cables): the boxes of each search, four per instance (all
// taut, then cable 1, 2, 3 slack), with a column `taut` (123, 23, 13, 12) after `instance` (a
// batch's) and the names of the all-taut search: in a box of a search with cable j slack the
// column of tau_j holds its slack variable s_j = rho_j^2 - |b_j - a_j|^2 (m^2) instead.
// `boxes(p)` gives search p's (of `count`: four per instance).
void write_sub_problem_pending_csv(std::ostream& out, const std::vector<std::string>& names, std::size_t count,
                                   const BoxesOf& boxes, bool batch);

}  // namespace cdpr::io
