#include "cdpr/solve/serial_driver.hpp"

#include <chrono>

namespace cdpr::solve {

DriveResult SerialDriver::run(std::vector<interval::Box> boxes, const Limits& limits,
                              const std::function<void(const Progress&)>& on_progress,
                              double progress_interval_s, std::uint64_t bisections_per_chunk) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    double next_report = progress_interval_s;

    DriveResult out;
    SolutionSet found;
    // Depth first: the list is a stack, and a chunk's residual boxes go back on top in order.
    std::reverse(boxes.begin(), boxes.end());
    while (!boxes.empty()) {
        if (elapsed() >= limits.max_time_s || out.stats.boxes >= limits.max_boxes) {
            out.complete = false;
            break;
        }
        const interval::Box box = boxes.back();
        boxes.pop_back();
        if (found.covers(box)) continue;
        SearchResult r = search_.run(box, bisections_per_chunk);
        out.stats += r.stats;
        found.add(r.solutions);
        for (auto it = r.residual.begin(); it != r.residual.end(); ++it) boxes.push_back(*it);
        if (on_progress && elapsed() >= next_report) {
            next_report = elapsed() + progress_interval_s;
            on_progress(Progress{out.stats.boxes, boxes.size(), found.size(), elapsed()});
        }
    }
    out.solutions = found.sorted();
    out.pending = std::move(boxes);
    out.solve_s = elapsed();
    return out;
}

}  // namespace cdpr::solve
