// cdpr-dgp solve: load and check the config (every rank, agreeing before any work), search the
// whole domain or go on from a checkpoint (serially with one rank; with K > 1 ranks rank 0 is
// the master and the others workers), saving checkpoints on the way, map the solutions back to
// the input frame, and write the output folder in one go.
#include <chrono>
#include <optional>
#include <iostream>

#include "cdpr/io/output_dir.hpp"
#include "cdpr/io/pending_csv.hpp"
#include "cdpr/io/provenance.hpp"
#include "cdpr/io/solutions_csv.hpp"
#include "cdpr/io/summary_json.hpp"
#include "cdpr/io/trace_csv.hpp"
#include "cdpr/parallel/checkpoint.hpp"
#include "cdpr/parallel/master.hpp"
#include "cdpr/parallel/worker.hpp"
#include "cdpr/solve/serial_driver.hpp"

#include <boost/mpi/collectives.hpp>
#include <boost/mpi/operations.hpp>
#include "commands.hpp"
#include "exit_status.hpp"
#include "interrupt.hpp"
#include "progress_line.hpp"
#include "terminal_table.hpp"

namespace cdpr::app {

namespace fs = std::filesystem;

namespace {

// DIR.checkpoint next to the output folder DIR, unless the config names a file.
fs::path checkpoint_file(const io::Config& config, const fs::path& out_dir) {
    if (config.checkpoint.file) return *config.checkpoint.file;
    fs::path dir = out_dir.lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();
    return dir.string() + ".checkpoint";
}

// The checkpoint to resume from, refused when it belongs to another problem.
solve::DriveState resumed_state(const fs::path& file, const io::Config& config) {
    parallel::Checkpoint c;
    try {
        c = parallel::read_checkpoint(file);
    } catch (const parallel::CheckpointError& e) {
        throw io::ConfigError(std::string("--resume: ") + e.what());
    }
    const nlohmann::json saved = nlohmann::json::parse(c.problem, nullptr, false);
    const nlohmann::json here = io::problem_identity(config);
    if (saved != here) {
        const std::string key = saved.is_discarded() ? std::string("(unreadable)") : io::first_difference(saved, here);
        throw io::ConfigError("--resume: " + file.string() + ": the checkpoint belongs to another problem (written for " +
                              c.config + "; " + key + " differs in " + config.path.string() +
                              "): resume it with the config it was written for");
    }
    return std::move(c.state);
}

const char* stop_name(solve::StopReason r) {
    switch (r) {
        case solve::StopReason::MaxTime: return "max_time";
        case solve::StopReason::MaxBoxes: return "max_boxes";
        case solve::StopReason::Interrupted: return signal_name(interrupt_signal());
        case solve::StopReason::None: break;
    }
    return "";
}

}  // namespace

int run_solve(const CliArgs& args, const boost::mpi::communicator& world) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const bool master = world.rank() == 0;
    // Every rank, first thing: a signal (mpirun forwards SIGUSR1 and SIGTERM to all) must not
    // kill a worker before the master has collected its job; only the master acts on it, as
    // soon as the search starts.
    install_interrupt_handlers();
    std::optional<io::Config> loaded;
    std::optional<model::DgpProblem> built;
    std::optional<io::OutputDir> out;
    fs::path shown_dir, checkpoint_path;
    solve::DriveState from;
    int status = kComplete;
    std::string error;
    try {
        loaded.emplace(io::load_config(args.config));
        built.emplace(make_problem(*loaded));
        shown_dir = args.out ? *args.out : fs::path("results") / (loaded->name.empty() ? "run" : loaded->name);
        checkpoint_path = checkpoint_file(*loaded, shown_dir);
        if (master) {
            out.emplace(shown_dir);  // a bad --out fails now, not after the search
            from = args.resume ? resumed_state(*args.resume, *loaded)
                                : solve::DriveState{{built->canonical_domain()}, {}, {}};
        }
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
    parallel_options.trace = parallel_options.trace || args.trace;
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
        if (args.resume)
            std::cout << "cdpr-dgp: resuming from " << args.resume->string() << ": " << from.boxes.size()
                      << " boxes to search, " << from.solutions.size() << " solutions found before" << std::endl;
    }
    ProgressLine progress(!args.quiet);
    io::RunSummary summary;
    const std::string identity = io::problem_identity(config).dump();
    auto save = [&](const solve::DriveState& state) {
        const auto t = Clock::now();
        try {
            summary.checkpoint_bytes = parallel::write_checkpoint(checkpoint_path, {identity, config.path.string(), state});
            ++summary.checkpoint_writes;
        } catch (const parallel::CheckpointError& e) {
            progress.finish();
            std::cerr << "cdpr-dgp: warning: " << e.what() << '\n';
        }
        summary.checkpoint_s += std::chrono::duration<double>(Clock::now() - t).count();
    };
    solve::DriveControl control;
    control.limits = config.limits;
    control.on_progress = [&](const solve::Progress& p) { progress.report(p); };
    control.on_checkpoint = save;
    control.checkpoint_interval_s = config.checkpoint.interval_s;
    control.interrupted = [] { return interrupt_signal() != 0; };
    solve::DriveResult result;
    parallel::ParallelResult distributed;
    if (world.size() == 1) {
        if (parallel_options.trace)
            std::cerr << "cdpr-dgp: note: a serial run has no jobs to trace (--trace, parallel.trace need mpirun -np K, K >= 2)\n";
        solve::SerialDriver driver(problem.system(), config.options);
        result = driver.run(std::move(from), control);
    } else {
        distributed = parallel::run_master(world, problem.system(), config.options, parallel_options, std::move(from), control);
        result = std::move(distributed.drive);
    }
    progress.finish();
    save(result.state());

    std::vector<model::ReportedSolution> solutions;
    for (const solve::Solution& s : result.solutions)
        if (std::optional<model::ReportedSolution> r = problem.report(s)) solutions.push_back(*r);
    io::sort_by_point(solutions);

    summary.status = result.complete() ? "complete"
                     : result.stopped_by == solve::StopReason::Interrupted ? "interrupted"
                                                                          : "incomplete";
    for (const model::ReportedSolution& s : solutions)
        (s.status == solve::SolutionStatus::Certified ? summary.certified : summary.uncertain)++;
    summary.stats = result.stats;
    summary.solve_s = result.solve_s;
    summary.names = problem.system().names;
    summary.searched_canonical = problem.canonical_domain();
    summary.requested = problem.requested_domain();
    summary.config = config.as_read;
    summary.pending_boxes = result.pending.size();
    summary.stopped_by = stop_name(result.stopped_by);
    summary.checkpoint = checkpoint_path.string();
    if (args.resume) summary.resumed_from = args.resume->string();
    summary.ranks = distributed.ranks;
    summary.parallel = parallel_options;
    summary.master_s_per_job = distributed.master_s_per_job;

    out->write("solutions.csv", [&](std::ostream& o) { io::write_solutions_csv(o, solutions); });
    if (!result.complete())
        out->write("pending.csv", [&](std::ostream& o) { io::write_pending_csv(o, problem.system().names, result.pending); });
    if (parallel_options.trace && world.size() > 1)
        out->write("trace.csv", [&](std::ostream& o) { io::write_trace_csv(o, distributed.trace); });
    summary.total_s = std::chrono::duration<double>(Clock::now() - start).count();
    out->write("summary.json", [&](std::ostream& o) { o << io::summary_json(summary, io::provenance()).dump(2) << '\n'; });
    out->commit();

    if (!args.quiet) {
        if (!solutions.empty()) print_solution_table(std::cout, solutions);
        else if (result.complete())
            std::cout << "No equilibrium: the whole domain was searched and holds no solution with tensions in [0, "
                      << problem.tension_max() << "] N (this is a complete answer, not an error).\n";
        char line[256];
        std::snprintf(line, sizeof line, "%zu solution%s (%zu certified, %zu uncertain) in %.2f s, %llu boxes; written to %s",
                      solutions.size(), solutions.size() == 1 ? "" : "s", summary.certified, summary.uncertain,
                      summary.total_s, static_cast<unsigned long long>(result.stats.boxes), shown_dir.string().c_str());
        std::cout << line << '\n';
        if (result.stopped_by == solve::StopReason::MaxTime || result.stopped_by == solve::StopReason::MaxBoxes)
            std::cout << "INCOMPLETE: stopped by solver." << summary.stopped_by << " with " << result.pending.size()
                      << " boxes unexplored (listed in " << (shown_dir / "pending.csv").string()
                      << "); solutions may be missing; go on with --resume " << checkpoint_path.string() << '\n';
    }
    if (result.stopped_by == solve::StopReason::Interrupted) {
        std::cerr << "cdpr-dgp: interrupted by " << summary.stopped_by << " with " << result.pending.size()
                  << " boxes unexplored; checkpoint written to " << checkpoint_path.string() << "; resume with: "
                  << (world.size() > 1 ? "mpirun ... " : "") << "cdpr-dgp solve " << config.path.string()
                  << " --resume " << checkpoint_path.string() << '\n';
        return kInterrupted;
    }
    return result.complete() ? kComplete : kLimit;
}

}  // namespace cdpr::app
