#pragma once
// A worker (ranks 1..K-1): runs Search::run(box, budget) on each job from the master, with the
// Search of the job's system (instance of a batch), and returns the result, until told to stop;
// then sends its statistics and returns. The Searches of the last kKeptSearches instances it
// worked on are kept (the master hands out the instances in order, so a worker meets few at a
// time); an older one is made again from the source if its instance comes back.
#include <cstddef>

#include <boost/mpi/communicator.hpp>

#include "cdpr/solve/search.hpp"
#include "cdpr/solve/system_source.hpp"

namespace cdpr::parallel {

inline constexpr std::size_t kKeptSearches = 16;

void run_worker(const boost::mpi::communicator& comm, const solve::SystemSource& systems,
                const solve::SearchOptions& options);

}  // namespace cdpr::parallel
