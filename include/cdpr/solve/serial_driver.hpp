#pragma once
// The serial solver: a box list driven in chunks of Search::run(box, chunk), the same scheme the
// MPI master uses with its workers, so progress can be reported and limits checked between
// chunks. Solutions are de-duplicated across chunks by a SolutionSet.
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "cdpr/solve/search.hpp"

namespace cdpr::solve {

struct Limits {
    double max_time_s = std::numeric_limits<double>::infinity();
    std::uint64_t max_boxes = std::numeric_limits<std::uint64_t>::max();
};

struct Progress {
    std::uint64_t boxes = 0;       // processed so far
    std::size_t pending = 0;       // boxes on the list
    std::size_t solutions = 0;
    double elapsed_s = 0.0;
    std::size_t busy_workers = 0;  // distributed runs only
};

struct DriveResult {
    std::vector<Solution> solutions;     // de-duplicated, sorted by point
    std::vector<interval::Box> pending;  // not searched (a limit stopped the run)
    SearchStats stats;
    bool complete = true;                // false when a limit stopped the run
    double solve_s = 0.0;
};

class SerialDriver {
public:
    SerialDriver(const System& system, const SearchOptions& options) : system_(&system), search_(system, options) {}

    // Searches the boxes (default: the system's domain) to the end or to a limit. on_progress
    // (may be empty) is called about every progress_interval_s seconds.
    DriveResult run(std::vector<interval::Box> boxes, const Limits& limits = {},
                    const std::function<void(const Progress&)>& on_progress = {},
                    double progress_interval_s = 1.0, std::uint64_t bisections_per_chunk = 256);
    DriveResult run() { return run({system_->domain}); }

private:
    const System* system_;
    Search search_;
};

}  // namespace cdpr::solve
