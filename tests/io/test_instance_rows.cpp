// An instance's rows as a worker sends them to the master: the text form gives back exactly
// what was made (any bytes in the rows, every double's bits), a damaged one is refused, and a
// lift that is stopped makes no rows.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "cdpr/io/config.hpp"
#include "cdpr/io/instance_rows.hpp"
#include "cdpr/io/problem_cache.hpp"
#include "cdpr/solve/serial_driver.hpp"

using namespace cdpr;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

io::InstanceRows random_rows(std::mt19937_64& rng) {
    io::InstanceRows r;
    std::uniform_int_distribution<std::size_t> count(0, 1000);
    std::uniform_int_distribution<int> byte(0, 255);
    const std::size_t files = rng() % 4;
    for (std::size_t f = 0; f < files; ++f) {
        std::string text(rng() % 300, '\0');
        for (char& c : text) c = static_cast<char>(byte(rng));  // newlines, commas, NULs
        r.files.push_back(text);
    }
    for (double& l : r.summary.lengths) {
        const std::uint64_t bits = rng();
        std::memcpy(&l, &bits, sizeof l);
        if (!std::isfinite(l)) l = std::ldexp(static_cast<double>(bits >> 12), -1074 + static_cast<int>(rng() % 2000));
    }
    r.summary.status = rng() % 2 ? "complete" : "interrupted";
    r.summary.certified = count(rng), r.summary.uncertain = count(rng), r.summary.boundary = count(rng);
    r.summary.verified = count(rng), r.summary.boxes = rng(), r.summary.pending_boxes = count(rng);
    for (std::size_t& t : r.summary.by_taut) t = count(rng);
    r.summary.family_arcs = count(rng);
    r.lift_boxes = rng();
    return r;
}

const std::string kMap = R"(robot:
  base: [[0, 0, 0], [10, 0, 0], [0, 12, 0]]
  platform: [[0, 0, 0], [9.899494936611665, 0, 0], [4.949747468305833, 4.949747468305833, 7]]
  center_of_mass: [4.949747468305833, 4.949747468305833, 0]
  load: [0, 0, 1]
cables:
  batch:
    lengths: [[5, 10, 9], [6, 10, 9]]
search:
  slack_cables: true
)";

}  // namespace

TEST_CASE("an instance's rows come back from their text form exactly", "[io]") {
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 300; ++trial) {
        const io::InstanceRows sent = random_rows(rng);
        const io::InstanceRows got = io::instance_rows_from_text(io::instance_rows_text(sent));
        REQUIRE(got.files == sent.files);
        for (std::size_t k = 0; k < 3; ++k) CHECK(same_bits(got.summary.lengths[k], sent.summary.lengths[k]));
        CHECK(got.summary.status == sent.summary.status);
        CHECK(got.summary.certified == sent.summary.certified);
        CHECK(got.summary.uncertain == sent.summary.uncertain);
        CHECK(got.summary.boundary == sent.summary.boundary);
        CHECK(got.summary.verified == sent.summary.verified);
        CHECK(got.summary.boxes == sent.summary.boxes);
        CHECK(got.summary.pending_boxes == sent.summary.pending_boxes);
        CHECK(got.summary.by_taut == sent.summary.by_taut);
        CHECK(got.summary.family_arcs == sent.summary.family_arcs);
        CHECK(got.lift_boxes == sent.lift_boxes);
    }
}

TEST_CASE("a damaged text of an instance's rows is refused", "[io]") {
    std::mt19937_64 rng(12);
    io::InstanceRows rows = random_rows(rng);
    rows.files = {"0,1,2\n", "a\n"};
    const std::string text = io::instance_rows_text(rows);
    CHECK_NOTHROW(io::instance_rows_from_text(text));
    CHECK_THROWS_AS(io::instance_rows_from_text(text.substr(0, text.size() - 1)), io::ConfigError);  // a byte short
    CHECK_THROWS_AS(io::instance_rows_from_text(text + "x"), io::ConfigError);                       // a byte more
    CHECK_THROWS_AS(io::instance_rows_from_text("rows2" + text.substr(5)), io::ConfigError);         // another format
    CHECK_THROWS_AS(io::instance_rows_from_text(text.substr(0, text.find('\n'))), io::ConfigError);  // no rows
    CHECK_THROWS_AS(io::instance_rows_from_text(""), io::ConfigError);
}

TEST_CASE("an instance's rows are made from its searches, and a stopped lift makes none", "[io]") {
    const io::Config config = io::load_config_text(kMap, "test");
    const io::ProblemCache problems(config);
    REQUIRE(config.problems_per_instance() == 4);
    solve::SerialDriver driver(problems, config.options);
    const solve::BatchResult all = driver.run_batch(std::vector<solve::DriveState>(problems.size(), solve::DriveState::start()), {});
    REQUIRE(all.complete());
    for (std::size_t instance = 0; instance < 2; ++instance) {
        std::vector<solve::DriveResult> searches(all.instances.begin() + 4 * instance, all.instances.begin() + 4 * instance + 4);
        std::size_t found = 0;
        for (const solve::DriveResult& r : searches) found += r.solutions.size();
        REQUIRE(found > 0);
        const std::optional<io::InstanceRows> rows = io::make_instance_rows(config, problems, instance, searches, {});
        REQUIRE(rows);
        REQUIRE(rows->files.size() == 3);  // solutions.csv, instances.csv, families.csv
        const std::size_t listed = rows->summary.certified + rows->summary.uncertain;
        CHECK(listed > 0);
        CHECK(listed <= found);  // a border equilibrium found by two taut sets is listed once
        std::size_t lines = 0;
        for (char c : rows->files[0]) lines += c == '\n';
        CHECK(lines == listed);
        CHECK(rows->files[1].rfind(std::to_string(instance) + ",", 0) == 0);
        CHECK(rows->summary.status == "complete");
        CHECK(rows->summary.lengths == config.lengths[instance]);
        const io::InstanceRows back = io::instance_rows_from_text(io::instance_rows_text(*rows));
        CHECK(back.files == rows->files);
        // Stopped at the lift's first poll: no rows (the master reports the instance itself).
        CHECK_FALSE(io::make_instance_rows(config, problems, instance, searches, [](std::uint64_t) { return true; }));
        // A stopped run's rows: nothing lifted, nothing listed.
        const std::optional<io::InstanceRows> unlifted = io::make_instance_rows(config, problems, instance, searches, {}, false);
        REQUIRE(unlifted);
        CHECK(unlifted->files[0].empty());
        CHECK(unlifted->summary.certified + unlifted->summary.uncertain == 0);
    }
}
