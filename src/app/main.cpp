// cdpr-dgp: the command line. Dispatches to the commands and turns every failure into one
// line on stderr and an exit status (docs/user-guide.md "Exit status").
#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cdpr/io/config.hpp"
#include "cdpr/io/output_dir.hpp"
#include "cdpr/io/provenance.hpp"
#include "cli.hpp"
#include "commands.hpp"
#include "exit_status.hpp"
#include "mpi_launch.hpp"

int main(int argc, char** argv) {
    using namespace cdpr;
    // MPI only under an MPI launcher (mpi_launch.hpp); a process started by hand is the serial
    // solver without MPI_Init, and so is a one-rank world.
    std::optional<boost::mpi::environment> env;
    std::optional<boost::mpi::communicator> world;
    if (app::launched_by_mpi()) {
        env.emplace(argc, argv);
        world.emplace();
    }
    const bool root = !world || world->rank() == 0;
    try {
        app::CliArgs args = app::parse_args(std::vector<std::string>(argv + 1, argv + argc));
        if (argc > 0) args.program = argv[0];
        if (args.command == app::Command::Solve) return app::run_solve(args, world ? &*world : nullptr);
        if (!root) return app::kComplete;  // help, version and check print once, from rank 0
        switch (args.command) {
            case app::Command::Help: std::cout << app::help_text(); return app::kComplete;
            case app::Command::Version: std::cout << io::version_line() << '\n'; return app::kComplete;
            case app::Command::Check: return app::run_check(args);
            case app::Command::Solve: break;
        }
    } catch (const app::UsageError& e) {
        if (root) std::cerr << "cdpr-dgp: error: " << e.what() << '\n';
        return app::kBadInput;
    } catch (const io::ConfigError& e) {
        std::cerr << "cdpr-dgp: error: " << e.what() << '\n';
        return app::kBadInput;
    } catch (const io::OutputError& e) {
        std::cerr << "cdpr-dgp: error: " << e.what() << '\n';
        return app::kBadInput;
    } catch (const std::exception& e) {
        std::cerr << "cdpr-dgp: error: " << e.what() << '\n';
        return app::kInternal;
    } catch (...) {
        std::cerr << "cdpr-dgp: internal error: unknown exception\n";
        return app::kInternal;
    }
    return app::kInternal;
}
