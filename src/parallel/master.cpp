#include "cdpr/parallel/master.hpp"

#include <boost/mpi/packed_oarchive.hpp>
#include <chrono>

#include "cdpr/parallel/message_wait.hpp"
#include "cdpr/parallel/protocol.hpp"

namespace cdpr::parallel {

namespace mpi = boost::mpi;
using Clock = std::chrono::steady_clock;

namespace {
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

ParallelResult run_master(const mpi::communicator& comm, const solve::System& system,
                          const solve::SearchOptions& options, const MasterOptions& master,
                          std::vector<interval::Box> boxes, const solve::Limits& limits,
                          const std::function<void(const solve::Progress&)>& on_progress,
                          double progress_interval_s) {
    const auto start = Clock::now();
    const double cpu_at_start = process_cpu_seconds();
    const int workers = comm.size() - 1;
    ParallelResult out;
    out.ranks.resize(comm.size());
    for (int r = 0; r < comm.size(); ++r) out.ranks[r].rank = r;
    RankStats& me = out.ranks[0];
    solve::SolutionSet found;
    std::reverse(boxes.begin(), boxes.end());  // a stack: back() is next

    // Split the domain until every worker can be fed (with the same Search the workers run).
    solve::Search search(system, options);
    const std::size_t wanted = static_cast<std::size_t>(workers) * master.boxes_per_worker;
    while (!boxes.empty() && boxes.size() < wanted) {
        const interval::Box box = boxes.back();
        boxes.pop_back();
        solve::SearchResult r = search.run(box, wanted);
        me.boxes += r.stats.boxes;
        out.drive.stats += r.stats;
        found.add(r.solutions);
        for (const auto& b : r.residual) boxes.push_back(b);
    }

    std::vector<int> in_flight(comm.size(), 0);
    int total_in_flight = 0;
    std::uint64_t next_id = 0;
    bool stopping = false;  // a limit was reached: send nothing more, collect what is out
    double next_report = progress_interval_s;
    double handling_s = 0.0;
    const BackoffWait waiter;

    for (;;) {
        const auto busy_from = Clock::now();
        if (!stopping && (seconds_since(start) >= limits.max_time_s || out.drive.stats.boxes >= limits.max_boxes))
            stopping = true;
        // Feed every worker up to its quota, taking boxes depth first.
        for (int w = 1; w <= workers && !stopping; ++w) {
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
                ++in_flight[w];
                ++total_in_flight;
            }
        }
        me.busy_s += seconds_since(busy_from);
        if (total_in_flight == 0) break;  // list empty (or stopping) and nothing out

        const auto idle_from = Clock::now();
        const mpi::status st = waiter.wait(comm, mpi::any_source);
        me.idle_s += seconds_since(idle_from);
        const auto handle_from = Clock::now();
        Result r;
        comm.recv(st.source(), kResult, r);
        --in_flight[st.source()];
        --total_in_flight;
        ++me.jobs;
        out.drive.stats += r.stats;
        found.add(r.solutions);
        for (auto it = r.residual.begin(); it != r.residual.end(); ++it) boxes.push_back(*it);
        const double handled = seconds_since(handle_from);
        handling_s += handled;
        me.busy_s += handled;

        if (on_progress && seconds_since(start) >= next_report) {
            next_report = seconds_since(start) + progress_interval_s;
            solve::Progress p{out.drive.stats.boxes, boxes.size(), found.size(), seconds_since(start)};
            p.busy_workers = 0;
            for (int w = 1; w <= workers; ++w) p.busy_workers += in_flight[w] > 0;
            on_progress(p);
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
    out.drive.complete = boxes.empty();
    out.drive.pending = std::move(boxes);
    out.drive.solutions = found.sorted();
    out.drive.solve_s = seconds_since(start);
    out.master_s_per_job = me.jobs ? handling_s / static_cast<double>(me.jobs) : 0.0;
    return out;
}

}  // namespace cdpr::parallel
