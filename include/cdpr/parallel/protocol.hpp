#pragma once
// The master/worker protocol (paper Sec. 4.5), Boost.MPI point-to-point messages with
// Boost.Serialization payloads. Rank 0 is the master and owns the box list; ranks 1..K-1 are
// workers.
//
//   tag        direction        payload   meaning
//   kJob       master -> worker Job       search this box of system `instance` (of a batch; 0
//                                         for a single problem) for at most `budget` bisections;
//                                         or a chunk: `searches` systems from `instance` on, each
//                                         from its domain, the whole instances among them
//                                         reported by the worker (Part::report)
//   kResult    worker -> master Result    what is left of a job, per system: residual boxes,
//                                         solutions, stats (and a chunk's reports)
//   kStop      master -> worker (none)    no more work: leave the worker loop
//   kStats     worker -> master RankStats the worker's totals, its last message
//   kAbort     master -> worker (none)    the run is stopped (a signal or a limit): cut the
//                                         running job and any queued one short (a job's
//                                         residual boxes are exact, so stopping early loses
//                                         nothing; a chunk's systems not begun go back whole)
//
// The master keeps up to two jobs in flight per worker (one running, one queued) so a worker
// never waits a round trip for its next box. Every job is answered by exactly one result; the
// master sends kStop only when no job is in flight and then receives one kStats from each
// worker, so no message is pending when the ranks finalize. A worker reads every kAbort before
// the kStop that follows it (messages from one sender arrive in order).
#include <cstdint>
#include <string>
#include <vector>

#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include "cdpr/interval/box.hpp"
#include "cdpr/solve/search_stats.hpp"
#include "cdpr/solve/solution.hpp"

namespace cdpr::parallel {

enum Tag : int { kJob = 1, kResult = 2, kStop = 3, kStats = 4, kAbort = 5 };

struct Job {
    std::uint64_t id = 0;
    std::uint32_t instance = 0;
    interval::Box box;               // a box job's (empty in a chunk)
    std::uint64_t budget = 0;        // bisections (a chunk: per system)
    std::uint32_t searches = 0;      // 0: a box job; else a chunk of this many systems
    // The run's boxes left when a chunk is sent: past them the worker begins no more of its
    // systems (they go back whole) and stops its reports (left to the master).
    std::uint64_t boxes_left = 0;

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar & id & instance & box & budget & searches & boxes_left;
    }
};

// What a job left of one system.
struct Part {
    std::vector<interval::Box> residual;
    std::vector<solve::Solution> solutions;
    solve::SearchStats stats;
    std::string report;  // on an instance's last system, when the worker reported it (DriveResult::report)

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar & residual & solutions & stats & report;
    }
};

struct Result {
    std::uint64_t id = 0;
    std::uint32_t instance = 0;
    std::vector<Part> parts;  // systems instance, instance + 1, ... (a box job: one)
    double busy_s = 0.0;      // the worker's time on the job (its reports included)

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar & id & instance & parts & busy_s;
    }
};

}  // namespace cdpr::parallel
