#pragma once
// trace.csv (opt-in, distributed runs): one row per job, in the order the master took the
// results. Columns: job, worker, instance, budget, sent_s, received_s, busy_s, boxes, bisections,
// residual_boxes, solutions, job_bytes, result_bytes, handle_s (times in s on the master's clock
// from the start of the solve, except busy_s: the worker's own time on the job).
#include <ostream>
#include <vector>

#include "cdpr/parallel/job_record.hpp"

namespace cdpr::io {

void write_trace_csv(std::ostream& out, const std::vector<parallel::JobRecord>& jobs);

}  // namespace cdpr::io
