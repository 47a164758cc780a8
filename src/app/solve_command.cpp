// cdpr-dgp solve: load and check the config, search the whole domain (serially for now), map
// the solutions back to the input frame, and write the output folder in one go.
#include <chrono>
#include <iostream>

#include "cdpr/io/output_dir.hpp"
#include "cdpr/io/pending_csv.hpp"
#include "cdpr/io/provenance.hpp"
#include "cdpr/io/solutions_csv.hpp"
#include "cdpr/io/summary_json.hpp"
#include "cdpr/solve/serial_driver.hpp"
#include "commands.hpp"
#include "exit_status.hpp"
#include "progress_line.hpp"
#include "terminal_table.hpp"

namespace cdpr::app {

namespace fs = std::filesystem;

int run_solve(const CliArgs& args) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const io::Config config = io::load_config(args.config);
    const model::DgpProblem problem = make_problem(config);
    const fs::path shown_dir = args.out ? *args.out : fs::path("results") / (config.name.empty() ? "run" : config.name);
    io::OutputDir out(shown_dir);  // a bad --out fails now, not after the search

    if (!args.quiet) std::cout << "cdpr-dgp: solving " << config.path.string() << ": " << describe(config, problem) << std::endl;
    ProgressLine progress(!args.quiet);
    solve::SerialDriver driver(problem.system(), config.options);
    const solve::DriveResult result = driver.run({problem.canonical_domain()}, config.limits,
                                                 [&](const solve::Progress& p) { progress.report(p); });
    progress.finish();

    std::vector<model::ReportedSolution> solutions;
    for (const solve::Solution& s : result.solutions)
        if (std::optional<model::ReportedSolution> r = problem.report(s)) solutions.push_back(*r);
    io::sort_by_point(solutions);

    io::RunSummary summary;
    summary.status = result.complete ? "complete" : "incomplete";
    for (const model::ReportedSolution& s : solutions)
        (s.status == solve::SolutionStatus::Certified ? summary.certified : summary.uncertain)++;
    summary.stats = result.stats;
    summary.solve_s = result.solve_s;
    summary.names = problem.system().names;
    summary.searched_canonical = problem.canonical_domain();
    summary.requested = problem.requested_domain();
    summary.config = config.as_read;
    summary.pending_boxes = result.pending.size();
    if (!result.complete) summary.stopped_by = result.stats.boxes >= config.limits.max_boxes ? "max_boxes" : "max_time";

    out.write("solutions.csv", [&](std::ostream& o) { io::write_solutions_csv(o, solutions); });
    if (!result.complete)
        out.write("pending.csv", [&](std::ostream& o) { io::write_pending_csv(o, problem.system().names, result.pending); });
    summary.total_s = std::chrono::duration<double>(Clock::now() - start).count();
    out.write("summary.json", [&](std::ostream& o) { o << io::summary_json(summary, io::provenance()).dump(2) << '\n'; });
    out.commit();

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
