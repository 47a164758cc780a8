// Serial solve benchmark: for each config, the median wall time of R1 solves (one core), boxes
// processed and solutions, and the median time of what follows the search (lift, the final
// check of each certified solution on the input's numbers, mapping, border merge: report_ms); a
// batch config's instances, and with search.slack_cables each instance's four searches, are solved
// in turn, as by the binary. Not a test: it prints figures to compare, run on a quiet machine.
//   build/tests/bench/bench_solve [--repeat N] [CONFIG.yaml ...]   (default: both paper examples)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cdpr/io/config.hpp"
#include "cdpr/io/run_report.hpp"
#include "cdpr/solve/serial_driver.hpp"

using namespace cdpr;

int main(int argc, char** argv) try {
    int repeat = 5;
    std::vector<std::string> configs;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--help") == 0) {
            std::puts("usage: bench_solve [--repeat N] [CONFIG.yaml ...]   (default: both paper examples)");
            return 0;
        }
        if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
        else configs.push_back(argv[i]);
    }
    if (configs.empty()) configs = {CDPR_SOURCE_DIR "/configs/example1.yaml", CDPR_SOURCE_DIR "/configs/example2.yaml"};
    std::printf("%-24s %8s %10s %10s %10s %10s %10s %10s %10s\n", "config", "runs", "median_s", "min_s", "boxes", "solutions",
                "certified", "verified", "report_ms");
    for (const std::string& path : configs) {
        const io::Config cfg = io::load_config(path);
        const io::ProblemCache problems(cfg);  // as the binary solves them
        std::vector<double> times;
        solve::BatchResult last;
        for (int r = 0; r < repeat; ++r) {
            solve::SerialDriver driver(problems, cfg.options);
            std::vector<solve::DriveState> starts(problems.size(), solve::DriveState::start());
            const auto t0 = std::chrono::steady_clock::now();
            last = driver.run_batch(std::move(starts));
            times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(times.begin(), times.end());
        std::uint64_t reported = 0, certified = 0, verified = 0;
        std::vector<double> report_times;
        for (int r = 0; r < repeat; ++r) {
            solve::BatchResult result = last;
            const auto t0 = std::chrono::steady_clock::now();
            const io::RunReport report = io::report_run(cfg, problems, result, {});
            report_times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            reported = certified = verified = 0;
            for (const auto& instance : report.solutions)
                for (const model::ReportedSolution& s : instance) {
                    ++reported;
                    certified += s.status == solve::SolutionStatus::Certified;
                    verified += s.verified;
                }
        }
        std::sort(report_times.begin(), report_times.end());
        std::printf("%-24s %8d %10.3f %10.3f %10llu %10llu %10llu %10llu %10.3f\n", cfg.name.c_str(), repeat,
                    times[times.size() / 2], times.front(), static_cast<unsigned long long>(last.stats().boxes),
                    static_cast<unsigned long long>(reported), static_cast<unsigned long long>(certified),
                    static_cast<unsigned long long>(verified), 1e3 * report_times[report_times.size() / 2]);
    }
} catch (const std::exception& e) {
    std::fprintf(stderr, "bench_solve: %s\n", e.what());
    return 2;
}
