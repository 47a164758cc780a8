#pragma once
// Whether this process was started by an MPI launcher (mpirun, mpiexec, srun, ...). A process
// started by hand skips MPI_Init altogether and runs the serial solver: Open MPI's singleton
// start-up costs about 0.3 s of wall time here, which was 40 % of a serial solve of Example 1.
namespace cdpr::app {

// True when any variable that the common launchers put in their ranks' environment is set
// (Open MPI, PMIx, PMI/PMI-2 as used by MPICH, Intel MPI and Slurm, MVAPICH, Cray ALPS, and any
// Slurm task), or CDPR_MPI=1 asks for MPI explicitly. Erring towards true is safe: it only
// costs the start-up; a false negative under a multi-rank launch would run K serial copies.
bool launched_by_mpi();

}  // namespace cdpr::app
