#pragma once
// The master (rank 0): owns the depth-first box list, splits the domain until every worker can
// be fed, keeps two jobs in flight per worker, merges the residual boxes and de-duplicates the
// solutions of every result, and stops the workers when the list is empty and no job is out.
#include <functional>
#include <vector>

#include <boost/mpi/communicator.hpp>

#include "cdpr/parallel/master_options.hpp"
#include "cdpr/parallel/rank_stats.hpp"
#include "cdpr/solve/serial_driver.hpp"

namespace cdpr::parallel {

struct ParallelResult {
    solve::DriveResult drive;           // solutions, pending boxes, summed stats, complete
    std::vector<RankStats> ranks;       // index = rank
    double master_s_per_job = 0.0;      // master's handling time per result
};

ParallelResult run_master(const boost::mpi::communicator& comm, const solve::System& system,
                          const solve::SearchOptions& options, const MasterOptions& master,
                          std::vector<interval::Box> boxes, const solve::Limits& limits,
                          const std::function<void(const solve::Progress&)>& on_progress = {},
                          double progress_interval_s = 1.0);

}  // namespace cdpr::parallel
