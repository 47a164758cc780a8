#pragma once
// The serial solver: a box list driven in chunks of Search::run(box, chunk), the same scheme the
// MPI master uses with its workers, so progress can be reported, checkpoints taken and limits
// and interruptions checked between chunks. Solutions are de-duplicated across chunks by a
// SolutionSet. A batch of systems (instances) is searched one after the other, each system taken
// from its source when its search begins and let go when it ends; limits and interruptions count
// for the whole batch.
#include <cstdint>
#include <memory>
#include <vector>

#include "cdpr/solve/drive_control.hpp"
#include "cdpr/solve/search.hpp"
#include "cdpr/solve/system_source.hpp"

namespace cdpr::solve {

class SerialDriver {
public:
    // `systems` must outlive the driver.
    SerialDriver(const SystemSource& systems, const SearchOptions& options) : systems_(&systems), options_(options) {}
    SerialDriver(std::vector<const System*> systems, const SearchOptions& options);
    SerialDriver(const System& system, const SearchOptions& options) : SerialDriver(std::vector{&system}, options) {}

    // Searches on from `starts` (one per system: its boxes, solutions and counters, or
    // DriveState::start()) to the end, to a limit or to an interruption.
    BatchResult run_batch(std::vector<DriveState> starts, const DriveControl& control = {},
                          std::uint64_t bisections_per_chunk = 256);
    // One system (the first).
    DriveResult run(DriveState start, const DriveControl& control = {}, std::uint64_t bisections_per_chunk = 256);
    // The first system's whole domain.
    DriveResult run() { return run(DriveState::start()); }

private:
    std::unique_ptr<SystemList> owned_;  // the constructors given systems
    const SystemSource* systems_;
    SearchOptions options_;
};

}  // namespace cdpr::solve
