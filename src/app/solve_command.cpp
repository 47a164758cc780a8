// cdpr-dgp solve: load and check the config (every rank, agreeing before any work), search the
// whole domain (serially with one rank; with K > 1 ranks rank 0 is the master and the others
// workers), map the solutions back to the input frame, and write the output folder in one go.
#include <chrono>
#include <optional>
#include <iostream>

#include "cdpr/io/output_dir.hpp"
#include "cdpr/io/pending_csv.hpp"
#include "cdpr/io/provenance.hpp"
#include "cdpr/io/solutions_csv.hpp"
#include "cdpr/io/summary_json.hpp"
#include "cdpr/parallel/master.hpp"
#include "cdpr/parallel/worker.hpp"
#include "cdpr/solve/serial_driver.hpp"

#include <boost/mpi/collectives.hpp>
#include <boost/mpi/operations.hpp>
#include "commands.hpp"
#include "exit_status.hpp"
#include "progress_line.hpp"
#include "terminal_table.hpp"

namespace cdpr::app {

namespace fs = std::filesystem;

int run_solve(const CliArgs& args, const boost::mpi::communicator& world) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const bool master = world.rank() == 0;
    std::optional<io::Config> loaded;
    std::optional<model::DgpProblem> built;
    std::optional<io::OutputDir> out;
    fs::path shown_dir;
    int status = kComplete;
    std::string error;
    try {
        loaded.emplace(io::load_config(args.config));
        if (args.formulation) loaded->spec.formulation = *args.formulation;
        built.emplace(make_problem(*loaded));
        shown_dir = args.out ? *args.out : fs::path("results") / (loaded->name.empty() ? "run" : loaded->name);
        if (master) out.emplace(shown_dir);  // a bad --out fails now, not after the search
    } catch (const io::ConfigError& e) {
        status = kBadInput, error = e.what();
    } catch (const io::OutputError& e) {
        status = kBadInput, error = e.what();
    } catch (const std::exception& e) {
        status = kInternal, error = e.what();
    }
    // No rank starts work unless every rank could read the config; rank 0 alone reports.
    int worst = status;
    if (world.size() > 1) boost::mpi::all_reduce(world, status, worst, boost::mpi::maximum<int>());
    if (worst != kComplete) {
        if (master) {
            std::cerr << "cdpr-dgp: error: " << (error.empty() ? "another rank could not load the config" : error) << '\n';
            std::cerr.flush();
        }
        // mpirun aborts the job at the first non-zero exit: let rank 0's line out first.
        if (world.size() > 1) world.barrier();
        return worst;
    }
    const io::Config& config = *loaded;
    const model::DgpProblem& problem = *built;
    parallel::MasterOptions parallel_options = config.parallel;
    if (args.bisections_per_job) parallel_options.bisections_per_job = *args.bisections_per_job;
    if (!master) {
        parallel::run_worker(world, problem.system(), config.options);
        return kComplete;
    }

    if (!args.quiet) {
        std::cout << "cdpr-dgp: solving " << config.path.string() << ": " << describe(config, problem);
        if (world.size() > 1)
            std::cout << "; " << world.size() - 1 << " worker" << (world.size() > 2 ? "s" : "") << ", "
                      << parallel_options.bisections_per_job << " bisections per job";
        std::cout << std::endl;
    }
    ProgressLine progress(!args.quiet);
    auto on_progress = [&](const solve::Progress& p) { progress.report(p); };
    solve::DriveResult result;
    parallel::ParallelResult distributed;
    if (world.size() == 1) {
        solve::SerialDriver driver(problem.system(), config.options);
        result = driver.run({problem.canonical_domain()}, config.limits, on_progress);
    } else {
        distributed = parallel::run_master(world, problem.system(), config.options, parallel_options,
                                           {problem.canonical_domain()}, config.limits, on_progress);
        result = std::move(distributed.drive);
    }
    progress.finish();

    std::vector<model::ReportedSolution> solutions;
    for (const solve::Solution& s : problem.lift(result.solutions, config.options))  // R2, R3: to R1 solutions
        if (std::optional<model::ReportedSolution> r = problem.report(s)) solutions.push_back(*r);
    io::sort_by_point(solutions);

    io::RunSummary summary;
    summary.status = result.complete ? "complete" : "incomplete";
    for (const model::ReportedSolution& s : solutions)
        (s.status == solve::SolutionStatus::Certified ? summary.certified : summary.uncertain)++;
    summary.stats = result.stats;
    summary.solve_s = result.solve_s;
    summary.names.assign(model::kUnknownNames.begin(), model::kUnknownNames.end());
    summary.searched_canonical = problem.searched_domain();
    summary.requested = problem.requested_domain();
    summary.config = config.as_read;
    summary.pending_boxes = result.pending.size();
    if (!result.complete) summary.stopped_by = result.stats.boxes >= config.limits.max_boxes ? "max_boxes" : "max_time";
    summary.ranks = distributed.ranks;
    summary.parallel = parallel_options;
    summary.master_s_per_job = distributed.master_s_per_job;

    out->write("solutions.csv", [&](std::ostream& o) { io::write_solutions_csv(o, solutions); });
    if (!result.complete)
        out->write("pending.csv", [&](std::ostream& o) { io::write_pending_csv(o, problem.system().names, result.pending); });
    summary.total_s = std::chrono::duration<double>(Clock::now() - start).count();
    out->write("summary.json", [&](std::ostream& o) { o << io::summary_json(summary, io::provenance()).dump(2) << '\n'; });
    out->commit();

    if (!args.quiet) {
        print_solution_table(std::cout, solutions);
        char line[256];
        std::snprintf(line, sizeof line, "%zu solution%s (%zu certified, %zu uncertain) in %.2f s, %llu boxes; written to %s",
                      solutions.size(), solutions.size() == 1 ? "" : "s", summary.certified, summary.uncertain,
                      summary.total_s, static_cast<unsigned long long>(result.stats.boxes), shown_dir.string().c_str());
        std::cout << line << '\n';
        if (!result.complete)
            std::cout << "INCOMPLETE: stopped by solver." << summary.stopped_by << " with " << result.pending.size()
                      << " boxes unexplored (listed in " << (shown_dir / "pending.csv").string()
                      << "); solutions may be missing\n";
    }
    return result.complete ? kComplete : kLimit;
}

}  // namespace cdpr::app
