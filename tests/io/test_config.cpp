// The config loader: valid files load with the right values and defaults; each kind of bad file
// gives a one-line error naming the file, the line and the key.
#include <catch2/catch.hpp>

#include <array>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "cdpr/io/config.hpp"

namespace fs = std::filesystem;
using cdpr::io::Config;
using cdpr::io::ConfigError;
using cdpr::io::load_config;

namespace {

// Line numbers matter: the bad variants below replace single lines of this file.
const std::vector<std::string> kValid = {
    "robot:",                                                                                        // 1
    "  base: [[0, 0, 0], [10, 0, 0], [0, 12, 0]]",                                                   // 2
    "  platform: [[0, 0, 0], [1.4142135623730951, 0, 0], [0.7071067811865476, 0.7071067811865476, 1]]",  // 3
    "  center_of_mass: [0.7071067811865476, 0.7071067811865476, 0]",                                 // 4
    "  load: [0, 0, 1]",                                                                             // 5
    "cables:",                                                                                       // 6
    "  lengths: [7.5, 10.0, 9.5]",                                                                   // 7
    "search:",                                                                                       // 8
    "  tension_max: 2.5",                                                                            // 9
    "  domain: {x1: [-7.5, 7.5], y3: [2.5, 21.5], tau2: [0.1, 1.5]}",                               // 10
    "solver:",                                                                                       // 11
    "  formulation: R1",                                                                             // 12
    "  epsilon: 2.0e-3",                                                                             // 13
    "  shaving_delta: 0.05",                                                                         // 14
    "  shaving: true",                                                                               // 15
    "  bisector: smear",                                                                             // 16
    "  max_time: 60",                                                                                // 17
    "  max_boxes: 1000000",                                                                          // 18
};

class TempDir {
public:
    TempDir() {
        std::string pattern = (fs::temp_directory_path() / "cdpr-test-config-XXXXXX").string();
        REQUIRE(mkdtemp(pattern.data()) != nullptr);
        path_ = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    fs::path write(const std::string& name, const std::string& text) const {
        const fs::path p = path_ / name;
        std::ofstream(p) << text;
        return p;
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

// kValid with line `line` (1-based) replaced; an empty replacement deletes the line.
std::string variant(int line, const std::string& replacement) {
    std::vector<std::string> lines = kValid;
    if (replacement.empty()) lines.erase(lines.begin() + (line - 1));
    else lines[line - 1] = replacement;
    return joined(lines);
}

std::string error_of(const TempDir& dir, const std::string& text) {
    const fs::path p = dir.write("bad.yaml", text);
    try {
        load_config(p);
    } catch (const ConfigError& e) {
        const std::string m = e.what();
        CHECK(m.find('\n') == std::string::npos);  // one line
        return m;
    }
    FAIL("no ConfigError for:\n" << text);
    return "";
}

}  // namespace

TEST_CASE("a full config loads with every value", "[io][config]") {
    TempDir dir;
    const Config c = load_config(dir.write("full.yaml", joined(kValid)));
    CHECK(c.name == "full");
    CHECK(c.spec.instance.robot.base[1].x() == 10.0);
    CHECK(c.spec.instance.robot.base[2].y() == 12.0);
    CHECK(c.spec.instance.robot.platform[1].x() == 1.4142135623730951);
    CHECK(c.spec.instance.robot.platform[2].z() == 1.0);
    CHECK(c.spec.instance.robot.center_of_mass.y() == 0.7071067811865476);
    CHECK(c.spec.instance.robot.load.z() == 1.0);
    CHECK(c.spec.instance.lengths == std::array<double, 3>{7.5, 10.0, 9.5});
    REQUIRE(c.spec.tension_max);
    CHECK(*c.spec.tension_max == 2.5);
    REQUIRE(c.spec.domain[0]);
    CHECK(c.spec.domain[0]->lo() == -7.5);
    CHECK(c.spec.domain[0]->hi() == 7.5);
    REQUIRE(c.spec.domain[7]);
    CHECK(c.spec.domain[7]->lo() == 2.5);
    REQUIRE(c.spec.domain[10]);
    CHECK(c.spec.domain[10]->hi() == 1.5);
    CHECK_FALSE(c.spec.domain[1]);
    CHECK(c.spec.formulation == cdpr::model::Formulation::R1);
    CHECK(c.options.epsilon == 2.0e-3);
    CHECK(c.options.shaving_delta == 0.05);
    CHECK(c.options.shaving);
    CHECK(c.options.bisector == cdpr::solve::Bisector::Smear);
    CHECK(c.limits.max_time_s == 60.0);
    CHECK(c.limits.max_boxes == 1000000u);
    // The config as read, typed.
    CHECK(c.as_read["cables"]["lengths"][1].get<double>() == 10.0);
    CHECK(c.as_read["solver"]["shaving"].get<bool>());
    CHECK(c.as_read["solver"]["max_boxes"].get<long long>() == 1000000);
    CHECK(c.as_read["solver"]["bisector"] == "smear");
    // Lines of keys, and errors found later located by them.
    CHECK(c.lines.at("search.domain.y3") == 10);
    CHECK(c.locate("search.domain.y3: empty") == dir.path().string() + "/full.yaml:10: search.domain.y3: empty");
    CHECK(c.locate("something else") == dir.path().string() + "/full.yaml: something else");
}

TEST_CASE("the formulation: R1 by default, with or without a cap, and what chose it", "[io][config]") {
    TempDir dir;
    const std::vector<std::string> head(kValid.begin(), kValid.begin() + 7);
    auto load = [&](const std::string& extra) { return load_config(dir.write("f.yaml", joined(head) + "\n" + extra)); };
    const Config capped = load("search:\n  tension_max: 3");
    CHECK(capped.spec.formulation == cdpr::model::Formulation::R1);
    CHECK(capped.formulation_chosen_by == "default");
    const Config asked = load("solver:\n  formulation: R2");
    CHECK(asked.spec.formulation == cdpr::model::Formulation::R2);
    CHECK(asked.formulation_chosen_by == "solver.formulation");
}

TEST_CASE("optional sections take their defaults", "[io][config]") {
    TempDir dir;
    std::vector<std::string> lines(kValid.begin(), kValid.begin() + 7);
    const Config c = load_config(dir.write("minimal.yaml", joined(lines)));
    const cdpr::solve::SearchOptions defaults;
    CHECK_FALSE(c.spec.tension_max);
    for (const auto& d : c.spec.domain) CHECK_FALSE(d);
    CHECK(c.spec.formulation == cdpr::model::Formulation::R1);
    CHECK(c.formulation_chosen_by == "default");
    CHECK(c.options.epsilon == defaults.epsilon);
    CHECK(c.options.shaving == defaults.shaving);
    CHECK(c.options.bisector == defaults.bisector);
    CHECK(std::isinf(c.limits.max_time_s));
    CHECK(c.limits.max_boxes == cdpr::solve::Limits{}.max_boxes);
    // Empty optional sections are allowed too.
    lines.push_back("search:");
    lines.push_back("solver:");
    CHECK_NOTHROW(load_config(dir.write("empty_sections.yaml", joined(lines))));
}

TEST_CASE("the shipped example configs load with the exact data", "[io][config]") {
    const Config c1 = load_config(fs::path(CDPR_SOURCE_DIR) / "configs/example1.yaml");
    CHECK(c1.name == "example1");
    CHECK(c1.spec.instance.robot.platform[1].x() == std::sqrt(2.0));
    CHECK(c1.spec.instance.robot.platform[2].x() == std::sqrt(2.0) / 2);
    CHECK(c1.spec.instance.lengths == std::array<double, 3>{7.5, 10.0, 9.5});
    const Config c2 = load_config(fs::path(CDPR_SOURCE_DIR) / "configs/example2.yaml");
    for (int i = 0; i < 3; ++i) {
        CHECK(c2.spec.instance.robot.platform[2][i] == Approx(7 * c1.spec.instance.robot.platform[2][i]).epsilon(1e-15));
        CHECK(c2.spec.instance.robot.center_of_mass[i] ==
              Approx(7 * c1.spec.instance.robot.center_of_mass[i]).epsilon(1e-15));
    }
    CHECK(c2.spec.instance.robot.base == c1.spec.instance.robot.base);
}

TEST_CASE("bad configs give one-line errors with file, line and key", "[io][config]") {
    TempDir dir;
    struct Case {
        const char* what;
        std::string text;
        std::string expected;
    };
    const std::vector<Case> cases = {
        {"unknown key with a suggestion", variant(2, "  bse: [[0, 0, 0], [10, 0, 0], [0, 12, 0]]"),
         "bad.yaml:2: robot.bse: unknown key (did you mean 'base'?); valid keys here: base, platform, center_of_mass, load"},
        {"unknown top-level key", variant(11, "solvr:"), "bad.yaml:11: solvr: unknown key (did you mean 'solver'?)"},
        {"unknown key far from any", variant(17, "  colour: blue"), "bad.yaml:17: solver.colour: unknown key; valid keys here:"},
        {"unknown domain variable", variant(10, "  domain: {x4: [0, 1]}"), "bad.yaml:10: search.domain.x4: unknown key (did you mean 'x1'?)"},
        {"missing required key", variant(5, ""), "bad.yaml:2: robot.load: missing required key"},
        {"missing required section", joined({kValid.begin(), kValid.begin() + 5}), "bad.yaml:1: cables: missing required key"},
        {"wrong type: a number for a list", variant(7, "  lengths: 7.5"),
         "bad.yaml:7: cables.lengths: expected a list of 3 cable lengths, got '7.5'"},
        {"wrong type: a map for a number", variant(9, "  tension_max: {a: 1}"), "bad.yaml:9: search.tension_max: expected a number, got a map"},
        {"wrong type: a word for a number", variant(13, "  epsilon: small"), "bad.yaml:13: solver.epsilon: expected a number, got 'small'"},
        {"quoted number", variant(13, "  epsilon: \"1e-3\""), "bad.yaml:13: solver.epsilon: expected a number, got the string '1e-3' (remove the quotes)"},
        {"wrong type: bool", variant(15, "  shaving: maybe"), "bad.yaml:15: solver.shaving: expected true or false, got 'maybe'"},
        {"empty value", variant(5, "  load:"), "bad.yaml:5: robot.load: expected a point [x, y, z] of 3 numbers, got nothing"},
        {"wrong list length", variant(2, "  base: [[0, 0, 0], [10, 0, 0]]"),
         "bad.yaml:2: robot.base: expected a list of 3 points [[x, y, z], [x, y, z], [x, y, z]], got a list of 2 items"},
        {"wrong point length", variant(4, "  center_of_mass: [0.7, 0.7]"),
         "bad.yaml:4: robot.center_of_mass: expected a point [x, y, z] of 3 numbers, got a list of 2 items"},
        {"wrong length of a point in a list", variant(2, "  base: [[0, 0], [10, 0, 0], [0, 12, 0]]"),
         "bad.yaml:2: robot.base[0]: expected a point [x, y, z] of 3 numbers, got a list of 2 items"},
        {"negative cable length", variant(7, "  lengths: [7.5, -10.0, 9.5]"), "bad.yaml:7: cables.lengths[1]: must be > 0, got '-10.0'"},
        {"zero epsilon", variant(13, "  epsilon: 0"), "bad.yaml:13: solver.epsilon: must be > 0, got '0'"},
        {"domain lo > hi", variant(10, "  domain: {x1: [7.5, -7.5]}"),
         "bad.yaml:10: search.domain.x1: the lower bound 7.5 is above the upper bound -7.5"},
        {"domain of one number", variant(10, "  domain: {y2: [1]}"), "bad.yaml:10: search.domain.y2: expected a range [lo, hi] of 2 numbers, got a list of 1 item"},
        {"negative tension bound", variant(10, "  domain: {tau1: [-1, 2]}"), "bad.yaml:10: search.domain.tau1: a cable tension cannot be negative"},
        {"non-finite number", variant(9, "  tension_max: .inf"), "bad.yaml:9: search.tension_max: expected a finite number, got '.inf'"},
        {"NaN in a point", variant(5, "  load: [0, 0, .nan]"), "bad.yaml:5: robot.load[2]: expected a finite number, got '.nan'"},
        {"number out of range", variant(7, "  lengths: [7.5, 1e999, 9.5]"), "bad.yaml:7: cables.lengths[1]: the number '1e999' is out of the range of a double"},
        {"bad bisector", variant(16, "  bisector: smaer"),
         "bad.yaml:16: solver.bisector: unknown bisector 'smaer' (did you mean smear?); valid: largest_first, smear"},
        {"unknown formulation", variant(12, "  formulation: R4"), "bad.yaml:12: solver.formulation: unknown formulation 'R4'"},
        {"misspelt formulation", variant(12, "  formulation: r3"), "(did you mean R3?); valid: R1, R2, R3"},
        {"non-integer max_boxes", variant(18, "  max_boxes: 1.5"), "bad.yaml:18: solver.max_boxes: expected a whole number >= 1, got '1.5'"},
        {"negative max_time", variant(17, "  max_time: -5"), "bad.yaml:17: solver.max_time: must be > 0, got '-5'"},
        {"duplicate key", variant(14, "  epsilon: 1.0e-2"), "bad.yaml:14: solver.epsilon: duplicate key"},
        {"collinear base points", variant(2, "  base: [[0, 0, 0], [1, 0, 0], [2, 0, 0]]"),
         "bad.yaml:2: robot.base: base points are collinear"},
        {"zero load", variant(5, "  load: [0, 0, 0]"), "bad.yaml:5: robot.load: load must be a non-zero force vector"},
        {"a section that is not a map", joined({kValid.begin(), kValid.begin() + 7}) + "search: [1, 2]\n", "bad.yaml:8: search: expected a map with keys tension_max, domain, slack_cables, got a list of 2 items"},
        {"YAML syntax error", variant(7, "  lengths: [7.5, 10.0, 9.5"), "bad.yaml:8: YAML syntax error: end of sequence flow not found"},
        {"tab indentation", variant(7, "\tlengths: [7.5, 10.0, 9.5]"), "bad.yaml:7: YAML syntax error"},
        {"empty file", "", "bad.yaml:1: top level: the file is empty"},
        {"a list at the top", "- 1\n- 2\n", "bad.yaml:1: top level: expected a map with keys robot, cables, search, solver, parallel, checkpoint, got a list of 2 items"},
        {"two documents", joined(kValid) + "---\n" + joined(kValid), "bad.yaml:1: top level: the file holds 2 YAML documents"},
        {"lengths and batch", variant(7, "  lengths: [7.5, 10.0, 9.5]\n  batch: {lengths: [[1, 2, 3]]}"),
         "bad.yaml:7: cables: give either lengths (one instance) or batch (several), not both"},
        {"batch with neither list nor grid", variant(7, "  batch: {}"), "bad.yaml:7: cables.batch: expected lengths: [[r1, r2, r3], ...], grid:"},
        {"batch with two kinds", variant(7, "  batch: {lengths: [[1, 2, 3]], path: [[1, 2, 3], [1, 2, 4]]}"),
         "bad.yaml:7: cables.batch: give one of lengths, grid, path and path_csv"},
        {"path of one triple", variant(7, "  batch: {path: [[7.5, 10, 9.5]]}"), "bad.yaml:7: cables.batch.path: a path needs at least 2 triples"},
        {"path_csv missing", variant(7, "  batch: {path_csv: nowhere.csv}"), "bad.yaml:7: cables.batch.path_csv: cannot read"},
        {"batch list of a bad triple", variant(7, "  batch: {lengths: [[7.5, 10, 9.5], [7.5, 10]]}"),
         "bad.yaml:7: cables.batch.lengths[1]: expected a list of 3 cable lengths, got a list of 2 items"},
        {"batch length not positive", variant(7, "  batch: {lengths: [[7.5, 0, 9.5]]}"), "cables.batch.lengths[0][1]: must be > 0"},
        {"empty batch list", variant(7, "  batch: {lengths: []}"), "bad.yaml:7: cables.batch.lengths: expected a non-empty list"},
        {"grid axis missing", variant(7, "  batch: {grid: {rho1: [7, 8, 2], rho2: [10, 10, 1]}}"), "cables.batch.grid.rho3: missing required key"},
        {"grid count zero", variant(7, "  batch: {grid: {rho1: [7, 8, 0], rho2: [10, 10, 1], rho3: [9, 9, 1]}}"),
         "cables.batch.grid.rho1[2]: expected a whole number >= 1"},
        {"grid count one with a range", variant(7, "  batch: {grid: {rho1: [7, 8, 1], rho2: [10, 10, 1], rho3: [9, 9, 1]}}"),
         "cables.batch.grid.rho1: count 1 needs from == to"},
        {"grid too large", variant(7, "  batch: {grid: {rho1: [7, 8, 100], rho2: [10, 11, 100], rho3: [9, 10, 101]}}"),
         "cables.batch.grid: the grid has more than 1000000 instances"},
        {"zero checkpoint interval", joined(kValid) + "checkpoint:\n  interval: 0\n", "bad.yaml:20: checkpoint.interval: must be > 0, got '0'"},
        {"misspelt checkpoint key", joined(kValid) + "checkpoint:\n  intervall: 5\n",
         "bad.yaml:20: checkpoint.intervall: unknown key (did you mean 'interval'?)"},
        {"checkpoint file that is a folder", joined(kValid) + "checkpoint:\n  file: runs/\n",
         "bad.yaml:20: checkpoint.file: must be a file name, got 'runs/'"},
        {"checkpoint file a number", joined(kValid) + "checkpoint: {file: [1]}\n", "bad.yaml:19: checkpoint.file: expected"},
    };
    for (const Case& c : cases) {
        INFO(c.what);
        const std::string message = error_of(dir, c.text);
        INFO("message: " << message);
        CHECK(message.find(c.expected) != std::string::npos);
        CHECK(message.rfind(dir.path().string() + "/bad.yaml:", 0) == 0);
    }
}

TEST_CASE("contractor and parallel options load, and bad ones are located", "[io][config]") {
    TempDir dir;
    std::vector<std::string> lines(kValid.begin(), kValid.end());
    lines.insert(lines.end(), {"  hc4_equations: [5a, 5b, 5c, 6a, 6b, 6c, 10a, 10b, 10c, 10f, axis12]",  // 19
                               "  shaving_equations: [5a, 6b]",                                         // 20
                               "  redundant_equations: true",                                           // 21
                               "  hc4_ratio: 0.2",                                                      // 22
                               "  fixpoint_ratio: 0.4",                                                 // 23
                               "  newton_iterations: 3",                                                // 24
                               "parallel:",                                                             // 25
                               "  bisections_per_job: 250",                                             // 26
                               "  boxes_per_worker: 4"});                                               // 27
    const Config c = load_config(dir.write("opts.yaml", joined(lines)));
    CHECK(c.spec.hc4_equations.size() == 11);
    CHECK(c.spec.redundant_equations);
    CHECK(c.options.hc4_ratio == 0.2);
    CHECK(c.options.fixpoint_ratio == 0.4);
    CHECK(c.options.newton_iterations == 3);
    CHECK(c.parallel.bisections_per_job == 250);
    CHECK(c.parallel.boxes_per_worker == 4);
    const cdpr::model::DgpProblem p(c.spec);
    // The tape: Newton's rows 5a'-5c', 6a-6c, 10a-10f, then 5a-5c and the redundant axis23 axis13 axis12.
    CHECK(p.system().tape.num_equations() == 18);
    CHECK(p.system().hc4_equations == std::vector<int>{12, 13, 14, 3, 4, 5, 6, 7, 8, 11, 17});
    CHECK(p.system().shaving_equations == std::vector<int>{12, 4});

    // An unknown equation name is found when the problem is built; its line comes from locate().
    lines[20] = "  redundant_equations: false";
    const Config bad = load_config(dir.write("opts2.yaml", joined(lines)));
    try {
        cdpr::model::DgpProblem q(bad.spec);
        FAIL("accepted axis12 without redundant equations");
    } catch (const std::invalid_argument& e) {
        const std::string located = bad.locate(e.what());
        CHECK(located.find("opts2.yaml:19: solver.hc4_equations: unknown equation 'axis12'") != std::string::npos);
    }
    lines[21] = "  hc4_ratio: 1.5";
    CHECK(error_of(dir, joined(lines)).find("bad.yaml:22: solver.hc4_ratio: must be a number in (0, 1)") != std::string::npos);
    lines[21] = "  hc4_ratio: 0.2";
    lines[18] = "  hc4_equations: []";
    CHECK(error_of(dir, joined(lines)).find("bad.yaml:19: solver.hc4_equations: expected a list of equation names") != std::string::npos);
    lines[18] = "  hc4_equations: [5a]";
    lines[25] = "  bisections_per_job: 0";
    CHECK(error_of(dir, joined(lines)).find("bad.yaml:26: parallel.bisections_per_job:") != std::string::npos);
    lines[25] = "  bisection_per_job: 10";
    CHECK(error_of(dir, joined(lines)).find("bad.yaml:26: parallel.bisection_per_job: unknown key (did you mean 'bisections_per_job'?)") != std::string::npos);
}

TEST_CASE("R2 and R3 load, with their own equation names", "[io][config]") {
    TempDir dir;
    for (const char* f : {"R2", "R3"}) {
        INFO(f);
        std::vector<std::string> lines(kValid.begin(), kValid.end());
        lines[11] = std::string("  formulation: ") + f;
        const std::string minor = f == std::string("R2") ? "11d" : "15";
        lines.push_back("  hc4_equations: [5a, 6b, " + minor + "]");  // 19
        const Config c = load_config(dir.write("r.yaml", joined(lines)));
        CHECK(cdpr::model::to_string(c.spec.formulation) == std::string(f));
        const cdpr::model::DgpProblem p(c.spec);
        CHECK(p.system().num_vars() == 9);
        CHECK(p.system().tape.num_equations() == 12);  // 5a'-5c', 6a-6c, the three minors, 5a-5c
        CHECK(p.system().hc4_equations == std::vector<int>{9, 4, 6});
        CHECK(p.searched_domain().size() == 12);  // the tensions searched are R1's
        CHECK(p.searched_domain()[10].hi() == 1.5);
        if (f == std::string("R2")) {  // the paper's tension rows: other names
            std::vector<std::string> paper = lines;
            paper.push_back("  r2_tension_equations: [10e, 10a, 10d]");
            const Config c2 = load_config(dir.write("r2p.yaml", joined(paper)));
            CHECK(c2.spec.r2_tensions == cdpr::model::R2Tensions::Paper);
            CHECK_THROWS_AS(cdpr::model::DgpProblem(c2.spec), std::invalid_argument);  // 11d is not among them
            paper[18] = "  hc4_equations: [5a, 6b, 11b]";
            CHECK(cdpr::model::DgpProblem(load_config(dir.write("r2p.yaml", joined(paper))).spec).system().hc4_equations ==
                  std::vector<int>{9, 4, 6});
            paper.push_back("  tension_filter: tensions");
            CHECK(load_config(dir.write("r2p.yaml", joined(paper))).spec.pose_filter == cdpr::model::PoseFilter::Tensions);
            paper.back() = "  tension_filter: forces";
            CHECK(error_of(dir, joined(paper)).find("bad.yaml:21: solver.tension_filter: unknown tension filter 'forces'") !=
                  std::string::npos);
            paper.pop_back();
            paper.back() = "  r2_tension_equations: [10a, 10b, 10f]";
            CHECK(error_of(dir, joined(paper)).find("bad.yaml:20: solver.r2_tension_equations: R2 solves the tensions from") !=
                  std::string::npos);
        }
        // R1's names are not R2's or R3's.
        lines[18] = "  hc4_equations: [10a]";
        const Config bad = load_config(dir.write("r2.yaml", joined(lines)));
        try {
            cdpr::model::DgpProblem q(bad.spec);
            FAIL("accepted 10a");
        } catch (const std::invalid_argument& e) {
            CHECK(bad.locate(e.what()).find("r2.yaml:19: solver.hc4_equations: unknown equation '10a' for formulation " +
                                            std::string(f)) != std::string::npos);
        }
    }
}

TEST_CASE("a missing or unreadable file is a ConfigError naming it", "[io][config]") {
    TempDir dir;
    try {
        load_config(dir.path() / "nothing.yaml");
        FAIL("no error");
    } catch (const ConfigError& e) {
        CHECK(std::string(e.what()) == (dir.path() / "nothing.yaml").string() + ": cannot read the config file: no such file");
    }
    try {
        load_config(dir.path());
        FAIL("no error");
    } catch (const ConfigError& e) {
        CHECK(std::string(e.what()).find("it is a directory") != std::string::npos);
    }
}

TEST_CASE("the checkpoint section loads, and a problem's identity ignores how it is run", "[io][config]") {
    TempDir dir;
    const Config plain = load_config(dir.write("a.yaml", joined(kValid)));
    CHECK(plain.checkpoint.interval_s == 60.0);
    CHECK_FALSE(plain.checkpoint.file);
    const Config run = load_config(dir.write("b.yaml", variant(17, "  max_time: 5") +
                                                           "parallel:\n  bisections_per_job: 7\n"
                                                           "checkpoint:\n  interval: 0.5\n  file: runs/x.ckpt\n"));
    CHECK(run.checkpoint.interval_s == 0.5);
    CHECK(run.checkpoint.file == fs::path("runs/x.ckpt"));
    CHECK(cdpr::io::problem_identity(plain) == cdpr::io::problem_identity(run));
    CHECK(cdpr::io::first_difference(cdpr::io::problem_identity(plain), cdpr::io::problem_identity(run)).empty());
    const Config other = load_config(dir.write("c.yaml", variant(7, "  lengths: [7.5, 10.0, 9.25]")));
    CHECK(cdpr::io::first_difference(cdpr::io::problem_identity(plain), cdpr::io::problem_identity(other)) ==
          "cables.lengths.2");
    const Config finer = load_config(dir.write("d.yaml", variant(13, "  epsilon: 1.0e-3")));
    CHECK(cdpr::io::first_difference(cdpr::io::problem_identity(plain), cdpr::io::problem_identity(finer)) ==
          "solver.epsilon");
}

TEST_CASE("a batch of cable lengths loads as a list or a grid", "[io][config]") {
    TempDir dir;
    const Config list = load_config(dir.write("l.yaml", variant(7, "  batch: {lengths: [[7.5, 10, 9.5], [7.6, 10.1, 9.4]]}")));
    CHECK(list.batch);
    REQUIRE(list.lengths.size() == 2);
    CHECK(list.lengths[1] == std::array<double, 3>{7.6, 10.1, 9.4});
    CHECK(list.instance(1).instance.lengths == std::array<double, 3>{7.6, 10.1, 9.4});
    CHECK(list.spec.instance.lengths == std::array<double, 3>{7.5, 10, 9.5});
    const Config grid =
        load_config(dir.write("g.yaml", variant(7, "  batch: {grid: {rho1: [7, 8, 3], rho2: [10, 10, 1], rho3: [9, 9.5, 2]}}")));
    REQUIRE(grid.lengths.size() == 6);
    CHECK(grid.lengths[0] == std::array<double, 3>{7, 10, 9});
    CHECK(grid.lengths[1] == std::array<double, 3>{7, 10, 9.5});
    CHECK(grid.lengths[2] == std::array<double, 3>{7.5, 10, 9});
    CHECK(grid.lengths[5] == std::array<double, 3>{8, 10, 9.5});
    const Config single = load_config(dir.write("s.yaml", joined(kValid)));
    CHECK_FALSE(single.batch);
    CHECK_FALSE(single.trajectory);
    CHECK(single.lengths.size() == 1);
}

TEST_CASE("a path loads from a list or a CSV file beside the config, and its errors name the row", "[io][config]") {
    TempDir dir;
    const Config list = load_config(dir.write("p.yaml", variant(7, "  batch: {path: [[7.5, 10, 9.5], [7.6, 10.1, 9.4]]}")));
    CHECK(list.batch);
    CHECK(list.trajectory);
    REQUIRE(list.lengths.size() == 2);
    CHECK(list.lengths[1] == std::array<double, 3>{7.6, 10.1, 9.4});
    dir.write("path.csv", "t,rho3,rho1,rho2\n0,9.5,7.5,10\n1, 9.4 ,7.6,10.1\r\n\n");
    const Config csv = load_config(dir.write("c.yaml", variant(7, "  batch: {path_csv: path.csv}")));  // beside the config
    CHECK(csv.trajectory);
    CHECK(csv.lengths == list.lengths);
    // The file's lengths are part of the problem's identity (a resume checks them).
    dir.write("path.csv", "rho1,rho2,rho3\n7.5,10,9.5\n7.7,10.1,9.4\n");
    const Config changed = load_config(dir.path() / "c.yaml");
    CHECK(problem_identity(changed) != problem_identity(csv));
    const std::string m = (dir.write("path.csv", "rho1,rho2,rho3\n7.5,10,9.5\n7.6,ten,9.4\n"), error_of(dir, variant(7, "  batch: {path_csv: path.csv}")));
    CHECK_THAT(m, Catch::Contains("bad.yaml:7: cables.batch.path_csv:") && Catch::Contains("path.csv:3: rho2 must be a finite number > 0, got 'ten'"));
    dir.write("path.csv", "rho1,rho3\n7.5,9.5\n");
    CHECK_THAT(error_of(dir, variant(7, "  batch: {path_csv: path.csv}")), Catch::Contains("the header has no column rho2"));
    dir.write("path.csv", "rho1,rho2,rho3\n7.5,10,9.5\n");
    CHECK_THAT(error_of(dir, variant(7, "  batch: {path_csv: path.csv}")), Catch::Contains("a path needs at least 2 points, the file has 1"));
}

TEST_CASE("command-line overrides (--set) replace or add keys before validation and name themselves in errors", "[io][config]") {
    const TempDir dir;
    // Only robot and cables: solver and search are created by the overrides.
    const std::vector<std::string> minimal(kValid.begin(), kValid.begin() + 7);
    const fs::path p = dir.write("min.yaml", joined(minimal));
    using cdpr::io::Override;
    const Config c = load_config(p, {{"solver.epsilon", "1e-6"}, {"search.tension_max", "40"},
                                     {"search.domain", "{x3: [4, 20]}"}, {"solver.formulation", "R3"},
                                     {"solver.epsilon", "2e-6"}});  // the last one wins
    CHECK(c.options.epsilon == 2e-6);
    REQUIRE(c.spec.tension_max);
    CHECK(*c.spec.tension_max == 40.0);
    REQUIRE(c.spec.domain[6]);
    CHECK(c.spec.domain[6]->lo() == 4.0);
    CHECK(c.spec.formulation == cdpr::model::Formulation::R3);
    CHECK(c.as_read["solver"]["epsilon"] == 2e-6);  // recorded as read
    CHECK(c.as_read["search"]["tension_max"] == 40);
    const Config same = load_config(p);
    CHECK(same.options.epsilon == 1e-3);

    auto error = [&](const std::vector<Override>& o) -> std::string {
        try {
            load_config(p, o);
        } catch (const ConfigError& e) {
            return e.what();
        }
        FAIL("no error");
        return "";
    };
    CHECK(error({{"solver.epsilon", "-1"}}) == "--set solver.epsilon=-1: solver.epsilon: must be > 0, got '-1'");
    CHECK(error({{"solver.epsilom", "1"}}).rfind("--set solver.epsilom=1: solver.epsilom: unknown key (did you mean 'epsilon'?)", 0) == 0);
    CHECK(error({{"robot.load.x", "1"}}).rfind("--set robot.load.x=1: load is not a section", 0) == 0);
    CHECK(error({{"solver..epsilon", "1"}}).rfind("--set solver..epsilon=1: the key needs the form", 0) == 0);
    CHECK(error({{"solver.epsilon", "[1, "}}).rfind("--set solver.epsilon=[1, : the value is not valid YAML", 0) == 0);
    // An error elsewhere in the file still names its line.
    const fs::path bad = dir.write("bad.yaml", variant(7, "  lengths: [7.5, -1, 9.5]"));
    try {
        load_config(bad, {{"solver.epsilon", "1e-6"}});
        FAIL("no error");
    } catch (const ConfigError& e) {
        CHECK(std::string(e.what()).rfind(bad.string() + ":7: cables.lengths", 0) == 0);
    }
}
