#pragma once
// From a loaded config to what a run reports, after its search: each instance's solutions lifted
// to R1 and mapped to the input frame, the counts, the summary and the files of the output
// folder. The command line and the Python module both go through here, so their results agree
// to the bit.
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "cdpr/io/branches_csv.hpp"
#include "cdpr/io/config.hpp"
#include "cdpr/io/problem_cache.hpp"
#include "cdpr/io/summary_json.hpp"
#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/model/one_taut_families.hpp"
#include "cdpr/solve/drive_control.hpp"

namespace cdpr::io {

// Polled during the report phase of a complete search: the instance being lifted, its lift's
// boxes so far and the lift's boxes so far of all instances; returns why to stop
// (StopReason::None: go on).
using ReportStop =
    std::function<solve::StopReason(std::size_t instance, std::uint64_t instance_boxes, std::uint64_t lift_boxes)>;

struct RunReport {
    std::vector<std::vector<model::ReportedSolution>> solutions;  // per instance, sorted by point
    // Filled here: status, stopped_in, stopped_by (a limit's name; a signal is the caller's to
    // name), counts, stats, solve_s, instances (batches), domains, config, formulation,
    // pending_boxes. The caller adds the rest (timings, checkpoint, ranks) before writing it.
    RunSummary summary;
    bool report_stopped = false;  // `stop` stopped the report phase (the search was complete)
    // search.slack_cables: per instance, the one-cable families (model/one_taut_families.hpp).
    std::vector<std::vector<model::OneTautFamily>> families;
    // cables.batch.path: how the solutions continue from instance to instance (branches.csv).
    std::vector<BranchRow> branches;
};

// `result` must hold every instance (first 0: nothing handed over); those not begun are added.
// After a complete search the lift and the report obey `stop` (may be empty: never stops); when
// it stops, the instances not fully reported get its reason and no solutions. After a stopped
// search the solutions found so far are reported in full (their lift is not stoppable).
RunReport report_run(const Config& config, const ProblemCache& problems, solve::BatchResult& result,
                     const ReportStop& stop);

// One instance's report, built a search at a time (one search per instance, or four with slack
// cables): report_search each search's solutions, add_search them, finish_instance after the last.
struct InstanceReport {
    std::vector<model::ReportedSolution> solutions;  // sorted by point once finished
    InstanceSummary summary;
    std::vector<model::OneTautFamily> families;      // search.slack_cables
};
// Search k's solutions lifted to R1 (R2, R3) and reported in the input frame; nullopt when
// `stop` (polled by the lift and between solutions; empty: never) stopped it.
std::optional<std::vector<model::ReportedSolution>> report_search(const Config& config, const ProblemCache& problems,
                                                                  std::size_t k, const std::vector<solve::Solution>& found,
                                                                  const model::LiftStop& stop);
// Adds search k's reported solutions, status and counters to its instance's report.
void add_search(const Config& config, std::size_t k, const solve::DriveResult& r,
                const std::vector<model::ReportedSolution>& reported, InstanceReport& into);
// After the instance's last search: border duplicates merged, sorted, counted, one-cable families.
void finish_instance(const Config& config, std::size_t instance, InstanceReport& into);
// Fills summary's status, stopped_in, stopped_by (a limit's name), solve_s, domains, config,
// formulation and pending_boxes (report_run does; a streamed batch's caller too).
void describe_run(const Config& config, const ProblemCache& problems, const solve::BatchResult& result, bool report_stopped,
                  RunSummary& summary);
// Adds an instance's counts to the run's.
void add_to_totals(const InstanceSummary& instance, RunSummary& summary);

// Writes the output folder's files but summary.json through `write` (name, body), in writing
// order: solutions.csv, instances.csv (batches), branches.csv (paths), families.csv (slack
// cables), pending.csv (stopped runs). The command line writes them straight into the folder, so
// a large batch's files are never held as text.
using FileWriter = std::function<void(const std::string& name, const std::function<void(std::ostream&)>& body)>;
void write_output_files(const Config& config, const ProblemCache& problems, const RunReport& report,
                        const solve::BatchResult& result, const FileWriter& write);
// pending.csv alone (nothing when the search is complete).
void write_pending_file(const Config& config, const ProblemCache& problems, const solve::BatchResult& result,
                        const FileWriter& write);
// The same files as (name, content) (the Python module's).
std::vector<std::pair<std::string, std::string>> output_files(const Config& config, const ProblemCache& problems,
                                                              const RunReport& report, const solve::BatchResult& result);

// summary.json's content, provenance included.
std::string summary_text(const RunSummary& summary);

// complete | incomplete | interrupted
const char* status_name(solve::StopReason r);

}  // namespace cdpr::io
