#pragma once
// What a driver (serial, or the MPI master) is given besides the systems: where to start, when
// to stop, and whom to tell. A driver searches a batch of systems (instances; often just one).
// The state of one instance's search between chunks is a DriveState: the boxes still to search
// and the solutions and counters so far; the states of all instances are what a checkpoint
// saves and a resumed run starts from. (serialize() needs boost/serialization/vector.hpp where
// it is used.)
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "cdpr/solve/search_stats.hpp"
#include "cdpr/solve/solution.hpp"

namespace cdpr::solve {

struct DriveState {
    std::vector<interval::Box> boxes;  // still to search, in search order (first = next)
    std::vector<Solution> solutions;   // found so far, de-duplicated
    SearchStats stats;                 // summed over every run that led here
    // Not begun: the search starts from the system's whole domain (SystemSource::domain), and
    // `boxes` is empty. A batch so holds no box for an instance it has not reached.
    bool fresh = false;

    static DriveState start() {
        DriveState s;
        s.fresh = true;
        return s;
    }
    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar & boxes & solutions & stats & fresh;
    }
};

// Counted from the start of this run (a resumed run gets the full limits again).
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
    double volume_left = 1.0;      // share of the domains' volume still to search (volume_share.hpp)
};

enum class StopReason { None, MaxTime, MaxBoxes, Interrupted };

struct DriveResult {
    std::vector<Solution> solutions;     // de-duplicated, sorted by point
    std::vector<interval::Box> pending;  // not searched (the run was stopped), in search order
    SearchStats stats;                   // including the resumed state's
    StopReason stopped_by = StopReason::None;
    double solve_s = 0.0;                // this run only
    bool fresh = false;                  // never begun (a stopped batch): its whole domain is pending
    // The instance's report made where it was searched (an MPI worker; on an instance's last
    // search), opaque to the drivers; empty: the receiver of on_finished reports it.
    std::string report;

    bool complete() const { return stopped_by == StopReason::None; }
    std::size_t pending_count() const { return fresh ? 1 : pending.size(); }
    DriveState state() const { return {pending, solutions, stats, fresh}; }
};

struct DriveControl {
    Limits limits;
    std::function<void(const Progress&)> on_progress;  // may be empty
    double progress_interval_s = 1.0;
    // Called with the whole state about every checkpoint_interval_s seconds (may be empty): one
    // DriveState per instance from `first` on (those before were handed over, those after the
    // last not begun); a driver that cannot stop at once when interrupted (the master waits for
    // its workers) also calls it then. The final state is the caller's to save
    // (BatchResult::first, BatchResult::states()).
    std::function<void(std::size_t first, const std::vector<DriveState>& states)> on_checkpoint;
    double checkpoint_interval_s = std::numeric_limits<double>::infinity();
    // Polled between chunks (e.g. a signal flag): true stops the run as a limit does, soon.
    std::function<bool()> interrupted;
    // Called once per instance as soon as its search is finished (nothing left to search) and
    // every instance before it was handed over: in index order (may be empty). The result is the
    // callback's; the driver keeps nothing of it (BatchResult::handed: its counters), so a batch
    // holds the instances between the last one handed over and the last one begun only.
    std::function<void(std::size_t instance, DriveResult&& result)> on_finished;
    // The instances below this index were handed over by an earlier run: the starts given to the
    // driver begin with this one's, and are neither searched nor handed over again.
    std::size_t handed_over = 0;
};

// A batch's results: instances[j] is instance first + j. Those before `first` were handed over
// (DriveControl::on_finished; their counters are summed in `handed`), those after the last held
// were not begun (their whole domain pending, stopped by the batch's reason).
struct BatchResult {
    std::vector<DriveResult> instances;  // each stopped_by None when finished
    std::size_t first = 0;
    std::size_t size = 0;                // instances in the batch
    SearchStats handed;                  // of the instances handed over in this run
    StopReason stopped_by = StopReason::None;
    double solve_s = 0.0;

    bool complete() const { return stopped_by == StopReason::None; }
    std::size_t not_begun() const { return size > first + instances.size() ? size - first - instances.size() : 0; }
    // The states from instance `first` on, those not begun left out.
    std::vector<DriveState> states() const {
        std::vector<DriveState> s;
        for (const DriveResult& r : instances) s.push_back(r.state());
        return s;
    }
    SearchStats stats() const {
        SearchStats t = handed;
        for (const DriveResult& r : instances) t += r.stats;
        return t;
    }
    std::size_t pending() const {
        std::size_t n = not_begun();
        for (const DriveResult& r : instances) n += r.pending_count();
        return n;
    }
    // Instance k (from `first` on): held, or not begun.
    DriveResult instance(std::size_t k) const {
        if (k - first < instances.size()) return instances[k - first];
        DriveResult r;
        r.fresh = true, r.stopped_by = stopped_by;
        return r;
    }
    // Holds every instance from `first` on: those not begun added.
    void fill() {
        for (std::size_t k = not_begun(); k > 0; --k) instances.push_back(instance(first + instances.size()));
    }
};

}  // namespace cdpr::solve
