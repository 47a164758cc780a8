#pragma once
// The master (rank 0): owns the depth-first box list, splits the domain until every worker can
// be fed, keeps two jobs in flight per worker, merges the residual boxes and de-duplicates the
// solutions of every result, and stops the workers when the list is empty and no job is out.
// Its state for a checkpoint is the list plus the boxes of the jobs in flight.
#include <vector>

#include <boost/mpi/communicator.hpp>

#include "cdpr/parallel/job_record.hpp"
#include "cdpr/parallel/master_options.hpp"
#include "cdpr/parallel/rank_stats.hpp"
#include "cdpr/solve/drive_control.hpp"
#include "cdpr/solve/search_options.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::parallel {

struct ParallelResult {
    solve::DriveResult drive;           // solutions, pending boxes, summed stats, why it stopped
    std::vector<RankStats> ranks;       // index = rank
    double master_s_per_job = 0.0;      // master's handling time per result
    std::vector<JobRecord> trace;       // one per job, in the order results came (MasterOptions::trace)
};

// Searches on from `start`. When control.interrupted() turns true the master saves a checkpoint
// at once (list + boxes in flight), tells the workers to cut their jobs short (kAbort), collects
// what they return and stops them.
ParallelResult run_master(const boost::mpi::communicator& comm, const solve::System& system,
                          const solve::SearchOptions& options, const MasterOptions& master,
                          solve::DriveState start, const solve::DriveControl& control = {});

}  // namespace cdpr::parallel
