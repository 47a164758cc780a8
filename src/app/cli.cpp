#include "cli.hpp"

#include <cstdlib>

namespace cdpr::app {

const char* help_text() {
    return R"(cdpr-dgp: every equilibrium of a 3-cable parallel robot (direct geometrico-static problem),
found by interval branch-and-contract, each enclosed in a small box and certified where possible.

Usage:
  cdpr-dgp solve CONFIG.yaml [--out DIR] [--quiet] [--formulation F] [--bisections-per-job N]
                 [--resume FILE] [--trace] [--wide] [--set KEY=VALUE ...] [--epsilon X] [--max-time S]
                 [--max-boxes N] [--tension-max T] [--slack-cables]
  mpirun -np K cdpr-dgp solve CONFIG.yaml ...   (rank 0: master, ranks 1..K-1: workers)
  cdpr-dgp check CONFIG.yaml [--formulation F] [--set KEY=VALUE ...] [--epsilon X] ...
  cdpr-dgp --help | --version

Commands:
  solve CONFIG.yaml   Solve the problem the config describes. Prints the solutions as a table
                      and writes DIR/solutions.csv and DIR/summary.json (a batch of instances,
                      cables.batch: also DIR/instances.csv; search.slack_cables: also
                      DIR/families.csv; DIR/pending.csv when a limit or a signal stopped the
                      search). Each file appears whole; a rerun replaces
                      these files and keeps any other; one run at a time per folder (DIR.lock).
                      Saves its state to a checkpoint
                      file (DIR.checkpoint, or checkpoint.file) every checkpoint.interval
                      seconds (default 60) and at the end.
  check CONFIG.yaml   Validate the config only; prints "CONFIG: ok", what it describes, and the box
                      it will search (in the config's frame, and in the canonical one).

Options:
  -o, --out DIR       Output folder of solve (default: results/<config file name without .yaml>/).
                      An existing DIR is used only if it holds an earlier run's summary.json or
                      is empty.
  -q, --quiet         solve: print nothing but errors (no table, no progress line).
  --wide              solve: print the table with every column (the 12 coordinates, width,
                      residual, eigenvalues); by default it fits 100 columns (G, roll, pitch,
                      yaw, tensions, stability; solutions.csv has everything).
  --formulation F     The equation set to solve (overrides solver.formulation): R1 (pose and
                      tensions, 12 unknowns), R2 (tensions eliminated by Cramer's rule) or R3
                      (minors of the equilibrium matrix), both 9 pose unknowns. All three give
                      the same solutions, certified on R1; the solving time differs. Default:
                      R1.
  --bisections-per-job N
                      solve under mpirun: each job a worker runs is N bisections of one box
                      (overrides parallel.bisections_per_job; default 10000).
  --resume FILE       solve: go on from the checkpoint FILE (with any number of ranks) instead of
                      from the whole domain; the result is that of an uninterrupted run. The
                      config must describe the same problem (limits, parallel and checkpoint
                      settings may differ).
  --set KEY=VALUE     Set a config key as if the file said so (validated the same way, recorded
                      in summary.json's config), e.g. --set solver.epsilon=1e-6 or
                      --set 'search.domain={x3: [4, 20]}'; may be repeated, the last one wins.
  --epsilon X, --max-time S, --max-boxes N, --tension-max T
                      Short for --set solver.epsilon=X, solver.max_time=S, solver.max_boxes=N,
                      search.tension_max=T.
  --slack-cables      Also find the equilibria with one cable slack (short for --set
                      search.slack_cables=true; docs/user-guide.md, "Slack cables").
  --trace             solve under mpirun: record every job (worker, times, boxes, message sizes) in
                      DIR/trace.csv, for scripts/trace-model (sets parallel.trace).
  -h, --help          Show this help and exit.
  -V, --version       Show the version, git commit, compiler and build type, and exit.

Exit status:
  0  complete: the whole domain was searched
  1  internal error
  2  bad input (command line, config, output folder); nothing written
  3  stopped by solver.max_time or solver.max_boxes; results are partial, pending.csv lists
     the unexplored boxes
  4  interrupted by SIGUSR1, SIGINT or SIGTERM: a checkpoint was written (the message names
     the command that resumes it); results are partial

Environment:
  CDPR_MPI=1|0        initialise MPI, or not; by default only under a launcher (mpirun, mpiexec,
                      srun): a process started by hand is the serial solver and skips MPI.

The config keys are documented in docs/user-guide.md ("Configuration"); configs/example1.yaml and
configs/example2.yaml are the two examples of the paper.
)";
}

namespace {
// The options that set one config key: --epsilon X is --set solver.epsilon=X.
const char* shortcut_key(const std::string& option) {
    const std::string name = option.substr(0, option.find('='));
    if (name == "--epsilon") return "solver.epsilon";
    if (name == "--max-time") return "solver.max_time";
    if (name == "--max-boxes") return "solver.max_boxes";
    if (name == "--tension-max") return "search.tension_max";
    return nullptr;
}
}  // namespace

CliArgs parse_args(const std::vector<std::string>& args) {
    CliArgs a;
    if (args.empty()) throw UsageError("no command given; try 'cdpr-dgp --help'");
    std::vector<std::string> positional;
    bool only_positional = false;
    bool help = false, version = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& s = args[i];
        if (only_positional || s.empty() || s[0] != '-' || s == "-") {
            positional.push_back(s);
        } else if (s == "--") {
            only_positional = true;
        } else if (s == "-h" || s == "--help") {
            help = true;
        } else if (s == "-V" || s == "--version") {
            version = true;
        } else if (s == "-q" || s == "--quiet") {
            a.quiet = true;
        } else if (s == "--trace") {
            a.trace = true;
        } else if (s == "--slack-cables") {
            a.overrides.push_back({"search.slack_cables", "true"});
        } else if (s == "--wide") {
            a.wide = true;
        } else if (s == "-o" || s == "--out") {
            if (i + 1 >= args.size()) throw UsageError(s + " needs a folder name");
            a.out = args[++i];
        } else if (s.rfind("--out=", 0) == 0) {
            a.out = s.substr(6);
        } else if (s == "--resume" || s.rfind("--resume=", 0) == 0) {
            if (s.size() > 8) a.resume = s.substr(9);
            else if (i + 1 < args.size()) a.resume = args[++i];
            else throw UsageError("--resume needs a checkpoint file");
            if (a.resume->empty()) throw UsageError("--resume needs a checkpoint file");
        } else if (s == "--formulation" || s.rfind("--formulation=", 0) == 0) {
            std::string v;
            if (s.size() > 14 && s[13] == '=') v = s.substr(14);
            else if (i + 1 < args.size()) v = args[++i];
            model::Formulation f;
            if (v.size() == 2 && v[0] == 'r') v[0] = 'R';  // r2 as R2 on the command line
            if (!model::parse_formulation(v, f))
                throw UsageError("--formulation needs R1, R2 or R3 (r1, r2, r3 also do), got '" + v + "'");
            a.formulation = f;
        } else if (s == "--set" || s.rfind("--set=", 0) == 0) {
            std::string v;
            if (s.size() > 6 && s[5] == '=') v = s.substr(6);
            else if (i + 1 < args.size()) v = args[++i];
            const std::size_t eq = v.find('=');
            if (eq == std::string::npos || eq == 0)
                throw UsageError("--set needs KEY=VALUE, e.g. --set solver.epsilon=1e-6, got '" + v + "'");
            a.overrides.push_back({v.substr(0, eq), v.substr(eq + 1)});
        } else if (const char* key = shortcut_key(s)) {
            const std::size_t eq = s.find('=');
            std::string v;
            if (eq != std::string::npos) v = s.substr(eq + 1);
            else if (i + 1 < args.size()) v = args[++i];
            else throw UsageError(s + " needs a value");
            a.overrides.push_back({key, v});
        } else if (s == "--bisections-per-job" || s.rfind("--bisections-per-job=", 0) == 0) {
            std::string v;
            if (s.size() > 20 && s[20] == '=') v = s.substr(21);
            else if (i + 1 < args.size()) v = args[++i];
            char* end = nullptr;
            const unsigned long long n = v.empty() || v[0] == '-' ? 0 : std::strtoull(v.c_str(), &end, 10);
            if (n == 0 || end == nullptr || *end != '\0')
                throw UsageError("--bisections-per-job needs a whole number >= 1, got '" + v + "'");
            a.bisections_per_job = n;
        } else {
            throw UsageError("unknown option '" + s + "'; try 'cdpr-dgp --help'");
        }
    }
    if (help || version) {
        a.command = help ? Command::Help : Command::Version;
        return a;
    }
    if (positional.empty()) throw UsageError("no command given; try 'cdpr-dgp --help'");
    const std::string& cmd = positional[0];
    if (cmd == "help") {
        a.command = Command::Help;
        return a;
    }
    if (cmd == "solve") a.command = Command::Solve;
    else if (cmd == "check") a.command = Command::Check;
    else throw UsageError("unknown command '" + cmd + "'; the commands are solve and check (try 'cdpr-dgp --help')");
    if (positional.size() < 2) throw UsageError(cmd + " needs a config file: cdpr-dgp " + cmd + " CONFIG.yaml");
    if (positional.size() > 2) throw UsageError(cmd + " takes one config file, got also '" + positional[2] + "'");
    a.config = positional[1];
    if (a.out && a.out->empty()) throw UsageError("--out needs a folder name");
    if (a.command == Command::Check && (a.out || a.quiet || a.bisections_per_job || a.resume || a.trace || a.wide))
        throw UsageError(std::string(a.out ? "--out" : a.quiet ? "--quiet" : a.resume ? "--resume" : a.trace ? "--trace" : a.wide ? "--wide" : "--bisections-per-job") +
                         " is an option of solve, not of check");
    return a;
}

}  // namespace cdpr::app
