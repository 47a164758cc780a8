#include "cdpr/solve/serial_driver.hpp"

#include <algorithm>
#include <chrono>

namespace cdpr::solve {

DriveResult SerialDriver::run(DriveState start, const DriveControl& control, std::uint64_t bisections_per_chunk) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    double next_report = control.progress_interval_s;
    double next_checkpoint = control.checkpoint_interval_s;

    DriveResult out;
    out.stats = start.stats;
    const std::uint64_t boxes_before = start.stats.boxes;
    SolutionSet found;
    found.add(start.solutions);
    // Depth first: the list is a stack (back = next), and a chunk's residual boxes go back on top
    // in order.
    std::vector<interval::Box> boxes = std::move(start.boxes);
    std::reverse(boxes.begin(), boxes.end());
    auto state = [&] {
        DriveState s{boxes, found.sorted(), out.stats};
        std::reverse(s.boxes.begin(), s.boxes.end());
        return s;
    };
    while (!boxes.empty()) {
        if (control.interrupted && control.interrupted()) out.stopped_by = StopReason::Interrupted;
        else if (elapsed() >= control.limits.max_time_s) out.stopped_by = StopReason::MaxTime;
        else if (out.stats.boxes - boxes_before >= control.limits.max_boxes) out.stopped_by = StopReason::MaxBoxes;
        if (out.stopped_by != StopReason::None) break;
        const interval::Box box = boxes.back();
        boxes.pop_back();
        if (found.covers(box)) continue;
        SearchResult r = search_.run(box, bisections_per_chunk);
        out.stats += r.stats;
        found.add(r.solutions);
        for (auto it = r.residual.begin(); it != r.residual.end(); ++it) boxes.push_back(*it);
        if (control.on_progress && elapsed() >= next_report) {
            next_report = elapsed() + control.progress_interval_s;
            control.on_progress(Progress{out.stats.boxes, boxes.size(), found.size(), elapsed()});
        }
        if (control.on_checkpoint && elapsed() >= next_checkpoint) {
            control.on_checkpoint(state());
            next_checkpoint = elapsed() + control.checkpoint_interval_s;
        }
    }
    out.solutions = found.sorted();
    out.pending = std::move(boxes);
    std::reverse(out.pending.begin(), out.pending.end());
    out.solve_s = elapsed();
    return out;
}

}  // namespace cdpr::solve
