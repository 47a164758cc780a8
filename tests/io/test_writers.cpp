// solutions.csv, pending.csv and summary.json: exact header, order, round-trip numbers, keys.
#include <limits>
#include <catch2/catch.hpp>

#include <cstdlib>
#include <regex>
#include <sstream>

#include "cdpr/io/pending_csv.hpp"
#include "cdpr/io/provenance.hpp"
#include "cdpr/io/solutions_csv.hpp"
#include "cdpr/io/summary_json.hpp"

using namespace cdpr;
using interval::Interval;

namespace {

model::ReportedSolution solution(double first, double second, solve::SolutionStatus status) {
    model::ReportedSolution s;
    s.status = status;
    for (int i = 0; i < model::kUnknowns; ++i) {
        s.point[i] = i == 0 ? first : i == 1 ? second : 0.1 * i;
        s.enclosure[i] = Interval(s.point[i] - 1e-9, s.point[i] + 1e-9);
    }
    s.width = 2e-9;
    s.residual = 1.25e-15;
    s.stability = first > 0 ? model::Stability::Stable : model::Stability::Unstable;
    s.eigenvalues = {first, 0.5, 0.75, std::numeric_limits<double>::quiet_NaN()};
    s.roll_pitch_yaw_deg = {10.0, -20.0, 30.0};
    s.center_of_mass = model::Vec3(1.0 / 7.0, 2.0, 3.0);
    return s;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string item;
    std::istringstream in(s);
    while (std::getline(in, item, sep)) out.push_back(item);
    if (!s.empty() && s.back() == sep && sep != '\n') out.push_back("");  // a last empty field
    return out;
}

}  // namespace

TEST_CASE("solutions.csv has the exact header", "[io][writers]") {
    CHECK(io::solutions_csv_header() ==
          "id,x1,y1,z1,x2,y2,z2,x3,y3,z3,tau1,tau2,tau3,status,width,residual,"
          "x1_lo,x1_hi,y1_lo,y1_hi,z1_lo,z1_hi,x2_lo,x2_hi,y2_lo,y2_hi,z2_lo,z2_hi,"
          "x3_lo,x3_hi,y3_lo,y3_hi,z3_lo,z3_hi,tau1_lo,tau1_hi,tau2_lo,tau2_hi,tau3_lo,tau3_hi,"
          "stability,eig1,eig2,eig3,roll,pitch,yaw,gx,gy,gz,boundary,taut,slack1,slack2,slack3,eig4");
    std::ostringstream out;
    io::write_solutions_csv(out, {});
    CHECK(out.str() == io::solutions_csv_header() + "\n");
}

TEST_CASE("solutions.csv rows are sorted by point, numbered from 1, and round-trip", "[io][writers]") {
    const double third = 1.0 / 3.0;
    std::vector<model::ReportedSolution> in = {
        solution(2.0, 0.0, solve::SolutionStatus::Certified),
        solution(-1.0, 5.0, solve::SolutionStatus::Uncertain),
        solution(-1.0, third, solve::SolutionStatus::Certified),
    };
    in[1].boundary = "tau3>=0;x3>=4";
    std::ostringstream out;
    io::write_solutions_csv(out, in);
    const std::vector<std::string> lines = split(out.str(), '\n');
    REQUIRE(lines.size() == 4);
    const std::size_t columns = split(lines[0], ',').size();
    CHECK(columns == 1 + 12 + 3 + 24 + 16);
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        rows.push_back(split(lines[i], ','));
        CHECK(rows.back().size() == columns);
    }
    CHECK(rows[0][0] == "1");
    CHECK(rows[1][0] == "2");
    CHECK(rows[2][0] == "3");
    CHECK(std::strtod(rows[0][1].c_str(), nullptr) == -1.0);
    CHECK(std::strtod(rows[0][2].c_str(), nullptr) == third);  // 17 digits: exact
    CHECK(std::strtod(rows[1][2].c_str(), nullptr) == 5.0);
    CHECK(std::strtod(rows[2][1].c_str(), nullptr) == 2.0);
    CHECK(rows[0][13] == "certified");
    CHECK(rows[1][13] == "uncertain");
    CHECK(std::strtod(rows[0][15].c_str(), nullptr) == 1.25e-15);
    CHECK(std::strtod(rows[0][18].c_str(), nullptr) == in[2].enclosure[1].lo());
    CHECK(std::strtod(rows[0][39].c_str(), nullptr) == in[2].enclosure[11].hi());
    CHECK(rows[0][40] == "unstable");
    CHECK(rows[2][40] == "stable");
    CHECK(std::strtod(rows[0][41].c_str(), nullptr) == -1.0);
    CHECK(std::strtod(rows[0][43].c_str(), nullptr) == 0.75);
    CHECK(std::strtod(rows[0][45].c_str(), nullptr) == -20.0);
    CHECK(std::strtod(rows[0][47].c_str(), nullptr) == 1.0 / 7.0);
    CHECK(std::strtod(rows[0][49].c_str(), nullptr) == 3.0);
    CHECK(rows[0][50].empty());
    CHECK(rows[1][50] == "tau3>=0;x3>=4");

    io::sort_by_point(in);
    CHECK(in[0].point[1] == third);
    CHECK(in[2].point[0] == 2.0);
}

TEST_CASE("pending.csv lists boxes with lo/hi columns", "[io][writers]") {
    interval::Box b(2);
    b[0] = Interval(-1.5, 0.1);
    b[1] = Interval(2.0, 3.0);
    std::ostringstream out;
    io::write_pending_csv(out, {"x1", "tau1"}, {b, b});
    const std::vector<std::string> lines = split(out.str(), '\n');
    REQUIRE(lines.size() == 3);
    CHECK(lines[0] == "x1_lo,x1_hi,tau1_lo,tau1_hi");
    CHECK(lines[1] == "-1.5,0.10000000000000001,2,3");
}

TEST_CASE("summary.json has the schema's keys", "[io][writers]") {
    io::RunSummary run;
    run.names = {"x1", "y1"};
    run.searched_canonical = interval::Box(2);
    run.searched_canonical[0] = Interval(-1, 1);
    run.searched_canonical[1] = Interval(0, 2);
    run.requested = run.searched_canonical;
    run.certified = 5;
    run.boundary = 2;
    run.verified = 4;
    run.uncertain = 1;
    run.stats.boxes = 100;
    run.stats.bisections = 40;
    run.total_s = 1.5;
    run.solve_s = 1.25;
    run.config = {{"cables", {{"lengths", {1, 2, 3}}}}};
    const nlohmann::ordered_json p = io::provenance();
    const nlohmann::ordered_json j = io::summary_json(run, p);

    for (const char* key : {"schema", "status", "counts", "stats", "time", "domain", "config", "provenance"})
        CHECK(j.contains(key));
    CHECK(j["schema"] == 2);
    CHECK(j["csv_schema"] == 3);
    CHECK(j.begin().key() == "schema");
    CHECK(j["status"] == "complete");
    CHECK_FALSE(j.contains("pending"));
    CHECK(j["counts"]["solutions"] == 6);
    CHECK(j["counts"]["certified"] == 5);
    CHECK(j["counts"]["uncertain"] == 1);
    CHECK(j["counts"]["boundary"] == 2);
    CHECK(j["counts"]["verified"] == 4);
    for (const char* key : {"boxes", "bisections", "contractions", "newton_steps", "discarded"})
        CHECK(j["stats"].contains(key));
    CHECK(j["stats"]["boxes"] == 100);
    CHECK(j["time"]["total_s"] == 1.5);
    CHECK(j["time"]["solve_s"] == 1.25);
    CHECK(j["domain"]["searched_canonical"]["y1"] == nlohmann::ordered_json::array({0.0, 2.0}));
    CHECK(j["domain"]["requested"]["x1"] == nlohmann::ordered_json::array({-1.0, 1.0}));
    CHECK(j["config"]["cables"]["lengths"][2] == 3);
    for (const char* key : {"version", "git_commit", "compiler", "flags", "build_type", "host", "date"})
        CHECK(j["provenance"].contains(key));

    run.status = "incomplete";
    run.pending_boxes = 7;
    run.stopped_by = "max_boxes";
    const nlohmann::ordered_json k = io::summary_json(run, p);
    CHECK(k["status"] == "incomplete");
    CHECK(k["pending"]["boxes"] == 7);
    CHECK(k["pending"]["file"] == "pending.csv");
    CHECK(k["pending"]["stopped_by"] == "max_boxes");
}

TEST_CASE("provenance dates are UTC ISO 8601", "[io][writers]") {
    const auto epoch_plus = std::chrono::system_clock::time_point(std::chrono::seconds(86400 + 3661));
    CHECK(io::iso8601_utc(epoch_plus) == "1970-01-02T01:01:01Z");
    const std::string now = io::provenance()["date"];
    CHECK(std::regex_match(now, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
    CHECK(io::version_line().rfind("cdpr-dgp ", 0) == 0);
}
