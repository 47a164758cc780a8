#pragma once
// The command line of cdpr-dgp: parsing and the --help text.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cdpr/io/config.hpp"
#include "cdpr/model/formulation.hpp"

namespace cdpr::app {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class Command { Help, Version, Solve, Check };

struct CliArgs {
    Command command = Command::Help;
    std::string program = "cdpr-dgp";             // argv[0], for the resume command it prints
    std::filesystem::path config;
    std::optional<std::filesystem::path> out;  // solve: default results/<config name>/
    bool quiet = false;
    bool wide = false;                                // solve: the table with every column
    std::optional<std::uint64_t> bisections_per_job;  // overrides parallel.bisections_per_job
    std::optional<std::filesystem::path> resume;      // solve: go on from this checkpoint
    bool trace = false;                               // solve: write trace.csv (sets parallel.trace)
    std::optional<model::Formulation> formulation;    // overrides solver.formulation
    // --set KEY=VALUE and its short forms (--epsilon, --max-time, --max-boxes, --tension-max),
    // in the order given: config keys replaced before validation (io::load_config).
    std::vector<io::Override> overrides;
};

// Throws UsageError on a bad command line.
CliArgs parse_args(const std::vector<std::string>& args);

const char* help_text();

}  // namespace cdpr::app
