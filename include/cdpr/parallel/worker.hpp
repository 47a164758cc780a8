#pragma once
// A worker (ranks 1..K-1): runs Search::run(box, budget) on each job from the master, with the
// Search of the job's system (instance of a batch), or each system of a chunk from its domain
// (reporting the whole instances it finished), and returns the result, until told to stop;
// then sends its statistics and returns. The Searches of the last kKeptSearches instances it
// worked on are kept (the master hands out the instances in order, so a worker meets few at a
// time); an older one is made again from the source if its instance comes back.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <boost/mpi/communicator.hpp>

#include "cdpr/solve/drive_control.hpp"
#include "cdpr/solve/search.hpp"
#include "cdpr/solve/system_source.hpp"

namespace cdpr::parallel {

inline constexpr std::size_t kKeptSearches = 16;

// How a worker reports the whole instances of a chunk (Job::searches), so the master only
// appends their rows: each instance is `searches_per_instance` consecutive systems; `report`
// gets its searches, finished, and a stop polled with its lift's boxes so far, and returns the
// report (DriveResult::report), or "" when stopped (the master then reports it). Empty: a
// worker reports nothing.
struct Reporter {
    using Stop = std::function<bool(std::uint64_t lift_boxes)>;
    std::size_t searches_per_instance = 1;
    std::function<std::string(std::size_t instance, const std::vector<solve::DriveResult>& searches, const Stop& stop)> report;
};

void run_worker(const boost::mpi::communicator& comm, const solve::SystemSource& systems,
                const solve::SearchOptions& options, const Reporter& reporter = {});

}  // namespace cdpr::parallel
