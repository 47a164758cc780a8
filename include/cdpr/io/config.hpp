#pragma once
// The YAML configuration of one run (docs/user-guide.md "Configuration"), loaded with full validation.
// Every error is a ConfigError whose message is one line: `<file>:<line>: <key path>: <what>`
// (`<key path>: <what>` for a config given as text).
#include <filesystem>
#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/parallel/master_options.hpp"
#include "cdpr/solve/search_options.hpp"
#include "cdpr/solve/drive_control.hpp"

namespace cdpr::io {

class ConfigError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Section `checkpoint`: how often the master saves its state, and where.
struct CheckpointOptions {
    double interval_s = 60.0;
    std::optional<std::filesystem::path> file;  // default: the output folder's path + ".checkpoint"
};

struct Config {
    std::string name;                 // the file's stem: results go to results/<name>/
    std::filesystem::path path;       // as given
    model::ProblemSpec spec;          // spec.formulation: solver.formulation; lengths: the first of `lengths`
    // What chose spec.formulation: "solver.formulation", "--formulation" (set by the command
    // line) or "default".
    std::string formulation_chosen_by = "solver.formulation";
    // The cable lengths of each instance: one (cables.lengths) or a batch (cables.batch).
    std::vector<std::array<double, 3>> lengths;
    bool batch = false;
    // cables.batch.path or path_csv: the instances are points of a path, in order; how each
    // equilibrium continues from one to the next is proved (model/path_links.hpp).
    bool trajectory = false;
    solve::SearchOptions options;
    solve::Limits limits;
    parallel::MasterOptions parallel;  // used when run with more than one MPI rank
    CheckpointOptions checkpoint;
    nlohmann::ordered_json as_read;   // the file's content, scalars typed (summary.json "config")
    std::map<std::string, int> lines; // key path ("search.domain.x1") -> line in the file (1-based)

    // `<file>:<line>: <message>` when the message starts with a key path of this file
    // (`search.domain.x1: ...`), else `<file>: <message>`: locates errors found after loading,
    // e.g. by model::DgpProblem.
    std::string locate(const std::string& message) const;
    // search.slack_cables: every instance is also solved with each cable slack in turn.
    bool slack_cables = false;
    // The problem of instance k (the spec with its cable lengths).
    model::ProblemSpec instance(std::size_t k) const;
    // The problems searched: per instance, all three cables taut, then (slack_cables) cable 1,
    // 2, 3 slack (ProblemSpec::slack_cable); problem p belongs to instance p / problems_per_instance().
    std::size_t problems_per_instance() const { return slack_cables ? 4 : 1; }
    std::size_t problem_count() const { return lengths.size() * problems_per_instance(); }
    model::ProblemSpec sub_problem(std::size_t p) const;
};

// A value given on the command line for a key of the file (`--set solver.epsilon=1e-6`): the
// key path, dot-separated, and the value as YAML text (a number, a word, a flow list or map).
struct Override {
    std::string key, value;
};

// Throws ConfigError (missing or unreadable file, YAML syntax, unknown keys, wrong types or
// values, degenerate geometry). `overrides` replace or add keys of the file before it is
// validated, in order, exactly as if they were written there; an error in one names it
// (`--set KEY=VALUE: ...`). They are part of the config as read (summary.json "config").
Config load_config(const std::filesystem::path& file, const std::vector<Override>& overrides = {});

// The same from a YAML (or JSON) document given as text, with no file: messages start with the key
// path (`solver.epsilon: ...`), and `name` is the config's name (results/<name>/); path is empty.
// The Python module's configs come this way.
Config load_config_text(const std::string& text, const std::string& name);

// What defines the problem and the search, as read (keys sorted): the config without the keys
// that change only how or how long it runs (parallel, checkpoint, solver.max_time,
// solver.max_boxes). A checkpoint resumes only under a config of the same identity.
nlohmann::json problem_identity(const Config& config);
// The first key path where two identities differ ("cables.lengths.0"), empty when equal.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace cdpr::io
