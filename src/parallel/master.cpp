#include "cdpr/parallel/master.hpp"

#include "cdpr/solve/volume_share.hpp"

#include <boost/mpi/packed_oarchive.hpp>
#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <memory>

#include "cdpr/parallel/message_wait.hpp"
#include "cdpr/parallel/protocol.hpp"
#include "cdpr/solve/search.hpp"

namespace cdpr::parallel {

namespace mpi = boost::mpi;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// A box of the list with the instance it belongs to.
struct Item {
    std::uint32_t instance = 0;
    interval::Box box;
};

// What the master holds of an instance between its beginning and its hand-over.
struct Slot {
    solve::SolutionSet found;
    solve::SearchStats stats;
    std::uint32_t open = 0;  // its boxes on the list or out in jobs (a chunk: 1)
    bool fresh = false;      // not begun yet
    bool chunked = false;    // out in a chunk, no result yet (a checkpoint: not begun)
    std::string report;      // its instance's report, made by a worker (DriveResult::report)
};

// A chunk's instances: about a quarter of each worker's share of those left, so chunks shrink
// towards the end (guided self-scheduling) and the last ones finish together.
constexpr std::size_t kMaxChunkInstances = 16;

}  // namespace

ParallelResult run_master(const mpi::communicator& comm, const solve::SystemSource& systems,
                          const solve::SearchOptions& options, const MasterOptions& master,
                          std::vector<solve::DriveState> starts, const solve::DriveControl& control) {
    using solve::StopReason;
    const auto t0 = Clock::now();
    const double cpu_at_start = process_cpu_seconds();
    const int workers = comm.size() - 1;
    const std::size_t n = systems.size();
    ParallelResult out;
    out.ranks.resize(comm.size());
    for (int r = 0; r < comm.size(); ++r) out.ranks[r].rank = r;
    RankStats& me = out.ranks[0];
    StopReason stopped_by = StopReason::None;

    // The window: instance base + j in window[j]; those before base were handed over, those from
    // next_new on not begun (no slot yet). So the master holds the instances in progress only.
    std::size_t base = std::min(control.handed_over, n);
    if (starts.size() > n - base) starts.resize(n - base);
    std::deque<Slot> window(starts.size());
    std::size_t next_new = base + starts.size();
    auto slot = [&](std::size_t k) -> Slot& { return window[k - base]; };
    std::uint64_t boxes_before = 0, boxes_done = 0;
    std::vector<Item> list;  // a stack: back() is next; the first instance's first box on top
    std::deque<std::uint32_t> fresh;  // instances of the window not begun, in order (front = next)
    for (std::size_t j = starts.size(); j-- > 0;) {
        const std::uint32_t k = static_cast<std::uint32_t>(base + j);
        slot(k).found.add(starts[j].solutions);
        slot(k).stats = starts[j].stats;
        slot(k).fresh = starts[j].fresh;
        boxes_before += starts[j].stats.boxes;
        if (starts[j].fresh) fresh.push_front(k);
        for (auto it = starts[j].boxes.rbegin(); it != starts[j].boxes.rend(); ++it) list.push_back({k, *it});
    }
    starts.clear();
    auto all_begun = [&] { return fresh.empty() && next_new == n; };
    // Chunks: the instances not begun go out whole, a few to a job, searched and reported by the
    // worker, when there are enough of them to keep every worker's slots filled twice over.
    const std::size_t per = std::max<std::size_t>(1, master.report_searches);
    const std::size_t slots = static_cast<std::size_t>(workers) * static_cast<std::size_t>(master.jobs_in_flight);
    const bool chunks = master.report_searches > 0 && (n - next_new) / per >= 2 * slots;
    std::size_t chunked_out = 0;  // searches out in chunks
    // Begins fresh instances while the list holds fewer than `boxes` boxes: their domains go
    // under the boxes of the instances begun before, the lowest index nearest the top, so the
    // instances are taken in order.
    auto begin_fresh = [&](std::size_t boxes) {
        if (list.size() >= boxes || all_begun()) return;
        std::vector<Item> begun;  // in index order
        while (list.size() + begun.size() < boxes && !all_begun()) {
            std::uint32_t k;
            if (!fresh.empty()) {
                k = fresh.front();
                fresh.pop_front();
            } else if (chunks && next_new % per == 0) {
                break;  // the rest go out in chunks
            } else {
                k = static_cast<std::uint32_t>(next_new++);
                window.emplace_back();
            }
            slot(k).fresh = false;
            ++slot(k).open;
            begun.push_back({k, systems.domain(k)});
        }
        list.insert(list.begin(), begun.rbegin(), begun.rend());
    };
    std::map<std::uint64_t, Item> in_flight_items;        // job id -> its box, for checkpoints
    std::map<std::uint64_t, JobRecord> in_flight_records;  // job id -> its trace so far
    auto states = [&] {  // of the window, from instance base on
        std::vector<solve::DriveState> s(window.size());
        for (std::size_t j = 0; j < window.size(); ++j)
            s[j].solutions = window[j].found.sorted(), s[j].stats = window[j].stats,
            s[j].fresh = window[j].fresh || window[j].chunked;
        for (const auto& [id, item] : in_flight_items) s[item.instance - base].boxes.push_back(item.box);
        for (auto it = list.rbegin(); it != list.rend(); ++it) s[it->instance - base].boxes.push_back(it->box);
        return s;
    };
    auto interrupted = [&] { return control.interrupted && control.interrupted(); };
    std::size_t solutions_handed = 0;  // by the instances handed over (their sets are emptied)
    // Hands over, in order, the instances whose search is finished (none of their boxes left).
    auto hand_over = [&] {
        if (!control.on_finished) return;
        while (!window.empty() && window.front().open == 0 && !window.front().fresh) {
            solve::DriveResult r;
            r.solutions = window.front().found.sorted();
            r.stats = window.front().stats;
            r.report = std::move(window.front().report);
            out.batch.handed += r.stats;
            solutions_handed += r.solutions.size();
            window.pop_front();
            control.on_finished(base++, std::move(r));
        }
    };
    auto solutions_so_far = [&] {
        std::size_t s = solutions_handed;
        for (const Slot& w : window) s += w.found.size();
        return s;
    };

    // Split until every worker can be fed (with the Search the workers run): breadth first, one
    // bisection of the oldest box at a time, so the list grows by up to one box per bisection. (A
    // depth-first split holds about one box per level of the tree and, with many workers, may
    // never get there: the master then searched the whole tree alone.) At most `wanted`
    // bisections: a tree too thin to hold that many boxes soon is left to the short-job rule
    // below rather than searched by the master.
    const std::size_t wanted = static_cast<std::size_t>(workers) * master.boxes_per_worker;
    begin_fresh(wanted);
    std::map<std::uint32_t, std::pair<std::shared_ptr<const solve::System>, std::unique_ptr<solve::Search>>> searches;
    std::deque<Item> queue(list.rbegin(), list.rend());  // front = oldest
    for (std::size_t budget = wanted; !queue.empty() && queue.size() < wanted && budget > 0 && !interrupted(); --budget) {
        const Item item = queue.front();
        queue.pop_front();
        auto& [system, search] = searches[item.instance];
        if (!search) {
            system = systems.system(item.instance);
            search = std::make_unique<solve::Search>(*system, options);
        }
        solve::SearchResult r = search->run(item.box, 1);
        me.boxes += r.stats.boxes;
        boxes_done += r.stats.boxes;
        slot(item.instance).stats += r.stats;
        slot(item.instance).found.add(r.solutions);
        for (const auto& b : r.residual) queue.push_back({item.instance, b});
    }
    list.assign(queue.rbegin(), queue.rend());
    searches.clear();
    for (Slot& w : window) w.open = 0;
    for (const Item& i : list) ++slot(i.instance).open;
    hand_over();
    // The domains of the instances with boxes out, for the share of the volume left.
    std::map<std::uint32_t, interval::Box> domains;
    auto domain_of = [&](std::uint32_t k) -> const interval::Box& {
        auto it = domains.find(k);
        if (it == domains.end()) it = domains.emplace(k, systems.domain(k)).first;
        return it->second;
    };

    const std::size_t enough = 2 * static_cast<std::size_t>(workers) * static_cast<std::size_t>(master.jobs_in_flight);
    std::vector<int> in_flight(comm.size(), 0);
    int total_in_flight = 0;
    std::uint64_t next_id = 0;
    double next_report = control.progress_interval_s;
    double next_checkpoint = control.checkpoint_interval_s;
    double handling_s = 0.0;
    const BackoffWait waiter;
    // Sends worker w the next chunk: whole instances not begun, from next_new on.
    auto send_chunk = [&](int w) {
        const std::size_t left = (n - next_new) / per;
        const std::size_t instances = std::clamp<std::size_t>(left / (4 * slots), 1, kMaxChunkInstances);
        const std::uint32_t first = static_cast<std::uint32_t>(next_new);
        const std::uint32_t count = static_cast<std::uint32_t>(std::min(instances * per, n - next_new));
        for (std::uint32_t i = 0; i < count; ++i) {
            window.emplace_back();
            window.back().chunked = true, window.back().open = 1;
        }
        next_new += count;
        chunked_out += count;
        const std::uint64_t box_limit = control.limits.max_boxes;
        const Job job{next_id++, first, {}, master.bisections_per_job, count, box_limit > boxes_done ? box_limit - boxes_done : 0};
        mpi::packed_oarchive archive(comm);
        archive << job;
        comm.send(w, kJob, archive);
        ++me.messages_sent;
        me.bytes_sent += archive.size();
        if (master.trace) {
            JobRecord rec;
            rec.id = job.id, rec.worker = w, rec.instance = first, rec.budget = job.budget, rec.searches = count;
            rec.sent_s = seconds_since(t0), rec.job_bytes = archive.size();
            in_flight_records.emplace(job.id, rec);
        }
        ++in_flight[w];
        ++total_in_flight;
    };

    for (;;) {
        const auto busy_from = Clock::now();
        // Once stopped, send nothing more, cut the jobs out short (a chunk may hold many
        // instances' work) and collect what they return.
        if (stopped_by == StopReason::None) {
            if (interrupted()) {
                stopped_by = StopReason::Interrupted;
                if (control.on_checkpoint) control.on_checkpoint(base, states());  // in case the drain is cut short
            } else if (seconds_since(t0) >= control.limits.max_time_s) {
                stopped_by = StopReason::MaxTime;
            } else if (boxes_done >= control.limits.max_boxes) {
                stopped_by = StopReason::MaxBoxes;
            }
            for (int w = 1; w <= workers && stopped_by != StopReason::None; ++w) {
                comm.send(w, kAbort);
                ++me.messages_sent;
            }
        }
        // Feed every worker up to its quota, taking boxes depth first.
        for (int w = 1; w <= workers && stopped_by == StopReason::None; ++w) {
            while (in_flight[w] < master.jobs_in_flight) {
                begin_fresh(enough);
                if (list.empty() && chunks && next_new < n) {
                    send_chunk(w);
                    continue;
                }
                if (list.empty()) break;
                // A short list starves the workers: then send short jobs, whose residual boxes
                // come back soon and refill it (chunks, while there are any, feed them instead).
                const bool short_list = list.size() < slots && !(chunks && next_new < n);
                const std::uint64_t budget = short_list ? std::max<std::uint64_t>(1, master.bisections_per_job / 10)
                                                        : master.bisections_per_job;
                const Item item = list.back();
                list.pop_back();
                if (slot(item.instance).found.covers(item.box)) {
                    --slot(item.instance).open;
                    hand_over();
                    continue;
                }
                const Job job{next_id++, item.instance, item.box, budget, 0, 0};
                mpi::packed_oarchive archive(comm);
                archive << job;
                comm.send(w, kJob, archive);
                ++me.messages_sent;
                me.bytes_sent += archive.size();
                in_flight_items.emplace(job.id, item);
                if (master.trace) {
                    JobRecord rec;
                    rec.id = job.id, rec.worker = w, rec.instance = job.instance, rec.budget = budget;
                    rec.sent_s = seconds_since(t0), rec.job_bytes = archive.size();
                    in_flight_records.emplace(job.id, rec);
                }
                ++in_flight[w];
                ++total_in_flight;
            }
        }
        me.busy_s += seconds_since(busy_from);
        if (total_in_flight == 0) break;  // list empty (or stopped) and nothing out

        const auto idle_from = Clock::now();
        // A signal or the time limit is acted on at once, not at the next result.
        const bool watch = stopped_by == StopReason::None;
        const std::optional<mpi::status> st = waiter.wait(
            comm, mpi::any_source, [&] { return watch && (interrupted() || seconds_since(t0) >= control.limits.max_time_s); });
        me.idle_s += seconds_since(idle_from);
        if (!st) continue;  // interrupted while waiting: handled at the top
        const auto handle_from = Clock::now();
        Result r;
        comm.recv(st->source(), kResult, r);
        in_flight_items.erase(r.id);
        --in_flight[st->source()];
        --total_in_flight;
        ++me.jobs;
        std::size_t residual = 0, found = 0;
        std::uint64_t boxes = 0, bisections = 0;
        // The last system's boxes first, so the first one's are on top.
        for (std::size_t i = r.parts.size(); i-- > 0;) {
            Part& part = r.parts[i];
            const std::uint32_t k = r.instance + static_cast<std::uint32_t>(i);
            Slot& of = slot(k);
            if (of.chunked) of.chunked = false, --chunked_out;
            of.stats += part.stats;
            boxes += part.stats.boxes, bisections += part.stats.bisections;
            of.found.add(part.solutions);
            for (const auto& b : part.residual) list.push_back({k, b});
            of.open += static_cast<std::uint32_t>(part.residual.size());
            --of.open;
            of.report = std::move(part.report);
            residual += part.residual.size(), found += part.solutions.size();
        }
        boxes_done += boxes;
        hand_over();  // its time (the caller's report of an instance) counts as the master's
        const double handled = seconds_since(handle_from);
        handling_s += handled;
        me.busy_s += handled;
        if (master.trace) {
            JobRecord rec = in_flight_records.at(r.id);
            in_flight_records.erase(r.id);
            rec.received_s = seconds_since(t0) - handled;
            rec.busy_s = r.busy_s, rec.boxes = boxes, rec.bisections = bisections;
            rec.residual_boxes = residual, rec.solutions = found, rec.handle_s = handled;
            mpi::packed_oarchive size_of_result(comm);  // re-packed only when tracing
            size_of_result << r;
            rec.result_bytes = size_of_result.size();
            out.trace.push_back(rec);
        }

        if (control.on_progress && seconds_since(t0) >= next_report) {
            next_report = seconds_since(t0) + control.progress_interval_s;
            const std::size_t not_begun = fresh.size() + (n - next_new);
            solve::Progress p{boxes_before + boxes_done, list.size() + not_begun + chunked_out, solutions_so_far(), seconds_since(t0)};
            p.busy_workers = 0;
            for (int w = 1; w <= workers; ++w) p.busy_workers += in_flight[w] > 0;
            double left = 0.0;  // the list and the jobs out, each instance's domain counting 1
            domains.clear();  // only those of boxes out now are kept
            for (const Item& i : list) left += solve::volume_share(domain_of(i.instance), i.box);
            for (const auto& [id, i] : in_flight_items) left += solve::volume_share(domain_of(i.instance), i.box);
            p.volume_left = (left + static_cast<double>(not_begun + chunked_out)) / static_cast<double>(n);
            control.on_progress(p);
        }
        if (control.on_checkpoint && stopped_by == StopReason::None && seconds_since(t0) >= next_checkpoint) {
            control.on_checkpoint(base, states());
            next_checkpoint = seconds_since(t0) + control.checkpoint_interval_s;
        }
    }

    for (int w = 1; w <= workers; ++w) {
        comm.send(w, kStop);
        ++me.messages_sent;
    }
    for (int k = 0; k < workers; ++k) {
        const mpi::status st = waiter.wait(comm, mpi::any_source);
        RankStats s;
        comm.recv(st.source(), kStats, s);
        out.ranks[st.source()] = s;
    }
    me.cpu_s = process_cpu_seconds() - cpu_at_start;
    me.max_rss_kb = peak_rss_kb();  // the caller updates it after the report
    solve::BatchResult& batch = out.batch;
    batch.stopped_by = list.empty() && all_begun() ? StopReason::None : stopped_by;  // what was out may have finished it
    batch.solve_s = seconds_since(t0);
    batch.first = base, batch.size = n;
    for (solve::DriveState& s : states()) {
        solve::DriveResult r;
        r.solutions = std::move(s.solutions);
        r.pending = std::move(s.boxes);
        r.fresh = s.fresh;
        r.stats = s.stats;
        r.stopped_by = r.pending_count() == 0 ? StopReason::None : batch.stopped_by;
        r.solve_s = batch.solve_s;
        batch.instances.push_back(std::move(r));
    }
    out.master_s_per_job = me.jobs ? handling_s / static_cast<double>(me.jobs) : 0.0;
    return out;
}

}  // namespace cdpr::parallel
