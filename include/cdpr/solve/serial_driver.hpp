#pragma once
// The serial solver: a box list driven in chunks of Search::run(box, chunk), the same scheme the
// MPI master uses with its workers, so progress can be reported, checkpoints taken and limits
// and interruptions checked between chunks. Solutions are de-duplicated across chunks by a
// SolutionSet. A batch of systems (instances) is searched one after the other; limits and
// interruptions count for the whole batch.
#include <cstdint>
#include <memory>
#include <vector>

#include "cdpr/solve/drive_control.hpp"
#include "cdpr/solve/search.hpp"

namespace cdpr::solve {

class SerialDriver {
public:
    SerialDriver(std::vector<const System*> systems, const SearchOptions& options);
    SerialDriver(const System& system, const SearchOptions& options) : SerialDriver(std::vector{&system}, options) {}

    // Searches on from `starts` (one per system: its boxes, solutions and counters) to the end,
    // to a limit or to an interruption.
    BatchResult run_batch(std::vector<DriveState> starts, const DriveControl& control = {},
                          std::uint64_t bisections_per_chunk = 256);
    // One system (the first).
    DriveResult run(DriveState start, const DriveControl& control = {}, std::uint64_t bisections_per_chunk = 256);
    // The first system's whole domain.
    DriveResult run() { return run(DriveState{{systems_[0]->domain}, {}, {}}); }

private:
    std::vector<const System*> systems_;
    std::vector<std::unique_ptr<Search>> searches_;
};

}  // namespace cdpr::solve
