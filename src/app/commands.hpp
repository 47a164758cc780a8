#pragma once
// The commands of cdpr-dgp; each returns the exit status, and throws io::ConfigError or
// io::OutputError for bad input (main turns them into one line on stderr and status 2).
#include <string>
#include <vector>

#include <boost/mpi/communicator.hpp>

#include "cdpr/io/config.hpp"
#include "cdpr/model/dgp_problem.hpp"
#include "cli.hpp"

namespace cdpr::app {

// Under mpirun every rank calls it: rank 0 runs the master and writes the results. `world` is
// null when MPI was not initialised (a process started by hand): the serial solver.
int run_solve(const CliArgs& args, const boost::mpi::communicator* world);
int run_check(const CliArgs& args);

// One line: lengths (or the batch's size), load, tension bound, formulation and options, limits.
std::string describe(const io::Config& config, const model::DgpProblem& problem);

}  // namespace cdpr::app
