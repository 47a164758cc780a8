#pragma once
// The master/worker protocol (paper Sec. 4.5), Boost.MPI point-to-point messages with
// Boost.Serialization payloads. Rank 0 is the master and owns the box list; ranks 1..K-1 are
// workers.
//
//   tag        direction        payload   meaning
//   kJob       master -> worker Job       search this box of system `instance` (of a batch; 0
//                                         for a single problem) for at most `budget` bisections
//   kResult    worker -> master Result    what is left of a job: residual boxes, solutions, stats
//   kStop      master -> worker (none)    no more work: leave the worker loop
//   kStats     worker -> master RankStats the worker's totals, its last message
//   kAbort     master -> worker (none)    the run is interrupted: cut the running job and any
//                                         queued one short (a job's residual boxes are exact,
//                                         so stopping early loses nothing)
//
// The master keeps up to two jobs in flight per worker (one running, one queued) so a worker
// never waits a round trip for its next box. Every job is answered by exactly one result; the
// master sends kStop only when no job is in flight and then receives one kStats from each
// worker, so no message is pending when the ranks finalize. A worker reads every kAbort before
// the kStop that follows it (messages from one sender arrive in order).
#include <cstdint>
#include <vector>

#include <boost/serialization/vector.hpp>

#include "cdpr/interval/box.hpp"
#include "cdpr/solve/search_stats.hpp"
#include "cdpr/solve/solution.hpp"

namespace cdpr::parallel {

enum Tag : int { kJob = 1, kResult = 2, kStop = 3, kStats = 4, kAbort = 5 };

struct Job {
    std::uint64_t id = 0;
    std::uint32_t instance = 0;
    interval::Box box;
    std::uint64_t budget = 0;  // bisections

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar & id & instance & box & budget;
    }
};

struct Result {
    std::uint64_t id = 0;
    std::uint32_t instance = 0;
    std::vector<interval::Box> residual;
    std::vector<solve::Solution> solutions;
    solve::SearchStats stats;
    double busy_s = 0.0;  // the worker's time in Search::run for this job

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar & id & instance & residual & solutions & stats & busy_s;
    }
};

}  // namespace cdpr::parallel
