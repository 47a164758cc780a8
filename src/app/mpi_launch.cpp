#include "mpi_launch.hpp"

#include <cstdlib>
#include <cstring>
#include <initializer_list>

namespace cdpr::app {

bool launched_by_mpi() {
    if (const char* forced = std::getenv("CDPR_MPI")) return std::strcmp(forced, "0") != 0;
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMIX_NAMESPACE", "PMI_RANK",
                             "PMI_SIZE", "PMI_FD", "MPI_LOCALNRANKS", "MV2_COMM_WORLD_SIZE", "ALPS_APP_PE",
                             "SLURM_PROCID"})
        if (std::getenv(name) != nullptr) return true;
    return false;
}

}  // namespace cdpr::app
