#include "cdpr/io/config.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cdpr/interval/fp_state.hpp"
#include "cdpr/io/shortest_number.hpp"
#include "yaml_field.hpp"
#include "yaml_to_json.hpp"

namespace cdpr::io {

namespace fs = std::filesystem;
using detail::YamlField;

namespace {

const std::vector<std::string> kTopKeys = {"robot", "cables", "search", "solver", "parallel", "checkpoint"};
const std::vector<std::string> kCheckpointKeys = {"interval", "file"};
const std::vector<std::string> kParallelKeys = {"bisections_per_job", "boxes_per_worker", "trace"};
const std::vector<std::string> kRobotKeys = {"base", "platform", "center_of_mass", "load"};
const std::vector<std::string> kCablesKeys = {"lengths", "batch"};
const std::vector<std::string> kBatchKeys = {"lengths", "grid", "path", "path_csv"};
const std::vector<std::string> kGridKeys = {"rho1", "rho2", "rho3"};
constexpr std::size_t kMaxInstances = 1000000;  // measured (docs/performance.md, Batch memory); ~0.4 kB each
const std::vector<std::string> kSearchKeys = {"tension_max", "domain", "slack_cables"};
const std::vector<std::string> kSolverKeys = {"formulation",    "epsilon",       "shaving_delta",
                                              "shaving",        "bisector",      "max_time",
                                              "max_boxes",      "hc4_equations", "shaving_equations",
                                              "redundant_equations", "hc4_ratio", "fixpoint_ratio",
                                              "newton_iterations", "r2_tension_equations", "tension_filter"};
const std::vector<std::string> kFormulations = {"R1", "R2", "R3"};
const std::vector<std::string> kBisectors = {"largest_first", "smear"};

std::string read_file(const fs::path& file) {
    const std::string name = file.string();
    std::error_code ec;
    const fs::file_status st = fs::status(file, ec);
    if (ec || !fs::exists(st)) throw ConfigError(name + ": cannot read the config file: no such file");
    if (fs::is_directory(st)) throw ConfigError(name + ": cannot read the config file: it is a directory");
    if (!fs::is_regular_file(st)) throw ConfigError(name + ": cannot read the config file: not a regular file");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw ConfigError(name + ": cannot read the config file: " + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw ConfigError(name + ": cannot read the config file: read error");
    return text.str();
}

YAML::Node parse(const std::string& text, const std::string& name) {
    std::vector<YAML::Node> docs;
    try {
        docs = YAML::LoadAll(text);
    } catch (const YAML::Exception& e) {
        const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
        throw ConfigError(detail::located_at(name, line) + "YAML syntax error: " + e.msg);
    }
    if (docs.empty() || (docs.size() == 1 && docs[0].IsNull()))
        throw ConfigError(detail::located_at(name, 1) + "top level: the file is empty; expected a map with keys " + detail::join(kTopKeys));
    if (docs.size() > 1)
        throw ConfigError(detail::located_at(name, 1) + "top level: the file holds " + std::to_string(docs.size()) +
                          " YAML documents; expected one");
    return docs[0];
}

model::Vec3 vec3(const YamlField& f) {
    const std::vector<double> v = f.numbers(3, "a point [x, y, z] of 3 numbers");
    return {v[0], v[1], v[2]};
}

std::array<model::Vec3, 3> points(const YamlField& f) {
    std::array<model::Vec3, 3> out;
    const std::vector<YamlField> items = f.items(3, "a list of 3 points [[x, y, z], [x, y, z], [x, y, z]]");
    for (int i = 0; i < 3; ++i) out[i] = vec3(items[i]);
    return out;
}

void read_robot(const YamlField& robot, model::Instance& in) {
    robot.expect_map(kRobotKeys);
    in.robot.base = points(robot.required("base"));
    in.robot.platform = points(robot.required("platform"));
    in.robot.center_of_mass = vec3(robot.required("center_of_mass"));
    in.robot.load = vec3(robot.required("load"));
}

std::array<double, 3> three_lengths(const YamlField& f) {
    const std::vector<YamlField> items = f.items(3, "a list of 3 cable lengths");
    return {items[0].positive_number(), items[1].positive_number(), items[2].positive_number()};
}

// A path's triples from a CSV file with the columns rho1, rho2, rho3 (others ignored), one row
// per point; `f` is the key that names it, for the messages.
std::vector<std::array<double, 3>> read_path_csv(const YamlField& f, const fs::path& file) {
    const std::string name = file.string();
    std::ifstream in(file);
    if (!in) f.fail("cannot read " + name + (fs::exists(file) ? "" : ": no such file"));
    std::string line;
    auto fields = [](const std::string& l) {
        std::vector<std::string> out(1);
        for (char c : l)
            if (c == ',') out.emplace_back();
            else if (c != '\r' && c != ' ' && c != '"') out.back() += c;
        return out;
    };
    if (!std::getline(in, line)) f.fail(name + " is empty: expected a header line with rho1,rho2,rho3");
    const std::vector<std::string> header = fields(line);
    std::array<std::size_t, 3> column{};
    for (int i = 0; i < 3; ++i) {
        const std::string want = "rho" + std::to_string(i + 1);
        const auto it = std::find(header.begin(), header.end(), want);
        if (it == header.end()) f.fail(name + ": the header has no column " + want);
        column[i] = static_cast<std::size_t>(it - header.begin());
    }
    std::vector<std::array<double, 3>> out;
    for (int row = 2; std::getline(in, line); ++row) {
        if (line.find_first_not_of(" \r") == std::string::npos) continue;
        const std::vector<std::string> v = fields(line);
        std::array<double, 3> l{};
        for (int i = 0; i < 3; ++i) {
            const std::string& text = column[i] < v.size() ? v[column[i]] : std::string();
            char* end = nullptr;
            l[i] = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0' || !std::isfinite(l[i]) || !(l[i] > 0.0))
                f.fail(name + ":" + std::to_string(row) + ": rho" + std::to_string(i + 1) +
                       " must be a finite number > 0, got '" + text + "'");
        }
        out.push_back(l);
        if (out.size() > kMaxInstances) f.fail(name + ": more than " + std::to_string(kMaxInstances) + " points");
    }
    return out;
}

// cables.batch: {lengths: [[r1, r2, r3], ...]}, {grid: {rho1: [from, to, count], ...}}, or a
// path (cables.batch.path: [[r1, r2, r3], ...], or path_csv: FILE, relative to `base`), whose
// consecutive triples are linked (Config::trajectory).
std::vector<std::array<double, 3>> read_batch(const YamlField& batch, const fs::path& base, Config& c) {
    batch.expect_map(kBatchKeys);
    const std::optional<YamlField> list = batch.optional("lengths"), grid = batch.optional("grid"),
                                   path = batch.optional("path"), csv = batch.optional("path_csv");
    if (list.has_value() + grid.has_value() + path.has_value() + csv.has_value() != 1)
        batch.fail(list || grid || path || csv ? "give one of lengths, grid, path and path_csv"
                                               : "expected lengths: [[r1, r2, r3], ...], grid: {rho1: [from, to, count], "
                                                 "...}, path: [[r1, r2, r3], ...] or path_csv: FILE");
    c.trajectory = path || csv;
    std::vector<std::array<double, 3>> out;
    if (csv) {
        const fs::path file = csv->string();
        out = read_path_csv(*csv, file.is_absolute() ? file : base / file);
        if (out.size() < 2) csv->fail("a path needs at least 2 points, the file has " + std::to_string(out.size()));
        return out;
    }
    if (list || path) {
        const YamlField& l = list ? *list : *path;
        const char* what = "a non-empty list of cable-length triples [[r1, r2, r3], ...]";
        if (!l.node().IsSequence() || l.node().size() == 0) l.fail(std::string("expected ") + what);
        if (l.node().size() > kMaxInstances) l.fail("more than " + std::to_string(kMaxInstances) + " instances");
        if (path && l.node().size() < 2) l.fail("a path needs at least 2 triples");
        for (const YamlField& item : l.items(l.node().size(), what)) out.push_back(three_lengths(item));
        return out;
    }
    grid->expect_map(kGridKeys);
    std::array<std::vector<double>, 3> axes;
    std::size_t total = 1;
    for (int i = 0; i < 3; ++i) {
        const YamlField f = grid->required(kGridKeys[i]);
        const std::vector<YamlField> v = f.items(3, "[from, to, count]: count lengths from `from` to `to`");
        const double from = v[0].positive_number(), to = v[1].positive_number();
        const std::uint64_t count = v[2].positive_integer();
        if (count == 1 && from != to) f.fail("count 1 needs from == to");
        if (count > kMaxInstances) f.fail("count " + std::to_string(count) + " is above " + std::to_string(kMaxInstances));
        for (std::uint64_t k = 0; k < count; ++k)
            axes[i].push_back(count == 1 ? from : from + (to - from) * static_cast<double>(k) / static_cast<double>(count - 1));
        total *= count;
        if (total > kMaxInstances) grid->fail("the grid has more than " + std::to_string(kMaxInstances) + " instances");
    }
    for (double r1 : axes[0])
        for (double r2 : axes[1])
            for (double r3 : axes[2]) out.push_back({r1, r2, r3});
    return out;
}

void read_cables(const YamlField& cables, Config& c) {
    cables.expect_map(kCablesKeys);
    const std::optional<YamlField> single = cables.optional("lengths"), batch = cables.optional("batch");
    if (single && batch) cables.fail("give either lengths (one instance) or batch (several), not both");
    if (!single && !batch) cables.required("lengths");  // the usual message: missing required key
    c.batch = batch.has_value();
    c.lengths = single ? std::vector{three_lengths(*single)} : read_batch(*batch, c.path.parent_path(), c);
    for (int i = 0; i < 3; ++i) c.spec.instance.lengths[i] = c.lengths[0][i];
}

void read_domain(const YamlField& domain, model::ProblemSpec& spec) {
    const std::vector<std::string> names(model::kUnknownNames.begin(), model::kUnknownNames.end());
    domain.expect_map(names);
    for (int i = 0; i < model::kUnknowns; ++i) {
        const std::optional<YamlField> f = domain.optional(names[i]);
        if (!f) continue;
        const std::vector<double> b = f->numbers(2, "a range [lo, hi] of 2 numbers");
        if (!(b[0] <= b[1]))
            f->fail("the lower bound " + nlohmann::json(b[0]).dump() + " is above the upper bound " +
                    nlohmann::json(b[1]).dump());
        if (i >= 9 && b[0] < 0.0) f->fail("a cable tension cannot be negative; the bounds must be >= 0");
        spec.domain[i] = interval::Interval(b[0], b[1]);
    }
}

void read_search(const YamlField& search, Config& c) {
    model::ProblemSpec& spec = c.spec;
    if (search.is_null()) return;  // "search:" with nothing under it
    search.expect_map(kSearchKeys);
    if (auto f = search.optional("slack_cables")) c.slack_cables = f->boolean();
    if (auto f = search.optional("tension_max")) spec.tension_max = f->positive_number();
    if (auto f = search.optional("domain"); f && !f->is_null()) read_domain(*f, spec);
}

void read_solver(const YamlField& solver, Config& c) {
    if (solver.is_null()) return;
    solver.expect_map(kSolverKeys);
    if (auto f = solver.optional("formulation")) {
        c.formulation_chosen_by = "solver.formulation";
        const std::string s = f->string();
        if (!model::parse_formulation(s, c.spec.formulation)) {
            const std::string near = detail::nearest(s, kFormulations);
            f->fail("unknown formulation '" + s + "'" + (near.empty() ? "" : " (did you mean " + near + "?)") +
                    "; valid: " + detail::join(kFormulations));
        }
    }
    if (auto f = solver.optional("epsilon")) c.options.epsilon = f->positive_number();
    if (auto f = solver.optional("shaving_delta")) c.options.shaving_delta = f->positive_number();
    if (auto f = solver.optional("shaving")) c.options.shaving = f->boolean();
    if (auto f = solver.optional("bisector")) {
        const std::string s = f->string();
        if (!solve::parse_bisector(s, c.options.bisector)) {
            const std::string near = detail::nearest(s, kBisectors);
            f->fail("unknown bisector '" + s + "'" + (near.empty() ? "" : " (did you mean " + near + "?)") +
                    "; valid: " + detail::join(kBisectors));
        }
    }
    if (auto f = solver.optional("hc4_equations")) c.spec.hc4_equations = f->strings("a list of equation names");
    if (auto f = solver.optional("shaving_equations"))
        c.spec.shaving_equations = f->strings("a list of equation names");
    if (auto f = solver.optional("redundant_equations")) c.spec.redundant_equations = f->boolean();
    if (auto f = solver.optional("r2_tension_equations")) {
        std::vector<std::string> rows = f->strings("a list of equation names");
        std::sort(rows.begin(), rows.end());
        if (rows == std::vector<std::string>{"10a", "10b", "10c"}) c.spec.r2_tensions = model::R2Tensions::Forces;
        else if (rows == std::vector<std::string>{"10a", "10d", "10e"}) c.spec.r2_tensions = model::R2Tensions::Paper;
        else f->fail("R2 solves the tensions from [10a, 10b, 10c] (the forces) or [10a, 10d, 10e] (the paper's)");
    }
    if (auto f = solver.optional("tension_filter")) {
        const std::string s = f->string();
        if (s == "equilibrium") c.spec.pose_filter = model::PoseFilter::Equilibrium;
        else if (s == "tensions") c.spec.pose_filter = model::PoseFilter::Tensions;
        else f->fail("unknown tension filter '" + s + "'; valid: equilibrium, tensions");
    }
    auto ratio = [](const YamlField& f) {
        const double r = f.positive_number();
        if (!(r < 1.0)) f.fail("must be a number in (0, 1), got " + shortest(r));
        return r;
    };
    if (auto f = solver.optional("hc4_ratio")) c.options.hc4_ratio = ratio(*f);
    if (auto f = solver.optional("fixpoint_ratio")) c.options.fixpoint_ratio = ratio(*f);
    if (auto f = solver.optional("newton_iterations")) {
        const std::uint64_t n = f->positive_integer();
        if (n > 100) f->fail("must be a whole number from 1 to 100, got " + std::to_string(n));
        c.options.newton_iterations = static_cast<int>(n);
    }
    if (auto f = solver.optional("max_time")) c.limits.max_time_s = f->positive_number();
    if (auto f = solver.optional("max_boxes")) c.limits.max_boxes = f->positive_integer();
}

void read_parallel(const YamlField& parallel, Config& c) {
    if (parallel.is_null()) return;
    parallel.expect_map(kParallelKeys);
    if (auto f = parallel.optional("bisections_per_job")) c.parallel.bisections_per_job = f->positive_integer();
    if (auto f = parallel.optional("boxes_per_worker")) c.parallel.boxes_per_worker = f->positive_integer();
    if (auto f = parallel.optional("trace")) c.parallel.trace = f->boolean();
}

void read_checkpoint(const YamlField& checkpoint, Config& c) {
    if (checkpoint.is_null()) return;
    checkpoint.expect_map(kCheckpointKeys);
    if (auto f = checkpoint.optional("interval")) c.checkpoint.interval_s = f->positive_number();
    if (auto f = checkpoint.optional("file")) {
        const std::string s = f->string();
        if (s.empty() || s.back() == '/') f->fail("must be a file name, got '" + s + "'");
        c.checkpoint.file = s;
    }
}

// The key whose value model::validate complains about.
std::string key_of_geometry_error(const std::string& message) {
    if (message.rfind("base", 0) == 0) return "robot.base";
    if (message.rfind("platform", 0) == 0) return "robot.platform";
    if (message.rfind("cable length", 0) == 0) return "cables.lengths";
    if (message.rfind("center_of_mass", 0) == 0) return "robot.center_of_mass";
    if (message.rfind("load", 0) == 0) return "robot.load";
    return "robot";
}

}  // namespace

model::ProblemSpec Config::instance(std::size_t k) const {
    model::ProblemSpec s = spec;
    for (int i = 0; i < 3; ++i) s.instance.lengths[i] = lengths.at(k)[i];
    return s;
}

model::ProblemSpec Config::sub_problem(std::size_t p) const {
    model::ProblemSpec s = instance(p / problems_per_instance());
    s.slack_cable = static_cast<int>(p % problems_per_instance()) - 1;
    return s;
}

std::string Config::locate(const std::string& message) const {
    const std::string file = path.string();
    if (file.empty()) return message;  // a config given as text: the message starts with its key path
    std::string best;
    for (const auto& [key, line] : lines)
        if (message.size() > key.size() && message.compare(0, key.size(), key) == 0 && message[key.size()] == ':' &&
            key.size() > best.size())
            best = key;
    if (best.empty()) return file + ": " + message;
    return file + ":" + std::to_string(lines.at(best)) + ": " + message;
}

namespace {

Config load_validated(Config& c, const YAML::Node& root, const std::string& name);

// Puts each override into the document, creating the maps on its path.
void apply_overrides(YAML::Node& root, const std::vector<Override>& overrides, const std::string& name) {
    for (const Override& o : overrides) {
        const std::string where = "--set " + o.key + "=" + o.value;
        std::vector<std::string> path;
        for (std::size_t start = 0;;) {
            const std::size_t dot = o.key.find('.', start);
            path.push_back(o.key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
            if (dot == std::string::npos) break;
            start = dot + 1;
        }
        for (const std::string& part : path)
            if (part.empty()) throw ConfigError(where + ": the key needs the form section.key, e.g. solver.epsilon");
        YAML::Node value;
        try {
            value = YAML::Load(o.value);
        } catch (const YAML::Exception& e) {
            throw ConfigError(where + ": the value is not valid YAML: " + e.msg);
        }
        if (!root.IsMap()) throw ConfigError(detail::located_at(name, 1) + "top level: expected a map, so " + where + " cannot apply");
        std::vector<YAML::Node> chain{root};
        for (std::size_t k = 0; k + 1 < path.size(); ++k) {
            YAML::Node next = chain.back()[path[k]];
            if (!next.IsDefined() || next.IsNull()) {
                chain.back()[path[k]] = YAML::Node(YAML::NodeType::Map);
                next = chain.back()[path[k]];
            } else if (!next.IsMap()) {
                throw ConfigError(where + ": " + path[k] + " is not a section (a map) in " + name);
            }
            chain.push_back(next);
        }
        chain.back()[path.back()] = value;
    }
}

// An error about an overridden key names the override, not a line of the file.
ConfigError located(const ConfigError& e, const std::vector<Override>& overrides, const std::string& name) {
    const std::string m = e.what();
    const std::size_t colon = m.find(": ", name.size());
    if (m.compare(0, name.size(), name) != 0 || colon == std::string::npos) return e;
    const std::string rest = m.substr(colon + 2);
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it)
        if (rest.compare(0, it->key.size(), it->key) == 0 &&
            (rest.size() == it->key.size() || rest[it->key.size()] == ':' || rest[it->key.size()] == '.' ||
             rest[it->key.size()] == '['))
            return ConfigError("--set " + it->key + "=" + it->value + ": " + rest);
    return e;
}

}  // namespace

// Both loaders read numbers in round-to-nearest whatever the caller left (strtod rounds in the
// current mode: a host's upward mode would change the robot by an ulp).
Config load_config(const fs::path& file, const std::vector<Override>& overrides) {
    const interval::ScopedFpState fp;
    Config c;
    c.path = file;
    c.name = file.stem().string();
    const std::string name = file.string();
    YAML::Node root = parse(read_file(file), name);
    apply_overrides(root, overrides, name);
    try {
        return load_validated(c, root, name);
    } catch (const ConfigError& e) {
        throw located(e, overrides, name);
    }
}

Config load_config_text(const std::string& text, const std::string& name) {
    const interval::ScopedFpState fp;
    Config c;
    c.name = name;
    YAML::Node root = parse(text, "");
    return load_validated(c, root, "");
}

namespace {

// The checks and the reading of every section, on the document with its overrides.
Config load_validated(Config& c, const YAML::Node& root, const std::string& name) {

    const YamlField top(root, name, &c.lines);
    top.expect_map(kTopKeys);
    read_robot(top.required("robot"), c.spec.instance);
    read_cables(top.required("cables"), c);
    if (auto f = top.optional("search")) read_search(*f, c);
    c.formulation_chosen_by.clear();
    if (auto f = top.optional("solver")) read_solver(*f, c);
    if (auto f = top.optional("parallel")) read_parallel(*f, c);
    if (auto f = top.optional("checkpoint")) read_checkpoint(*f, c);

    try {
        model::validate(c.spec.instance);
    } catch (const std::invalid_argument& e) {
        const std::string key = key_of_geometry_error(e.what());
        const auto it = c.lines.find(key);
        throw ConfigError(detail::located_at(name, it == c.lines.end() ? 1 : it->second) + key + ": " + e.what());
    }
    if (c.formulation_chosen_by.empty()) c.formulation_chosen_by = "default";
    c.as_read = detail::yaml_to_json(root);
    return c;
}

}  // namespace

}  // namespace cdpr::io

namespace cdpr::io {

nlohmann::json problem_identity(const Config& config) {
    nlohmann::json id = nlohmann::json::parse(config.as_read.dump());  // sorted keys
    id.erase("parallel");
    id.erase("checkpoint");
    if (id.contains("solver") && id["solver"].is_object()) {
        id["solver"].erase("max_time");
        id["solver"].erase("max_boxes");
    }
    id["solver"]["formulation"] = model::to_string(config.spec.formulation);  // the one solved, whatever chose it
    if (id["cables"]["batch"].contains("path_csv")) id["cables"]["batch"]["path_csv lengths"] = config.lengths;  // the file's content
    return id;
}

std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
    const nlohmann::json patch = nlohmann::json::diff(a, b);
    if (patch.empty()) return "";
    std::string path = patch[0]["path"].get<std::string>();  // "/cables/lengths/0"
    std::replace(path.begin(), path.end(), '/', '.');
    return path.empty() ? "(top level)" : path.substr(1);
}

}  // namespace cdpr::io
