#include "cdpr/parallel/worker.hpp"

#include <boost/mpi/packed_oarchive.hpp>
#include <algorithm>
#include <chrono>
#include <deque>
#include <memory>

#include "cdpr/parallel/message_wait.hpp"
#include "cdpr/parallel/protocol.hpp"
#include "cdpr/parallel/rank_stats.hpp"

namespace cdpr::parallel {

namespace mpi = boost::mpi;
using Clock = std::chrono::steady_clock;

namespace {

// Search::run(job.box, job.budget), done in chunks so that a pending kAbort cuts it short: the
// chunks' residual boxes form the same kind of depth-first stack (back = next).
solve::SearchResult run_job(const mpi::communicator& comm, solve::Search& search, const Job& job) {
    constexpr std::uint64_t kChunk = 256;
    solve::SearchResult out;
    solve::SolutionSet found;
    std::vector<interval::Box> stack{job.box};
    while (!stack.empty() && out.stats.bisections < job.budget && !comm.iprobe(0, kAbort)) {
        const interval::Box box = stack.back();
        stack.pop_back();
        if (found.covers(box)) continue;
        solve::SearchResult r = search.run(box, std::min(kChunk, job.budget - out.stats.bisections));
        out.stats += r.stats;
        found.add(r.solutions);
        for (auto& b : r.residual) stack.push_back(std::move(b));
    }
    out.residual = std::move(stack);
    out.solutions = found.sorted();
    return out;
}

// The Search of an instance, with the system it searches.
struct InstanceSearch {
    std::uint32_t instance = 0;
    std::shared_ptr<const solve::System> system;
    std::unique_ptr<solve::Search> search;
};

}  // namespace

void run_worker(const mpi::communicator& comm, const solve::SystemSource& systems,
                const solve::SearchOptions& options, const Reporter& reporter) {
    std::deque<InstanceSearch> searches;  // front = used last
    RankStats me;
    me.rank = comm.rank();
    const double cpu_at_start = process_cpu_seconds();
    const BackoffWait waiter;
    auto search_of = [&](std::uint32_t k) -> solve::Search& {
        auto it = std::find_if(searches.begin(), searches.end(), [&](const InstanceSearch& s) { return s.instance == k; });
        if (it == searches.end()) {
            if (searches.size() >= kKeptSearches) searches.pop_back();
            InstanceSearch made{k, systems.system(k), nullptr};
            made.search = std::make_unique<solve::Search>(*made.system, options);
            searches.push_front(std::move(made));
        } else if (it != searches.begin()) {
            std::rotate(searches.begin(), it, it + 1);
        }
        return *searches.front().search;
    };
    for (;;) {
        const auto idle_from = Clock::now();
        const mpi::status st = waiter.wait(comm, 0);
        me.idle_s += std::chrono::duration<double>(Clock::now() - idle_from).count();
        if (st.tag() == kStop) {
            comm.recv(0, kStop);
            break;
        }
        if (st.tag() == kAbort) {  // the jobs before it are answered already
            comm.recv(0, kAbort);
            continue;
        }
        Job job;
        comm.recv(0, kJob, job);
        const auto busy_from = Clock::now();
        Result result{job.id, job.instance, {}, 0.0};
        std::uint64_t boxes = 0;
        if (job.searches == 0) {
            solve::SearchResult r = run_job(comm, search_of(job.instance), job);
            boxes += r.stats.boxes;
            result.parts.push_back({std::move(r.residual), std::move(r.solutions), r.stats, {}});
        } else {
            const std::size_t per = std::max<std::size_t>(1, reporter.searches_per_instance);
            for (std::uint32_t i = 0; i < job.searches; ++i) {
                const std::uint32_t k = job.instance + i;
                // Stopped (the run's limits, a signal): the rest of the chunk goes back whole.
                if (boxes >= job.boxes_left || comm.iprobe(0, kAbort)) {
                    result.parts.push_back({{systems.domain(k)}, {}, {}, {}});
                    continue;
                }
                Job one{job.id, k, systems.domain(k), job.budget};
                solve::SearchResult r = run_job(comm, search_of(k), one);
                boxes += r.stats.boxes;
                result.parts.push_back({std::move(r.residual), std::move(r.solutions), r.stats, {}});
                if (!reporter.report || (k + 1) % per != 0 || i + 1 < per) continue;
                std::vector<solve::DriveResult> instance(per);  // its searches
                bool finished = true;
                for (std::size_t j = 0; j < per; ++j) {
                    const Part& p = result.parts[i + 1 - per + j];
                    finished = finished && p.residual.empty();
                    // As the master will hold them (SolutionSet::add of a sorted set is not
                    // always that set: a widened unique region may cover an uncertain box).
                    solve::SolutionSet held;
                    held.add(p.solutions);
                    instance[j].solutions = held.sorted(), instance[j].stats = p.stats;
                }
                if (!finished) continue;
                const Reporter::Stop stop = [&](std::uint64_t lift_boxes) {
                    return lift_boxes >= job.boxes_left || comm.iprobe(0, kAbort);
                };
                result.parts.back().report = reporter.report(k / per, instance, stop);
            }
        }
        result.busy_s = std::chrono::duration<double>(Clock::now() - busy_from).count();
        me.busy_s += result.busy_s;
        ++me.jobs;
        me.boxes += boxes;
        mpi::packed_oarchive archive(comm);
        archive << result;
        comm.send(0, kResult, archive);
        ++me.messages_sent;
        me.bytes_sent += archive.size();
    }
    me.cpu_s = process_cpu_seconds() - cpu_at_start;
    me.max_rss_kb = peak_rss_kb();
    mpi::packed_oarchive archive(comm);
    ++me.messages_sent;  // this last message included, bytes estimated from a first packing
    archive << me;
    me.bytes_sent += archive.size();
    mpi::packed_oarchive final_archive(comm);
    final_archive << me;
    comm.send(0, kStats, final_archive);
}

}  // namespace cdpr::parallel
