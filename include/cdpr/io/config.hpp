#pragma once
// The YAML configuration of one run (README "Configuration"), loaded with full validation.
// Every error is a ConfigError whose message is one line: `<file>:<line>: <key path>: <what>`.
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/parallel/master_options.hpp"
#include "cdpr/solve/search_options.hpp"
#include "cdpr/solve/serial_driver.hpp"

namespace cdpr::io {

class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Config {
    std::string name;                 // the file's stem: results go to results/<name>/
    std::filesystem::path path;       // as given
    model::ProblemSpec spec;  // spec.formulation: solver.formulation
    solve::SearchOptions options;
    solve::Limits limits;
    parallel::MasterOptions parallel;  // used when run with more than one MPI rank
    nlohmann::ordered_json as_read;   // the file's content, scalars typed (summary.json "config")
    std::map<std::string, int> lines; // key path ("search.domain.x1") -> line in the file (1-based)

    // `<file>:<line>: <message>` when the message starts with a key path of this file
    // (`search.domain.x1: ...`), else `<file>: <message>`: locates errors found after loading,
    // e.g. by model::DgpProblem.
    std::string locate(const std::string& message) const;
};

// Throws ConfigError (missing or unreadable file, YAML syntax, unknown keys, wrong types or
// values, degenerate geometry).
Config load_config(const std::filesystem::path& file);

}  // namespace cdpr::io
