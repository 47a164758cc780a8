#include "cdpr/parallel/master.hpp"

#include <boost/mpi/packed_oarchive.hpp>
#include <algorithm>
#include <chrono>
#include <map>

#include "cdpr/parallel/message_wait.hpp"
#include "cdpr/parallel/protocol.hpp"
#include "cdpr/solve/search.hpp"

namespace cdpr::parallel {

namespace mpi = boost::mpi;
using Clock = std::chrono::steady_clock;

namespace {
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

ParallelResult run_master(const mpi::communicator& comm, const solve::System& system,
                          const solve::SearchOptions& options, const MasterOptions& master,
                          solve::DriveState start, const solve::DriveControl& control) {
    using solve::StopReason;
    const auto t0 = Clock::now();
    const double cpu_at_start = process_cpu_seconds();
    const int workers = comm.size() - 1;
    ParallelResult out;
    out.ranks.resize(comm.size());
    for (int r = 0; r < comm.size(); ++r) out.ranks[r].rank = r;
    RankStats& me = out.ranks[0];
    solve::DriveResult& drive = out.drive;
    drive.stats = start.stats;
    const std::uint64_t boxes_before = start.stats.boxes;
    solve::SolutionSet found;
    found.add(start.solutions);
    std::vector<interval::Box> boxes = std::move(start.boxes);
    std::reverse(boxes.begin(), boxes.end());  // a stack: back() is next
    std::map<std::uint64_t, interval::Box> in_flight_boxes;  // job id -> box, for checkpoints
    std::map<std::uint64_t, JobRecord> in_flight_records;    // job id -> its trace so far
    auto state = [&] {
        solve::DriveState s{{}, found.sorted(), drive.stats};
        for (const auto& [id, box] : in_flight_boxes) s.boxes.push_back(box);
        s.boxes.insert(s.boxes.end(), boxes.rbegin(), boxes.rend());
        return s;
    };
    auto interrupted = [&] { return control.interrupted && control.interrupted(); };

    // Split the domain until every worker can be fed (with the same Search the workers run).
    solve::Search search(system, options);
    const std::size_t wanted = static_cast<std::size_t>(workers) * master.boxes_per_worker;
    while (!boxes.empty() && boxes.size() < wanted && !interrupted()) {
        const interval::Box box = boxes.back();
        boxes.pop_back();
        solve::SearchResult r = search.run(box, wanted);
        me.boxes += r.stats.boxes;
        drive.stats += r.stats;
        found.add(r.solutions);
        for (const auto& b : r.residual) boxes.push_back(b);
    }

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
        if (drive.stopped_by == StopReason::None) {
            if (interrupted()) {
                drive.stopped_by = StopReason::Interrupted;
                if (control.on_checkpoint) control.on_checkpoint(state());  // in case the drain is cut short
                for (int w = 1; w <= workers; ++w) {
                    comm.send(w, kAbort);
                    ++me.messages_sent;
                }
            } else if (seconds_since(t0) >= control.limits.max_time_s) {
                drive.stopped_by = StopReason::MaxTime;
            } else if (drive.stats.boxes - boxes_before >= control.limits.max_boxes) {
                drive.stopped_by = StopReason::MaxBoxes;
            }
        }
        // Feed every worker up to its quota, taking boxes depth first.
        for (int w = 1; w <= workers && drive.stopped_by == StopReason::None; ++w) {
            while (in_flight[w] < master.jobs_in_flight && !boxes.empty()) {
                // A short list starves the workers: then send short jobs, whose residual boxes
                // come back soon and refill it.
                const bool short_list = boxes.size() < static_cast<std::size_t>(workers * master.jobs_in_flight);
                const std::uint64_t budget = short_list ? std::max<std::uint64_t>(1, master.bisections_per_job / 10)
                                                        : master.bisections_per_job;
                Job job{next_id++, boxes.back(), budget};
                boxes.pop_back();
                if (found.covers(job.box)) continue;
                mpi::packed_oarchive archive(comm);
                archive << job;
                comm.send(w, kJob, archive);
                ++me.messages_sent;
                me.bytes_sent += archive.size();
                in_flight_boxes.emplace(job.id, job.box);
                if (master.trace) {
                    JobRecord rec;
                    rec.id = job.id, rec.worker = w, rec.budget = budget, rec.sent_s = seconds_since(t0);
                    rec.job_bytes = archive.size();
                    in_flight_records.emplace(job.id, rec);
                }
                ++in_flight[w];
                ++total_in_flight;
            }
        }
        me.busy_s += seconds_since(busy_from);
        if (total_in_flight == 0) break;  // list empty (or stopped) and nothing out

        const auto idle_from = Clock::now();
        const bool watch = drive.stopped_by == StopReason::None && control.interrupted;
        const std::optional<mpi::status> st = waiter.wait(comm, mpi::any_source, [&] { return watch && interrupted(); });
        me.idle_s += seconds_since(idle_from);
        if (!st) continue;  // interrupted while waiting: handled at the top
        const auto handle_from = Clock::now();
        Result r;
        comm.recv(st->source(), kResult, r);
        in_flight_boxes.erase(r.id);
        --in_flight[st->source()];
        --total_in_flight;
        ++me.jobs;
        drive.stats += r.stats;
        found.add(r.solutions);
        for (auto it = r.residual.begin(); it != r.residual.end(); ++it) boxes.push_back(*it);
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
            solve::Progress p{drive.stats.boxes, boxes.size(), found.size(), seconds_since(t0)};
            p.busy_workers = 0;
            for (int w = 1; w <= workers; ++w) p.busy_workers += in_flight[w] > 0;
            control.on_progress(p);
        }
        if (control.on_checkpoint && drive.stopped_by == StopReason::None && seconds_since(t0) >= next_checkpoint) {
            control.on_checkpoint(state());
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
    if (boxes.empty()) drive.stopped_by = StopReason::None;  // what was out finished the search
    drive.pending.assign(boxes.rbegin(), boxes.rend());
    drive.solutions = found.sorted();
    drive.solve_s = seconds_since(t0);
    out.master_s_per_job = me.jobs ? handling_s / static_cast<double>(me.jobs) : 0.0;
    return out;
}

}  // namespace cdpr::parallel
