#pragma once
// A worker (ranks 1..K-1): runs Search::run(box, budget) on each job from the master and
// returns the result, until told to stop; then sends its statistics and returns.
#include <boost/mpi/communicator.hpp>

#include "cdpr/solve/search.hpp"

namespace cdpr::parallel {

void run_worker(const boost::mpi::communicator& comm, const solve::System& system,
                const solve::SearchOptions& options);

}  // namespace cdpr::parallel
