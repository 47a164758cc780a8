#pragma once
// pending.csv: the boxes a limit left unexplored, in the canonical frame the search works in,
// one row per box, columns <name>_lo,<name>_hi for each unknown (17 significant digits); a
// batch run's file has a first column `instance` (from 0).
#include <ostream>
#include <string>
#include <vector>

#include "cdpr/interval/box.hpp"

namespace cdpr::io {

void write_pending_csv(std::ostream& out, const std::vector<std::string>& names,
                       const std::vector<interval::Box>& boxes);
// The pending boxes of each instance of a batch.
void write_batch_pending_csv(std::ostream& out, const std::vector<std::string>& names,
                             const std::vector<std::vector<interval::Box>>& boxes);

}  // namespace cdpr::io
