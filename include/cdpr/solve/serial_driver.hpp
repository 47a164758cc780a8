#pragma once
// The serial solver: a box list driven in chunks of Search::run(box, chunk), the same scheme the
// MPI master uses with its workers, so progress can be reported, checkpoints taken and limits
// and interruptions checked between chunks. Solutions are de-duplicated across chunks by a
// SolutionSet.
#include <cstdint>

#include "cdpr/solve/drive_control.hpp"
#include "cdpr/solve/search.hpp"

namespace cdpr::solve {

class SerialDriver {
public:
    SerialDriver(const System& system, const SearchOptions& options) : system_(&system), search_(system, options) {}

    // Searches on from `start` (its boxes, solutions and counters) to the end, to a limit or to
    // an interruption.
    DriveResult run(DriveState start, const DriveControl& control = {}, std::uint64_t bisections_per_chunk = 256);
    // The whole domain.
    DriveResult run() { return run(DriveState{{system_->domain}, {}, {}}); }

private:
    const System* system_;
    Search search_;
};

}  // namespace cdpr::solve
