#pragma once
// One finished instance of a streamed batch, reported: its rows of solutions.csv, instances.csv
// (and families.csv with slack cables) as text, its counts and its lift's boxes. Made where
// there is time (an MPI worker, or the stream itself) and appended by the stream in instance
// order; the text form carries it from a worker to the master.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cdpr/io/config.hpp"
#include "cdpr/io/problem_cache.hpp"
#include "cdpr/io/summary_json.hpp"
#include "cdpr/model/lift_to_r1.hpp"
#include "cdpr/solve/drive_control.hpp"

namespace cdpr::io {

struct InstanceRows {
    std::vector<std::string> files;  // in the stream's file order (instance_row_files)
    InstanceSummary summary;
    std::uint64_t lift_boxes = 0;    // summed over its searches (each the peak its lift polled)
};

// The stream's files, in writing order: solutions.csv, instances.csv, families.csv (slack cables).
std::vector<std::string> instance_row_files(const Config& config);

// Instance `instance` from its config.problems_per_instance() searches: lifted (each lift polls
// `lift`, may be empty: never stops) and reported; nullopt when `lift` stopped it. With
// `lift_solutions` false nothing is lifted: the rows of a stopped run (its solutions left out).
std::optional<InstanceRows> make_instance_rows(const Config& config, const ProblemCache& problems, std::size_t instance,
                                               const std::vector<solve::DriveResult>& searches,
                                               const model::LiftStop& lift, bool lift_solutions = true);

std::string instance_rows_text(const InstanceRows& rows);
// Exactly what instance_rows_text was given; throws ConfigError when `text` is not what it wrote.
InstanceRows instance_rows_from_text(const std::string& text);

}  // namespace cdpr::io
