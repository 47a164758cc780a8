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

    std::vector<solve::SolutionSet> found(n);
    std::vector<solve::SearchStats> stats(n);
    std::uint64_t boxes_before = 0, boxes_done = 0;
    std::vector<Item> list;  // a stack: back() is next; the first instance's first box on top
    std::deque<std::uint32_t> fresh;  // instances not begun, in order (front = next)
    std::vector<std::uint32_t> open(n, 0);  // per instance: its boxes on the list or out in jobs
    std::vector<bool> handed(n, false);     // given to control.on_finished
    std::size_t next_hand = std::min(control.handed_over, n);  // the next instance to hand over
    for (std::size_t k = 0; k < next_hand; ++k) handed[k] = true;
    for (std::size_t k = n; k-- > 0;) {
        found[k].add(starts[k].solutions);
        stats[k] = starts[k].stats;
        boxes_before += stats[k].boxes;
        if (starts[k].fresh) fresh.push_front(static_cast<std::uint32_t>(k));
        for (auto it = starts[k].boxes.rbegin(); it != starts[k].boxes.rend(); ++it)
            list.push_back({static_cast<std::uint32_t>(k), *it});
    }
    starts.clear();
    // Begins fresh instances while the list holds fewer than `boxes` boxes: their domains go
    // under the boxes of the instances begun before, the lowest index nearest the top, so the
    // instances are taken in order.
    auto begin_fresh = [&](std::size_t boxes) {
        if (list.size() >= boxes || fresh.empty()) return;
        std::vector<Item> begun;  // in index order
        for (; list.size() + begun.size() < boxes && !fresh.empty(); fresh.pop_front()) {
            begun.push_back({fresh.front(), systems.domain(fresh.front())});
            ++open[fresh.front()];
        }
        list.insert(list.begin(), begun.rbegin(), begun.rend());
    };
    std::map<std::uint64_t, Item> in_flight_items;        // job id -> its box, for checkpoints
    std::map<std::uint64_t, JobRecord> in_flight_records;  // job id -> its trace so far
    auto states = [&] {
        std::vector<solve::DriveState> s(n);
        for (std::size_t k = 0; k < n; ++k) s[k].solutions = found[k].sorted(), s[k].stats = stats[k];
        for (const std::uint32_t k : fresh) s[k].fresh = true;
        for (const auto& [id, item] : in_flight_items) s[item.instance].boxes.push_back(item.box);
        for (auto it = list.rbegin(); it != list.rend(); ++it) s[it->instance].boxes.push_back(it->box);
        return s;
    };
    auto interrupted = [&] { return control.interrupted && control.interrupted(); };
    std::size_t solutions_handed = 0;  // by the instances handed over (their sets are emptied)
    // Hands over, in order, the instances whose search is finished (none of their boxes left).
    auto hand_over = [&] {
        if (!control.on_finished) return;
        for (; next_hand < n && open[next_hand] == 0 &&
               !std::binary_search(fresh.begin(), fresh.end(), static_cast<std::uint32_t>(next_hand));
             ++next_hand) {
            solve::DriveResult r;
            r.solutions = found[next_hand].sorted();
            r.stats = stats[next_hand];
            found[next_hand] = {};
            handed[next_hand] = true;
            solutions_handed += r.solutions.size();
            control.on_finished(next_hand, std::move(r));
        }
    };
    auto solutions_so_far = [&] {
        std::size_t s = solutions_handed;
        for (const auto& f : found) s += f.size();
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
        stats[item.instance] += r.stats;
        found[item.instance].add(r.solutions);
        for (const auto& b : r.residual) queue.push_back({item.instance, b});
    }
    list.assign(queue.rbegin(), queue.rend());
    searches.clear();
    std::fill(open.begin(), open.end(), 0);
    for (const Item& i : list) ++open[i.instance];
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

    for (;;) {
        const auto busy_from = Clock::now();
        // Once stopped, send nothing more and collect what is out.
        if (stopped_by == StopReason::None) {
            if (interrupted()) {
                stopped_by = StopReason::Interrupted;
                if (control.on_checkpoint) control.on_checkpoint(states());  // in case the drain is cut short
                for (int w = 1; w <= workers; ++w) {
                    comm.send(w, kAbort);
                    ++me.messages_sent;
                }
            } else if (seconds_since(t0) >= control.limits.max_time_s) {
                stopped_by = StopReason::MaxTime;
            } else if (boxes_done >= control.limits.max_boxes) {
                stopped_by = StopReason::MaxBoxes;
            }
        }
        // Feed every worker up to its quota, taking boxes depth first.
        for (int w = 1; w <= workers && stopped_by == StopReason::None; ++w) {
            while (in_flight[w] < master.jobs_in_flight) {
                begin_fresh(enough);
                if (list.empty()) break;
                // A short list starves the workers: then send short jobs, whose residual boxes
                // come back soon and refill it.
                const bool short_list = list.size() < static_cast<std::size_t>(workers * master.jobs_in_flight);
                const std::uint64_t budget = short_list ? std::max<std::uint64_t>(1, master.bisections_per_job / 10)
                                                        : master.bisections_per_job;
                const Item item = list.back();
                list.pop_back();
                if (found[item.instance].covers(item.box)) {
                    --open[item.instance];
                    hand_over();
                    continue;
                }
                const Job job{next_id++, item.instance, item.box, budget};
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
        const bool watch = stopped_by == StopReason::None && control.interrupted;
        const std::optional<mpi::status> st = waiter.wait(comm, mpi::any_source, [&] { return watch && interrupted(); });
        me.idle_s += seconds_since(idle_from);
        if (!st) continue;  // interrupted while waiting: handled at the top
        const auto handle_from = Clock::now();
        Result r;
        comm.recv(st->source(), kResult, r);
        in_flight_items.erase(r.id);
        --in_flight[st->source()];
        --total_in_flight;
        ++me.jobs;
        stats[r.instance] += r.stats;
        boxes_done += r.stats.boxes;
        found[r.instance].add(r.solutions);
        for (const auto& b : r.residual) list.push_back({r.instance, b});
        open[r.instance] += static_cast<std::uint32_t>(r.residual.size());
        --open[r.instance];
        hand_over();  // its time (the caller's report of an instance) counts as the master's
        const double handled = seconds_since(handle_from);
        handling_s += handled;
        me.busy_s += handled;
        if (master.trace) {
            JobRecord rec = in_flight_records.at(r.id);
            in_flight_records.erase(r.id);
            rec.received_s = seconds_since(t0) - handled;
            rec.busy_s = r.busy_s, rec.boxes = r.stats.boxes, rec.bisections = r.stats.bisections;
            rec.residual_boxes = r.residual.size(), rec.solutions = r.solutions.size(), rec.handle_s = handled;
            mpi::packed_oarchive size_of_result(comm);  // re-packed only when tracing
            size_of_result << r;
            rec.result_bytes = size_of_result.size();
            out.trace.push_back(rec);
        }

        if (control.on_progress && seconds_since(t0) >= next_report) {
            next_report = seconds_since(t0) + control.progress_interval_s;
            solve::Progress p{boxes_before + boxes_done, list.size() + fresh.size(), solutions_so_far(), seconds_since(t0)};
            p.busy_workers = 0;
            for (int w = 1; w <= workers; ++w) p.busy_workers += in_flight[w] > 0;
            double left = 0.0;  // the list and the jobs out, each instance's domain counting 1
            domains.clear();  // only those of boxes out now are kept
            for (const Item& i : list) left += solve::volume_share(domain_of(i.instance), i.box);
            for (const auto& [id, i] : in_flight_items) left += solve::volume_share(domain_of(i.instance), i.box);
            p.volume_left = (left + static_cast<double>(fresh.size())) / static_cast<double>(n);
            control.on_progress(p);
        }
        if (control.on_checkpoint && stopped_by == StopReason::None && seconds_since(t0) >= next_checkpoint) {
            control.on_checkpoint(states());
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
    batch.stopped_by = list.empty() && fresh.empty() ? StopReason::None : stopped_by;  // what was out may have finished it
    batch.solve_s = seconds_since(t0);
    const std::vector<solve::DriveState> final_states = states();
    for (std::size_t k = 0; k < n; ++k) {
        solve::DriveResult r;
        r.solutions = final_states[k].solutions;
        r.pending = final_states[k].boxes;
        r.fresh = final_states[k].fresh;
        r.stats = stats[k];
        r.stopped_by = r.pending_count() == 0 ? StopReason::None : batch.stopped_by;
        r.solve_s = batch.solve_s;
        r.handed_over = handed[k];
        batch.instances.push_back(std::move(r));
    }
    out.master_s_per_job = me.jobs ? handling_s / static_cast<double>(me.jobs) : 0.0;
    return out;
}

}  // namespace cdpr::parallel
