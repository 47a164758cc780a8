#pragma once
// A worker (ranks 1..K-1): runs Search::run(box, budget) on each job from the master, with the
// Search of the job's system (instance of a batch, made on first use), and returns the result,
// until told to stop; then sends its statistics and returns.
#include <vector>

#include <boost/mpi/communicator.hpp>

#include "cdpr/solve/search.hpp"

namespace cdpr::parallel {

void run_worker(const boost::mpi::communicator& comm, const std::vector<const solve::System*>& systems,
                const solve::SearchOptions& options);

}  // namespace cdpr::parallel
