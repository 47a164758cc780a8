#pragma once
// summary.json (schema 2: counts.boundary and counts.verified, csv_schema): what was run, how it ended and how long it took. Top-level keys:
// schema, csv_schema (of solutions.csv), status, counts, stats, time, memory, domain, checkpoint, config, provenance, pending (only
// when a limit or a signal stopped the run), parallel (only when more than one rank ran) and
// instances (batch runs: count, file, and one entry per instance up to kListedInstances; counts,
// stats and pending are the totals) and
// path (path batches: the branches' totals).
#include <array>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cdpr/interval/box.hpp"
#include "cdpr/parallel/master_options.hpp"
#include "cdpr/parallel/rank_stats.hpp"
#include "cdpr/solve/search_stats.hpp"

namespace cdpr::io {

inline constexpr int kSummarySchema = 2;

// A batch of at most this many instances has them listed in summary.json.
inline constexpr std::size_t kListedInstances = 10000;

// One instance of a batch run (summary.json "instances", instances.csv).
struct InstanceSummary {
    std::array<double, 3> lengths{};
    std::string status;                      // complete | incomplete | interrupted
    std::size_t certified = 0, uncertain = 0;
    std::size_t boundary = 0;                // of those, how many straddle a requested bound
    std::size_t verified = 0;                // certified ones re-proved on the user's numbers
    std::uint64_t boxes = 0;
    std::size_t pending_boxes = 0;
    // Solutions per taut set: all three, then cable 1, 2, 3 slack (search.slack_cables).
    std::array<std::size_t, 4> by_taut{};
    std::size_t family_arcs = 0;             // rows of families.csv (one-cable families)
};

// A path batch's branches (branches.csv): links proved between consecutive instances, branches,
// their ends (appears and vanishes: proved to leave the searched set within a segment;
// unmatched: no link proved, counted per side) and stability changes along a link.
struct PathSummary {
    std::size_t segments = 0, links = 0, branches = 0;
    std::size_t links_staying = 0;  // links whose proof stays in the searched set (branches.csv `stays`)
    std::size_t appears = 0, vanishes = 0, unmatched = 0;
    std::size_t stability_changes = 0;
};

struct RunSummary {
    std::string status = "complete";         // complete | incomplete | interrupted
    std::size_t certified = 0, uncertain = 0;
    std::size_t boundary = 0;                // solutions whose enclosure straddles a requested bound
    std::size_t verified = 0;                // certified solutions re-proved on the user's numbers
    bool slack_cables = false;               // search.slack_cables: counts.taut is written
    std::array<std::size_t, 4> by_taut{};    // solutions per taut set: 123, 23, 13, 12
    std::size_t family_arcs = 0;             // one-cable family arcs (families.csv rows)
    solve::SearchStats stats;
    double total_s = 0.0, solve_s = 0.0;
    std::vector<std::string> names;          // of the unknowns, in box order
    interval::Box searched_canonical;        // the box searched (canonical frame)
    interval::Box requested;                 // the box asked for (input frame)
    nlohmann::ordered_json config;                   // the config as read
    std::string formulation, formulation_chosen_by;  // the one solved, and what chose it (io::Config)
    std::size_t pending_boxes = 0;           // boxes left by a limit (written to pending.csv)
    std::string stopped_by;                  // max_time | max_boxes | SIGUSR1 | SIGINT | SIGTERM
    std::string stopped_in = "search";       // search | report (lift to R1, final check, stability)
    std::string checkpoint;                  // the checkpoint file written
    std::size_t checkpoint_writes = 0, checkpoint_bytes = 0;  // how many, the last one's size
    double checkpoint_s = 0.0;               // time spent writing them
    std::string resumed_from;                // the checkpoint this run went on from (empty: none)
    // Distributed runs (more than one rank): one entry per rank, and the master's figures.
    std::vector<parallel::RankStats> ranks;
    parallel::MasterOptions parallel;
    double master_s_per_job = 0.0;
    std::uint64_t max_rss_kb = 0;            // this process's peak resident size at the end (0: not measured)
    // Batch runs: the instances' summaries, all of them (`instance_count`) up to
    // kListedInstances; beyond, the first few only (instances.csv has them all) and summary.json
    // gives the count without the list.
    std::vector<InstanceSummary> instances;
    std::size_t instance_count = 0;
    bool trajectory = false;                 // cables.batch.path: `path` is written
    PathSummary path;
};

// The taut sets in the order of by_taut: all three taut, then cable 1, 2, 3 slack.
inline constexpr std::array<const char*, 4> kTautSets = {"123", "23", "13", "12"};

// instances.csv: instance, rho1, rho2, rho3, status, solutions, certified, uncertain, boxes,
// pending_boxes; with slack cables also taut123, taut23, taut13, taut12 (solutions per taut set).
void write_instances_csv(std::ostream& out, const std::vector<InstanceSummary>& instances, bool slack_cables = false);
// The same file a piece at a time: the header line, then instance k's row.
void write_instances_header(std::ostream& out, bool slack_cables);
void write_instance_row(std::ostream& out, std::size_t k, const InstanceSummary& i, bool slack_cables);

// `provenance` is the object to store under "provenance" (see provenance.hpp).
nlohmann::ordered_json summary_json(const RunSummary& run, const nlohmann::ordered_json& provenance);

}  // namespace cdpr::io
