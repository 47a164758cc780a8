// Serial solve benchmark: for each config, the median wall time of R1 solves (one core), boxes
// processed and solutions, and the median time of what follows the search (lift, the final
// check of each certified solution on the input's numbers, mapping: report_ms); a batch config's instances are solved in turn, as by the binary. Not a test: it prints figures to compare, run on a quiet machine.
//   build/tests/bench/bench_solve [--repeat N] [CONFIG.yaml ...]   (default: both paper examples)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "cdpr/io/config.hpp"
#include "cdpr/solve/serial_driver.hpp"

using namespace cdpr;

int main(int argc, char** argv) {
    int repeat = 5;
    std::vector<std::string> configs;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
        else configs.push_back(argv[i]);
    }
    if (configs.empty()) configs = {CDPR_SOURCE_DIR "/configs/example1.yaml", CDPR_SOURCE_DIR "/configs/example2.yaml"};
    std::printf("%-24s %8s %10s %10s %10s %10s %10s %10s %10s\n", "config", "runs", "median_s", "min_s", "boxes", "solutions",
                "certified", "verified", "report_ms");
    for (const std::string& path : configs) {
        const io::Config cfg = io::load_config(path);
        std::vector<model::DgpProblem> problems;  // every instance of a batch, as the binary solves them
        for (std::size_t k = 0; k < cfg.lengths.size(); ++k) problems.emplace_back(cfg.instance(k));
        std::vector<const solve::System*> systems;
        for (const model::DgpProblem& p : problems) systems.push_back(&p.system());
        std::vector<double> times;
        solve::BatchResult last;
        for (int r = 0; r < repeat; ++r) {
            solve::SerialDriver driver(systems, cfg.options);
            std::vector<solve::DriveState> starts;
            for (const model::DgpProblem& p : problems) starts.push_back({{p.canonical_domain()}, {}, {}});
            const auto t0 = std::chrono::steady_clock::now();
            last = driver.run_batch(std::move(starts));
            times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(times.begin(), times.end());
        std::size_t reported = 0, certified = 0, verified = 0;
        std::vector<double> report_times;
        for (int r = 0; r < repeat; ++r) {
            reported = certified = verified = 0;
            const auto t0 = std::chrono::steady_clock::now();
            for (std::size_t k = 0; k < problems.size(); ++k)
                for (const auto& s : problems[k].lift(last.instances[k].solutions, cfg.options))  // R2, R3: to R1
                    if (const auto rep = problems[k].report(s)) {
                        ++reported;
                        certified += rep->status == solve::SolutionStatus::Certified;
                        verified += rep->verified;
                    }
            report_times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(report_times.begin(), report_times.end());
        std::printf("%-24s %8d %10.3f %10.3f %10llu %10zu %10zu %10zu %10.3f\n", cfg.name.c_str(), repeat,
                    times[times.size() / 2], times.front(), static_cast<unsigned long long>(last.stats().boxes), reported,
                    certified, verified, 1e3 * report_times[report_times.size() / 2]);
    }
}
