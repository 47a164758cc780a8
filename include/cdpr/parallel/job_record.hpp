#pragma once
// One job of a distributed run as the master saw it (the opt-in trace, trace.csv): enough to
// replay the run with another number of workers or another network (scripts/trace-model).
#include <cstdint>

namespace cdpr::parallel {

struct JobRecord {
    std::uint64_t id = 0;
    int worker = 0;
    std::uint32_t instance = 0;      // of a batch
    std::uint64_t budget = 0;        // bisections asked for (a chunk: per system)
    std::uint32_t searches = 0;      // 0: a box job; else a chunk of this many systems from `instance`
    double sent_s = 0.0;             // master's clock, from the start of the run
    double received_s = 0.0;         // when the master took the result
    double busy_s = 0.0;             // the worker's time on the job
    std::uint64_t boxes = 0;         // processed by the job
    std::uint64_t bisections = 0;
    std::uint64_t residual_boxes = 0;
    std::uint64_t solutions = 0;
    std::uint64_t job_bytes = 0;     // size of the job message
    std::uint64_t result_bytes = 0;  // size of the result message
    double handle_s = 0.0;           // master's time to merge the result
};

}  // namespace cdpr::parallel
