// The paper's Tables 3-4 next to ours: for Example 1 and 2 and each of R1, R2, R3, the median
// wall time of serial solves (one core; the search plus, for R2 and R3, the lift to R1), the
// fastest, the median process CPU time (steadier than wall time on a shared machine),
// boxes processed, the pose solutions found before the lift (R2, R3), the solutions reported
// and how many are certified, and the paper's time (ALIAS, 2-core 2010 laptop, serial column).
// R2 solves the tensions from the force rows (our default), R2p from the paper's (10a), (10d), (10e).
// Not a test: run it on a quiet machine.
//   build/tests/bench/bench_formulations [--repeat N] [--max-time S] [--formulations R1,R2,R2p,R3]
//        [--redundant] [--shaving] [--hc4 5a,5b,...] [--shaving-equations 5a,...]
//        [--tension-filter-only] [CONFIG.yaml ...]
// --tension-filter-only: R2 and R3 filter with the tension test alone (pose_filter.hpp, step 1).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "cdpr/io/config.hpp"
#include "cdpr/solve/serial_driver.hpp"

using namespace cdpr;

namespace {

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

// Tables 3 and 4 of the paper (serial routines); "-": did not finish. The paper's R2 is R2p here.
const char* paper_time(const std::string& config, model::Formulation f, bool paper_r2) {
    const bool ex1 = config == "example1", ex2 = config == "example2";
    switch (f) {
        case model::Formulation::R1: return ex1 ? "202" : ex2 ? "21" : "";
        case model::Formulation::R2: return !paper_r2 ? "" : ex1 ? "97" : ex2 ? "-" : "";
        case model::Formulation::R3: return ex1 ? "101" : ex2 ? "63" : "";
    }
    return "";
}

}  // namespace

int main(int argc, char** argv) try {
    int repeat = 5;
    double max_time = 120.0;
    bool redundant = false, shaving = false;
    model::PoseFilter pose_filter = model::PoseFilter::Equilibrium;
    std::vector<std::string> configs, hc4, shaving_equations, formulations = {"R1", "R2", "R2p", "R3"};
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool has_value = i + 1 < argc;
        if (a == "--repeat" && has_value) repeat = std::max(1, std::atoi(argv[++i]));
        else if (a == "--max-time" && has_value) max_time = std::atof(argv[++i]);
        else if (a == "--formulations" && has_value) formulations = split(argv[++i]);
        else if (a == "--hc4" && has_value) hc4 = split(argv[++i]);
        else if (a == "--shaving-equations" && has_value) shaving_equations = split(argv[++i]);
        else if (a == "--redundant") redundant = true;
        else if (a == "--tension-filter-only") pose_filter = model::PoseFilter::Tensions;
        else if (a == "--shaving") shaving = true;
        else if (a == "--help") {
            std::puts("usage: bench_formulations [--repeat N] [--max-time S] [--formulations R1,R2,R2p,R3] [--redundant]\n"
                      "         [--shaving] [--hc4 5a,5b,...] [--shaving-equations 5a,...] [--tension-filter-only]\n"
                      "         [CONFIG.yaml ...]   (default: both paper examples)");
            return 0;
        } else if (a.rfind("--", 0) == 0) {
            std::fprintf(stderr, "bench_formulations: unknown option or missing value: %s (see --help)\n", a.c_str());
            return 2;
        } else configs.push_back(a);
    }
    if (configs.empty()) configs = {CDPR_SOURCE_DIR "/configs/example1.yaml", CDPR_SOURCE_DIR "/configs/example2.yaml"};
    std::printf("%-10s %-4s %5s %9s %9s %9s %10s %6s %9s %9s %8s\n", "config", "form", "runs", "median_s", "min_s",
                "cpu_s", "boxes", "pose", "solutions", "certified", "paper_s");
    for (const std::string& path : configs) {
        io::Config cfg = io::load_config(path);
        cfg.spec.redundant_equations = redundant;
        cfg.spec.pose_filter = pose_filter;
        cfg.spec.hc4_equations = hc4;
        cfg.spec.shaving_equations = shaving_equations;
        cfg.options.shaving = shaving || cfg.options.shaving;
        solve::DriveControl control;
        control.limits.max_time_s = max_time;
        for (const std::string& name : formulations) {
            // R2p: R2 with the paper's tension rows (10a), (10d), (10e).
            cfg.spec.r2_tensions = name == "R2p" ? model::R2Tensions::Paper : model::R2Tensions::Forces;
            if (!model::parse_formulation(name == "R2p" ? "R2" : name, cfg.spec.formulation)) {
                std::fprintf(stderr, "unknown formulation %s\n", name.c_str());
                return 2;
            }
            const model::DgpProblem problem(cfg.spec);
            std::vector<double> times, cpu;
            solve::DriveResult last;
            std::vector<solve::Solution> lifted;
            for (int r = 0; r < repeat; ++r) {
                solve::SerialDriver driver(problem.system(), cfg.options);
                const auto t0 = std::chrono::steady_clock::now();
                const std::clock_t c0 = std::clock();
                last = driver.run({{problem.canonical_domain()}, {}, {}}, control);
                lifted = problem.lift(last.solutions, cfg.options);
                times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
                cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
                if (!last.complete()) break;  // one capped run says enough
            }
            std::sort(times.begin(), times.end());
            std::sort(cpu.begin(), cpu.end());
            std::size_t reported = 0, certified = 0;
            for (const auto& s : lifted)
                if (problem.report(s)) {
                    ++reported;
                    certified += s.status == solve::SolutionStatus::Certified;
                }
            char pose[16] = "-";
            if (cfg.spec.formulation != model::Formulation::R1) std::snprintf(pose, sizeof pose, "%zu", last.solutions.size());
            std::printf("%-10s %-4s %5zu %9.3f %9.3f %9.3f %10llu %6s %9zu %9zu %8s%s\n", cfg.name.c_str(), name.c_str(),
                        times.size(), times[times.size() / 2], times.front(), cpu[cpu.size() / 2],
                        static_cast<unsigned long long>(last.stats.boxes), pose, reported, certified,
                        paper_time(cfg.name, cfg.spec.formulation, name == "R2p"), last.complete() ? "" : "  (stopped by --max-time)");
            std::fflush(stdout);
        }
    }
} catch (const std::exception& e) {
    std::fprintf(stderr, "bench_formulations: %s\n", e.what());
    return 2;
}
