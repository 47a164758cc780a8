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
#include "cdpr/solve/system_source.hpp"

namespace cdpr::parallel {

struct ParallelResult {
    solve::BatchResult batch;           // per instance: solutions, pending boxes, stats; why it stopped
    std::vector<RankStats> ranks;       // index = rank
    double master_s_per_job = 0.0;      // master's handling time per result
    std::vector<JobRecord> trace;       // one per job, in the order results came (MasterOptions::trace)
};

// Searches the systems (a batch of instances; the workers were given the same source) on from
// `starts` (one per system). The list holds the boxes of the instances begun, the first
// instance's on top, so workers stay busy across instances; a fresh instance (DriveState::start)
// is begun, in order, when the list runs short, so a large batch holds boxes of a few instances
// only. When control.interrupted() turns true the master saves a checkpoint at once (list +
// boxes in flight), tells the workers to cut their jobs short (kAbort), collects what they
// return and stops them.
ParallelResult run_master(const boost::mpi::communicator& comm, const solve::SystemSource& systems,
                          const solve::SearchOptions& options, const MasterOptions& master,
                          std::vector<solve::DriveState> starts, const solve::DriveControl& control = {});

}  // namespace cdpr::parallel
