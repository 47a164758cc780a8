#pragma once
// A checkpoint: the master's whole state (per instance of the batch: boxes still to search, the
// boxes of jobs in flight, solutions, counters) saved so that `cdpr-dgp solve CONFIG --resume FILE` can go on with any
// number of ranks and end with exactly the solutions of an uninterrupted run.
//
// File: the line "cdpr-dgp checkpoint 6\n" (the format's version), then a Boost.Serialization binary archive of the
// Checkpoint, then the FNV-1a 64-bit hash of the archive's bytes (8 bytes, little end first),
// so a damaged file is refused rather than half read. `problem` identifies the problem (the
// caller's choice; cdpr-dgp stores io::problem_identity): a checkpoint of another is refused. Written atomically:
// a temporary file in the same folder, flushed and fsync'ed, renamed over the old one, and the
// folder fsync'ed; a run killed at any moment leaves the previous checkpoint or the new one.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "cdpr/solve/drive_control.hpp"

namespace cdpr::parallel {

class CheckpointError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Checkpoint {
    std::string problem;      // identifies the problem it belongs to
    std::string config;       // the config file it was written for, as given (for messages)
    // One per search from `first` on: a streamed batch (io/batch_stream.hpp) has written the
    // instances before, and `output` (its state, text) says what it wrote. The searches not begun
    // at the end are saved as their count (read back as `not_begun`, not as states), so the
    // unreached part of a batch costs nothing.
    std::vector<solve::DriveState> states;
    std::uint64_t first = 0;
    std::string output{};
    std::uint64_t not_begun = 0;  // after `states`
};

// Returns the file's size. Throws CheckpointError when the file cannot be written (the old one
// is then left as it was).
std::size_t write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);
// Throws CheckpointError when the file is missing, unreadable, not a checkpoint or damaged.
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace cdpr::parallel
