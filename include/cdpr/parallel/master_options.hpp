#pragma once
// How the master splits and hands out work (config section `parallel`, docs/user-guide.md).
#include <cstddef>
#include <cstdint>

namespace cdpr::parallel {

struct MasterOptions {
    std::uint64_t bisections_per_job = 10000;  // N of Search::run(box, N) on a worker (measured best)
    std::size_t boxes_per_worker = 2;         // the initial split feeds each worker this many boxes
    int jobs_in_flight = 2;                   // per worker: one running, one queued
    bool trace = false;                       // record every job (ParallelResult::trace)
    // Set by the caller (not the config) when its workers report whole instances of this many
    // systems (worker.hpp, Reporter): a batch's instances not begun then go out in chunks.
    std::size_t report_searches = 0;
};

}  // namespace cdpr::parallel
