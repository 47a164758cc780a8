#pragma once
// A batch's output written as its instances finish (cables.batch without a path): each instance
// the driver hands over (DriveControl::on_finished, in index order) is reported at once (lifted
// to R1, mapped to the input frame, counted) and its rows appended to solutions.csv,
// instances.csv (and families.csv with slack cables) in the output folder's temporary folder;
// then only its counts are kept. A batch of any size so holds the instances being searched, not
// every instance's solutions. (A path's rows need both neighbours: paths are reported at the end.)
//
// Checkpoints and --resume: state() (saved in each checkpoint as Checkpoint::output) names the
// folder written into, the instances written and each file's length and FNV-1a hash then; the
// checkpoint's searches begin after the instances written (first()). A resumed run (into the
// same --out or another) takes those rows from that folder (a run killed by kill -9 leaves it:
// DIR.tmp-XXXXXX beside its DIR) or, when it is gone, from its DIR (a stopped run moved its files
// there), refuses them when their first bytes differ from the lengths and hashes recorded, copies
// them into its own folder cut at those lengths (dropping the rows a stopped run added for its
// unfinished instances) and removes the killed run's folder when it is beside its own DIR (whose
// lock it holds). So no written instance is searched again and no row is written twice.
//
// The lift of a finished instance obeys the run's limits (`stop`): stopped, that instance and the
// later ones stay unwritten and held (the checkpoint saves them as finished searches), and the
// run ends incomplete like a stopped report phase.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "cdpr/io/config.hpp"
#include "cdpr/io/instance_rows.hpp"
#include "cdpr/io/output_dir.hpp"
#include "cdpr/io/problem_cache.hpp"
#include "cdpr/io/run_report.hpp"
#include "cdpr/io/summary_json.hpp"
#include "cdpr/solve/drive_control.hpp"

namespace cdpr::io {

// What a stream has written (its checkpoint record).
struct StreamState {
    struct File {
        std::string name;
        std::uint64_t bytes = 0, hash = 0;  // length and FNV-1a 64 of its content
    };
    std::string dir;             // the output folder (the files go there when the run ends)
    std::string folder;          // the folder written into (DIR.tmp-XXXXXX)
    std::uint64_t instances = 0; // written, from instance 0
    std::vector<File> files;
    RunSummary totals;           // of the instances written: counts, stats, the first instances' summaries
};

std::string stream_state_text(const StreamState& s);
// Throws ConfigError when `text` is not a stream state.
StreamState stream_state_from_text(const std::string& text);

class BatchStream {
public:
    // Polled by the lifts: the lift boxes of this run so far; returns why to stop (None: go on).
    using Stop = std::function<solve::StopReason(std::uint64_t lift_boxes)>;

    // A new stream (resumed empty) writes the files' header lines; a resumed one takes the rows
    // written before (see above). Throws ConfigError when they cannot be found or changed.
    BatchStream(const Config& config, const ProblemCache& problems, OutputDir& out, const std::string& resumed, Stop stop);
    ~BatchStream();
    BatchStream(const BatchStream&) = delete;
    BatchStream& operator=(const BatchStream&) = delete;

    // Searches written by earlier runs (DriveControl::handed_over, Checkpoint::first).
    std::size_t first() const { return static_cast<std::size_t>(state_.instances) * per_; }
    // DriveControl::on_finished: search k, finished; an instance's last search may bring its
    // rows (DriveResult::report, instance_rows_text: made by an MPI worker).
    void add(std::size_t k, solve::DriveResult&& r);
    // For a checkpoint: the files flushed to disk, and what they hold (Checkpoint::output).
    std::string state();
    // After a checkpoint holding state() was written: the killed run's folder taken over can go
    // (it is no longer the only record), and ours must outlive a failure of this run.
    void checkpointed();
    // The checkpoint's searches, from first() on: those handed over but not written, then the
    // driver's (`all`, from the driver's first on).
    std::vector<solve::DriveState> unwritten(const std::vector<solve::DriveState>& all) const;
    // Why a lift stopped (None: none did).
    solve::StopReason stopped() const { return stopped_; }
    // After the search (`result` from the driver's first on): writes the instances not written (those of a stopped search with the
    // solutions found; after a stopped lift without), closes the files (registered with the
    // output folder) and puts the counts, stats and instances' summaries into `summary`. Call
    // state() no more.
    void finish(const solve::BatchResult& result, RunSummary& summary);

private:
    struct Appender {
        std::FILE* file = nullptr;
        StreamState::File* record = nullptr;
    };
    void open_files(bool fresh);
    void append(std::size_t file, const std::string& text);
    // Appends an instance's rows and adds its counts (and its searches' counters) to `totals`.
    void append_rows(const InstanceRows& rows, const std::vector<solve::DriveResult>& searches, RunSummary& totals,
                     std::uint64_t& written);

    const Config& config_;
    const ProblemCache& problems_;
    OutputDir& out_;
    Stop stop_;
    std::size_t per_ = 1;
    StreamState state_;
    std::vector<Appender> files_;
    std::vector<solve::DriveResult> held_;  // searches first() .. handed over, not written
    solve::StopReason stopped_ = solve::StopReason::None;
    std::uint64_t lift_boxes_ = 0;  // of the instances lifted before
    std::filesystem::path taken_over_;  // the killed run's folder, removed at the first checkpoint
};

}  // namespace cdpr::io
