// cdpr-dgp solve: load and check the config (every rank, agreeing before any work), search the
// whole domain or go on from a checkpoint (serially with one rank; with K > 1 ranks rank 0 is
// the master and the others workers), saving checkpoints on the way, map the solutions back to
// the input frame and write the output folder: a batch that is not a path as its instances finish
// (io/batch_stream.hpp), any other run at the end; the folder is moved into place at the end.
#include <chrono>
#include <cstdlib>
#include <optional>
#include <iostream>

#include "cdpr/io/batch_stream.hpp"
#include "cdpr/io/output_dir.hpp"
#include "cdpr/io/run_report.hpp"
#include "cdpr/io/shortest_number.hpp"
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
parallel::Checkpoint resumed_checkpoint(const fs::path& file, const io::Config& config) {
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
    const std::uint64_t searches = c.first + c.states.size() + c.not_begun;
    if (searches != config.problem_count() || c.first % config.problems_per_instance() != 0 ||
        (c.first > 0 && c.output.empty()))  // cannot happen with the same identity
        throw io::ConfigError("--resume: " + file.string() + ": the checkpoint holds " + std::to_string(searches) +
                              " searches, the config " + std::to_string(config.problem_count()));
    return c;
}

// A batch without a path streams its instances to the output folder as they finish.
bool streamed(const io::Config& config) { return config.batch && !config.trajectory; }

// A shell word: quoted when it holds anything but safe characters.
std::string shell_word(const std::string& w) {
    if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=./:@%,") ==
                          std::string::npos)
        return w;
    std::string q = "'";
    for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// The command that continues this run into the same folder: the launcher line it was started
// with (scripts/mpirun-cdpr passes it in CDPR_LAUNCHER), else mpirun -np K, else the binary; then
// this run's own options with --out and --resume.
std::string resume_command(const CliArgs& args, int ranks, const fs::path& out, const fs::path& checkpoint) {
    std::string cmd;
    const char* launcher = std::getenv("CDPR_LAUNCHER");
    if (ranks > 1 && launcher && *launcher) cmd = launcher;
    else cmd = (ranks > 1 ? "mpirun -np " + std::to_string(ranks) + " " : std::string()) + shell_word(args.program);
    cmd += " solve " + shell_word(args.config.string()) + " --out " + shell_word(out.string()) + " --resume " +
           shell_word(checkpoint.string());
    if (args.formulation) cmd += std::string(" --formulation ") + model::to_string(*args.formulation);
    for (const io::Override& o : args.overrides) cmd += " --set " + shell_word(o.key + "=" + o.value);
    if (args.bisections_per_job) cmd += " --bisections-per-job " + std::to_string(*args.bisections_per_job);
    if (args.trace) cmd += " --trace";
    if (args.wide) cmd += " --wide";
    if (args.quiet) cmd += " --quiet";
    return cmd;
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

int run_solve(const CliArgs& args, const boost::mpi::communicator* world) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const int ranks = world ? world->size() : 1;
    const bool master = !world || world->rank() == 0;
    // Every rank, first thing: a signal (mpirun forwards SIGUSR1 and SIGTERM to all) must not
    // kill a worker before the master has collected its job; only the master acts on it, as
    // soon as the search starts.
    install_interrupt_handlers();
    std::optional<io::Config> loaded;
    std::optional<io::ProblemCache> problems;  // built on demand, per instance
    std::optional<io::OutputDir> out;
    std::optional<io::BatchStream> stream;  // streamed batches: the files written as instances finish
    fs::path shown_dir, checkpoint_path;
    std::vector<solve::DriveState> from;  // from instance `resumed_first` on; those after: not begun
    std::size_t resumed_first = 0;
    int status = kComplete;
    std::string error;
    try {
        loaded.emplace(io::load_config(args.config, args.overrides));
        if (args.formulation) {
            loaded->spec.formulation = *args.formulation;
            loaded->formulation_chosen_by = "--formulation";
        }
        problems.emplace(*loaded);
        shown_dir = args.out ? *args.out : fs::path("results") / (loaded->name.empty() ? "run" : loaded->name);
        checkpoint_path = checkpoint_file(*loaded, shown_dir);
        if (master) {
            out.emplace(shown_dir);  // a bad --out fails now, not after the search
            parallel::Checkpoint resumed;
            if (args.resume) resumed = resumed_checkpoint(*args.resume, *loaded);
            if (!streamed(*loaded) && !resumed.output.empty())
                throw io::ConfigError("--resume: " + args.resume->string() + ": the checkpoint is damaged (a stream's record in a run that streams nothing)");
            from = std::move(resumed.states);
            resumed_first = resumed.first;
            // A finished instance's lift obeys the run's limits and signals, as a report phase does.
            const solve::Limits limits = loaded->limits;
            auto lift_stop = [start, limits](std::uint64_t lift_boxes) {
                if (interrupt_signal() != 0) return solve::StopReason::Interrupted;
                if (std::chrono::duration<double>(Clock::now() - start).count() > limits.max_time_s) return solve::StopReason::MaxTime;
                if (lift_boxes >= limits.max_boxes) return solve::StopReason::MaxBoxes;
                return solve::StopReason::None;
            };
            if (streamed(*loaded)) {
                stream.emplace(*loaded, *problems, *out, resumed.output, lift_stop);
                if (stream->first() != resumed.first)
                    throw io::ConfigError("--resume: " + args.resume->string() + ": the checkpoint is damaged (its record of the rows written does not match its searches)");
            }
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
    if (ranks > 1) boost::mpi::all_reduce(*world, status, worst, boost::mpi::maximum<int>());
    if (worst != kComplete) {
        if (master) {
            std::cerr << "cdpr-dgp: error: " << (error.empty() ? "another rank could not load the config" : error) << '\n';
            std::cerr.flush();
        }
        // mpirun aborts the job at the first non-zero exit: let rank 0's line out first.
        if (ranks > 1) world->barrier();
        return worst;
    }
    const io::Config& config = *loaded;
    const io::ProblemCache& systems = *problems;
    parallel::MasterOptions parallel_options = config.parallel;
    if (args.bisections_per_job) parallel_options.bisections_per_job = *args.bisections_per_job;
    parallel_options.trace = parallel_options.trace || args.trace;
    // A streamed batch's workers report the whole instances they search in chunks, so the master
    // only appends their rows (it reports an instance itself only when it was split into jobs).
    parallel::Reporter reporter;
    if (streamed(config)) {
        reporter.searches_per_instance = parallel_options.report_searches = config.problems_per_instance();
        reporter.report = [&](std::size_t instance, const std::vector<solve::DriveResult>& searches,
                              const parallel::Reporter::Stop& stop) {
            const std::optional<io::InstanceRows> rows = io::make_instance_rows(config, systems, instance, searches, stop);
            return rows ? io::instance_rows_text(*rows) : std::string();
        };
    }
    if (!master) {
        parallel::run_worker(*world, systems, config.options, reporter);
        return kComplete;
    }

    if (!args.quiet) {
        std::cout << "cdpr-dgp: solving " << config.path.string() << ": " << describe(config, *problems->problem(0));
        if (ranks > 1)
            std::cout << "; " << ranks - 1 << " worker" << (ranks > 2 ? "s" : "") << ", "
                      << parallel_options.bisections_per_job << " bisections per job";
        std::cout << std::endl;
        if (args.resume) {
            std::size_t boxes = problems->size() - resumed_first - from.size(), found = 0;  // one per search not begun
            for (const solve::DriveState& s : from) boxes += s.fresh ? 1 : s.boxes.size(), found += s.solutions.size();
            std::cout << "cdpr-dgp: resuming from " << args.resume->string() << ": ";
            if (stream && stream->first() > 0)
                std::cout << stream->first() / config.problems_per_instance() << " instances written before, ";
            std::cout << boxes << " boxes to search, " << found << " solutions found before" << std::endl;
        }
    }
    ProgressLine progress(!args.quiet);
    io::RunSummary summary;
    const std::string identity = io::problem_identity(config).dump();
    auto save = [&](std::size_t first, const std::vector<solve::DriveState>& states) {
        const auto t = Clock::now();
        try {
            parallel::Checkpoint c{identity, config.path.string(), {}, first, {}};
            if (stream) c.first = stream->first(), c.output = stream->state(), c.states = stream->unwritten(states);
            else c.states = states;
            c.not_begun = problems->size() - c.first - c.states.size();
            summary.checkpoint_bytes = parallel::write_checkpoint(checkpoint_path, c);
            ++summary.checkpoint_writes;
            if (stream) stream->checkpointed();
        } catch (const io::OutputError& e) {  // the stream's files could not be flushed: no checkpoint
            progress.finish();
            std::cerr << "cdpr-dgp: warning: no checkpoint written: " << e.what() << '\n';
        } catch (const parallel::CheckpointError& e) {
            progress.finish();
            std::cerr << "cdpr-dgp: warning: " << e.what() << '\n';
        }
        summary.checkpoint_s += std::chrono::duration<double>(Clock::now() - t).count();
    };
    solve::DriveControl control;
    control.limits = config.limits;
    control.on_progress = [&](const solve::Progress& p) { progress.report(p); };
    control.progress_interval_s = progress.interval_s();
    control.on_checkpoint = save;
    control.checkpoint_interval_s = config.checkpoint.interval_s;
    // A stopped lift of a streamed instance stops the search too (its reason is put back below).
    control.interrupted = [&] { return interrupt_signal() != 0 || (stream && stream->stopped() != solve::StopReason::None); };
    if (stream) {
        control.on_finished = [&](std::size_t k, solve::DriveResult&& r) { stream->add(k, std::move(r)); };
    }
    control.handed_over = resumed_first;  // `from` begins with it
    std::uint64_t resumed_boxes = 0;  // limits count this run's boxes only
    for (const solve::DriveState& s : from) resumed_boxes += s.stats.boxes;
    solve::BatchResult result;
    parallel::ParallelResult distributed;
    if (ranks == 1) {
        if (parallel_options.trace)
            std::cerr << "cdpr-dgp: note: a serial run has no jobs to trace (--trace, parallel.trace need mpirun -np K, K >= 2)\n";
        solve::SerialDriver driver(systems, config.options);
        result = driver.run_batch(std::move(from), control);
    } else {
        distributed = parallel::run_master(*world, systems, config.options, parallel_options, std::move(from), control);
        result = std::move(distributed.batch);
    }
    progress.finish();
    if (stream && stream->stopped() != solve::StopReason::None && result.stopped_by == solve::StopReason::Interrupted &&
        interrupt_signal() == 0) {
        result.stopped_by = stream->stopped();
        for (solve::DriveResult& r : result.instances)
            if (r.stopped_by == solve::StopReason::Interrupted) r.stopped_by = stream->stopped();
    }
    save(result.first, result.states());

    // Per instance: the solutions as R1 solutions (R2, R3: lifted) in the input frame, and the counts.
    // After a complete search this phase (the lift, the final check, stability) obeys the run's
    // limits and signals too: stopped, the run is incomplete or interrupted like a stopped search,
    // and --resume (from the checkpoint just saved, which holds the whole search) does it again.
    const std::uint64_t search_boxes = result.stats().boxes - resumed_boxes;
    double last_report_s = 0.0;
    const io::ReportStop stop_report = [&](std::size_t instance, std::uint64_t, std::uint64_t lift_boxes) {
        const double t = std::chrono::duration<double>(Clock::now() - start).count();
        if (t - last_report_s >= progress.interval_s()) {
            last_report_s = t;
            progress.report_phase("lifting the " + std::string(model::to_string(config.spec.formulation)) +
                                      " solutions to R1: instance " + std::to_string(instance + 1) + " of " +
                                      std::to_string(problems->size()) + " | boxes " + std::to_string(lift_boxes),
                                  t);
        }
        if (interrupt_signal() != 0) return solve::StopReason::Interrupted;
        if (t > config.limits.max_time_s) return solve::StopReason::MaxTime;
        if (search_boxes + lift_boxes >= config.limits.max_boxes) return solve::StopReason::MaxBoxes;
        return solve::StopReason::None;
    };
    io::RunReport report;
    if (stream) {  // the instances not written yet: those of a stopped search, or after a stopped lift
        report.report_stopped = stream->stopped() != solve::StopReason::None && result.complete();
        if (report.report_stopped) result.stopped_by = stream->stopped();
        stream->finish(result, report.summary);
        io::describe_run(config, *problems, result, report.report_stopped, report.summary);
    } else {
        report = io::report_run(config, *problems, result, stop_report);
    }
    progress.finish();
    const bool report_stopped = report.report_stopped;
    const std::vector<std::vector<model::ReportedSolution>>& solutions = report.solutions;
    const std::shared_ptr<const model::DgpProblem> first_problem = problems->problem(0);
    const model::DgpProblem& first = *first_problem;
    report.summary.checkpoint_writes = summary.checkpoint_writes;
    report.summary.checkpoint_bytes = summary.checkpoint_bytes;
    report.summary.checkpoint_s = summary.checkpoint_s;
    summary = report.summary;  // write_output_files reads report.summary too
    summary.stopped_by = stop_name(result.stopped_by);
    summary.checkpoint = checkpoint_path.string();
    if (args.resume) summary.resumed_from = args.resume->string();
    summary.ranks = distributed.ranks;
    summary.parallel = parallel_options;
    summary.master_s_per_job = distributed.master_s_per_job;

    const io::FileWriter write = [&](const std::string& name, const std::function<void(std::ostream&)>& body) {
        out->write(name, body);
    };
    if (stream) io::write_pending_file(config, *problems, result, write);
    else io::write_output_files(config, *problems, report, result, write);
    if (parallel_options.trace && ranks > 1)
        out->write("trace.csv", [&](std::ostream& o) { io::write_trace_csv(o, distributed.trace); });
    summary.total_s = std::chrono::duration<double>(Clock::now() - start).count();
    summary.max_rss_kb = parallel::peak_rss_kb();  // the report included
    if (!summary.ranks.empty()) summary.ranks[0].max_rss_kb = summary.max_rss_kb;
    out->write("summary.json", [&](std::ostream& o) { o << io::summary_text(summary); });
    out->commit();

    const std::size_t total = summary.certified + summary.uncertain;
    if (!args.quiet) {
        if (config.batch) print_instance_table(std::cout, summary.instances, summary.instance_count);
        else if (!solutions[0].empty()) print_solution_table(std::cout, solutions[0], args.wide);
        else if (result.complete())
            std::cout << "No equilibrium: the whole domain was searched and holds no solution with tensions "
                      << (first.tension_capped() ? "in [0, " + io::shortest(first.tension_max()) + "] N" : "above 0")
                      << " (this is a complete answer, not an error).\n";
        // Certified solutions are equilibria; an uncertain box may hold one, several or none.
        std::string found;
        if (summary.uncertain == 0)
            found = std::to_string(total) + (total == 1 ? " solution" : " solutions") + " (all certified)";
        else
            found = "at least " + std::to_string(summary.certified) +
                    (summary.certified == 1 ? " equilibrium: " : " equilibria: ") + std::to_string(summary.certified) +
                    " certified, " + std::to_string(summary.uncertain) +
                    (summary.uncertain == 1 ? " uncertain box that may hold more (or none)"
                                            : " uncertain boxes that may hold more (or none)");
        // With a cap, the final line says how many boxes the cap alone discarded: a user sees at
        // the end whether equilibria may lie beyond it.
        std::string cap;
        if (first.tension_capped())
            cap = " (" + std::to_string(summary.stats.beyond_cap) + " discarded for needing a tension above the cap of " +
                  io::shortest(first.tension_max()) + " N, search.tension_max)";
        else if (summary.stats.beyond_cap > 0)
            cap = " (" + std::to_string(summary.stats.beyond_cap) +
                  " discarded for needing a tension above the caps in search.domain)";
        char line[768];
        std::snprintf(line, sizeof line, "%s%s in %.2f s, %llu boxes%s; written to %s", found.c_str(),
                      config.batch ? (" over " + std::to_string(config.lengths.size()) + " instances").c_str() : "",
                      summary.total_s, static_cast<unsigned long long>(summary.stats.boxes), cap.c_str(),
                      shown_dir.string().c_str());
        if (config.slack_cables)
            std::cout << "One-cable families (the platform hanging on one cable, free to turn about it): " << summary.family_arcs
                      << (summary.family_arcs == 1 ? " arc" : " arcs") << ", in " << (shown_dir / "families.csv").string() << ".\n";
        if (config.trajectory) {
            const io::PathSummary& p = summary.path;
            std::cout << "Path: " << p.branches << (p.branches == 1 ? " branch" : " branches") << " over " << p.segments
                      << (p.segments == 1 ? " segment" : " segments") << ", " << p.links
                      << (p.links == 1 ? " link" : " links") << " proved (" << p.links_staying << " staying in the searched set); " << p.appears << " appear, " << p.vanishes
                      << " vanish, " << p.unmatched << " unmatched, " << p.stability_changes << " stability "
                      << (p.stability_changes == 1 ? "change" : "changes") << ", in "
                      << (shown_dir / "branches.csv").string() << ".\n";
        }
        std::cout << line << '\n';
        if (result.stopped_by == solve::StopReason::MaxTime || result.stopped_by == solve::StopReason::MaxBoxes)
            std::cout << "INCOMPLETE: stopped by solver." << summary.stopped_by
                      << (report_stopped ? " while reporting the solutions (the search is complete)"
                                       : " with " + std::to_string(summary.pending_boxes) + " boxes unexplored (listed in " +
                                             (shown_dir / "pending.csv").string() + ")")
                      << "; solutions may be missing; go on with: "
                      << resume_command(args, ranks, shown_dir, checkpoint_path) << '\n';
    }
    if (result.stopped_by == solve::StopReason::Interrupted) {
        std::cerr << "cdpr-dgp: interrupted by " << summary.stopped_by
                  << (report_stopped ? " while reporting the solutions (the search is complete)"
                                   : " with " + std::to_string(summary.pending_boxes) + " boxes unexplored")
                  << "; checkpoint written to " << checkpoint_path.string()
                  << "; resume with: " << resume_command(args, ranks, shown_dir, checkpoint_path) << '\n';
        return kInterrupted;
    }
    return result.complete() ? kComplete : kLimit;
}

}  // namespace cdpr::app
