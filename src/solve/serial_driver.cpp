#include "cdpr/solve/serial_driver.hpp"

#include "cdpr/solve/volume_share.hpp"

#include <algorithm>
#include <chrono>

namespace cdpr::solve {

SerialDriver::SerialDriver(std::vector<const System*> systems, const SearchOptions& options)
    : owned_(std::make_unique<SystemList>(std::move(systems))), systems_(owned_.get()), options_(options) {}

DriveResult SerialDriver::run(DriveState start, const DriveControl& control, std::uint64_t bisections_per_chunk) {
    // The other systems' starts: nothing to search (an instance with no box left).
    std::vector<DriveState> starts(systems_->size());
    starts[0] = std::move(start);
    DriveControl first_only = control;
    first_only.handed_over = 0;
    BatchResult r = run_batch(std::move(starts), first_only, bisections_per_chunk);
    if (r.first == 0) return std::move(r.instances[0]);
    DriveResult handed;  // given to on_finished: its counters
    handed.stats = r.handed, handed.solve_s = r.solve_s;
    return handed;
}

BatchResult SerialDriver::run_batch(std::vector<DriveState> starts, const DriveControl& control,
                                    std::uint64_t bisections_per_chunk) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
    double next_report = control.progress_interval_s;
    double next_checkpoint = control.checkpoint_interval_s;

    const std::size_t n = systems_->size();
    const std::size_t first = std::min(control.handed_over, n);
    if (starts.size() > n - first) starts.resize(n - first);
    // starts[k - first] is instance k's; the instances after the last were not begun.
    auto start_of = [&](std::size_t k) { return k - first < starts.size() ? &starts[k - first] : nullptr; };
    BatchResult out;
    out.first = first, out.size = n;
    std::uint64_t boxes_before = 0, boxes_done = 0;
    std::size_t solutions_finished = 0;  // of the instances done
    std::size_t later_boxes = n - first - starts.size();  // of the instances after the one searched
    for (const DriveState& s : starts) boxes_before += s.stats.boxes, later_boxes += s.fresh ? 1 : s.boxes.size();
    // The share of the domains' volume left in the instances after k (each domain counting 1):
    // summed once per progress line, a fresh instance counting 1 without its domain.
    auto later_volume = [&](std::size_t k) {
        double left = static_cast<double>(n - std::max(first + starts.size(), k + 1));  // not begun
        for (std::size_t j = k + 1; j - first < starts.size(); ++j) {
            if (starts[j - first].fresh) left += 1.0;
            else if (!starts[j - first].boxes.empty()) {
                const interval::Box domain = systems_->domain(j);
                for (const interval::Box& b : starts[j - first].boxes) left += volume_share(domain, b);
            }
        }
        return left;
    };
    for (std::size_t k = first; k < n; ++k) {
        DriveState begun = DriveState::start();
        if (DriveState* s = start_of(k)) begun = std::move(*s), *s = DriveState{};
        DriveResult r;
        later_boxes -= begun.fresh ? 1 : begun.boxes.size();
        r.stats = begun.stats;
        SolutionSet found;
        found.add(begun.solutions);
        // Depth first: the list is a stack (back = next), and a chunk's residual boxes go back on
        // top in order.
        std::vector<interval::Box> boxes = std::move(begun.boxes);
        std::reverse(boxes.begin(), boxes.end());
        bool fresh = begun.fresh;
        auto states = [&] {
            std::vector<DriveState> all;
            for (const DriveResult& held : out.instances) all.push_back(held.state());
            all.push_back({{boxes.rbegin(), boxes.rend()}, found.sorted(), r.stats, fresh});
            for (std::size_t j = k + 1; start_of(j); ++j) all.push_back(*start_of(j));
            return all;
        };
        std::shared_ptr<const System> system;  // taken when the first box is searched
        std::unique_ptr<Search> search;
        interval::Box domain;
        while ((fresh || !boxes.empty()) && out.stopped_by == StopReason::None) {
            if (control.interrupted && control.interrupted()) out.stopped_by = StopReason::Interrupted;
            else if (elapsed() >= control.limits.max_time_s) out.stopped_by = StopReason::MaxTime;
            else if (boxes_done >= control.limits.max_boxes) out.stopped_by = StopReason::MaxBoxes;
            if (out.stopped_by != StopReason::None) break;
            if (!search) {
                system = systems_->system(k);
                search = std::make_unique<Search>(*system, options_);
                domain = system->domain;
            }
            if (fresh) boxes.push_back(domain), fresh = false;
            const interval::Box box = boxes.back();
            boxes.pop_back();
            if (found.covers(box)) continue;
            SearchResult sr = search->run(box, bisections_per_chunk);
            r.stats += sr.stats;
            boxes_done += sr.stats.boxes;
            found.add(sr.solutions);
            for (auto it = sr.residual.begin(); it != sr.residual.end(); ++it) boxes.push_back(*it);
            if (control.on_progress && elapsed() >= next_report) {
                next_report = elapsed() + control.progress_interval_s;
                Progress p{boxes_before + boxes_done, boxes.size() + later_boxes, solutions_finished + found.size(), elapsed()};
                double left = later_volume(k);
                for (const interval::Box& b : boxes) left += volume_share(domain, b);
                p.volume_left = left / static_cast<double>(n);
                control.on_progress(p);
            }
            if (control.on_checkpoint && elapsed() >= next_checkpoint) {
                control.on_checkpoint(out.first, states());
                next_checkpoint = elapsed() + control.checkpoint_interval_s;
            }
        }
        r.solutions = found.sorted();
        r.pending.assign(boxes.rbegin(), boxes.rend());
        r.fresh = fresh;
        r.stopped_by = r.pending_count() == 0 ? StopReason::None : out.stopped_by;
        solutions_finished += r.solutions.size();
        if (control.on_finished && r.pending_count() == 0 && out.instances.empty()) {  // the instances are taken in order
            out.handed += r.stats;
            out.first = k + 1;
            control.on_finished(k, std::move(r));
        } else {
            out.instances.push_back(std::move(r));
        }
        if (out.stopped_by != StopReason::None) {  // the instances reached by none keep their start
            for (std::size_t j = k + 1; start_of(j); ++j) {
                const DriveState& s = *start_of(j);
                DriveResult later{s.solutions, s.boxes, s.stats, StopReason::None, 0.0, s.fresh};
                if (later.pending_count() > 0) later.stopped_by = out.stopped_by;
                out.instances.push_back(std::move(later));
            }
            break;
        }
    }
    out.solve_s = elapsed();
    for (DriveResult& r : out.instances) r.solve_s = out.solve_s;
    return out;
}

}  // namespace cdpr::solve
