// Checkpoints: the file round-trips a search state exactly, refuses damaged or foreign files,
// and any state a periodic checkpoint saves (what a run killed at that moment leaves) resumes
// to exactly the solutions of an uninterrupted run.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

#include "../model/paper_examples.hpp"
#include "cdpr/parallel/checkpoint.hpp"
#include "cdpr/solve/serial_driver.hpp"

using namespace cdpr;
namespace fs = std::filesystem;

namespace {

const model::DgpProblem& example2() {
    static const model::DgpProblem p(test::paper_example(2));
    return p;
}

struct TempDir {
    fs::path path = fs::temp_directory_path() / ("cdpr-test-checkpoint-" + std::to_string(::getpid()));
    TempDir() { fs::create_directories(path); }
    ~TempDir() { fs::remove_all(path); }
};

bool same_box(const interval::Box& a, const interval::Box& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].lo() != b[i].lo() || a[i].hi() != b[i].hi()) return false;
    return true;
}

bool same_solutions(const std::vector<solve::Solution>& a, const std::vector<solve::Solution>& b, double tol) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k) {
        if (a[k].status != b[k].status) return false;
        for (std::size_t i = 0; i < a[k].point.size(); ++i)
            if (!(std::fabs(a[k].point[i] - b[k].point[i]) <= tol)) return false;
    }
    return true;
}

std::string read_bytes(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_bytes(const fs::path& f, const std::string& bytes) {
    std::ofstream(f, std::ios::binary) << bytes;
}

// Every state the serial driver would save with a checkpoint after each chunk.
std::vector<solve::DriveState> snapshots_of_a_full_run(solve::DriveResult& full) {
    std::vector<solve::DriveState> all;
    solve::DriveControl control;
    control.checkpoint_interval_s = 0.0;
    control.on_checkpoint = [&](std::size_t, const std::vector<solve::DriveState>& s) { all.push_back(s.at(0)); };
    solve::SerialDriver driver(example2().system(), {});
    full = driver.run({{example2().canonical_domain()}, {}, {}}, control);
    return all;
}

}  // namespace

TEST_CASE("a checkpoint file holds the search state exactly", "[parallel]") {
    TempDir dir;
    solve::DriveResult full;
    const std::vector<solve::DriveState> snaps = snapshots_of_a_full_run(full);
    REQUIRE(snaps.size() > 10);
    const solve::DriveState& mid = snaps[snaps.size() / 2];
    REQUIRE_FALSE(mid.boxes.empty());
    const fs::path file = dir.path / "sub" / "run.checkpoint";  // the folder is made
    const std::size_t bytes = parallel::write_checkpoint(file, {"{\"problem\":2}", "ex2.yaml", {mid, mid}});
    CHECK(bytes == fs::file_size(file));
    const parallel::Checkpoint back = parallel::read_checkpoint(file);
    CHECK(back.problem == "{\"problem\":2}");
    CHECK(back.config == "ex2.yaml");
    REQUIRE(back.states.size() == 2);
    const solve::DriveState& state = back.states[1];
    REQUIRE(state.boxes.size() == mid.boxes.size());
    for (std::size_t k = 0; k < mid.boxes.size(); ++k) CHECK(same_box(state.boxes[k], mid.boxes[k]));
    REQUIRE(state.solutions.size() == mid.solutions.size());
    for (std::size_t k = 0; k < mid.solutions.size(); ++k) {
        CHECK(same_box(state.solutions[k].enclosure, mid.solutions[k].enclosure));
        CHECK(same_box(state.solutions[k].unique_region, mid.solutions[k].unique_region));
        CHECK(state.solutions[k].point == mid.solutions[k].point);
    }
    CHECK(state.stats.boxes == mid.stats.boxes);
    CHECK(state.stats.certified == mid.stats.certified);
    // Nothing but the checkpoint is left in the folder (no temporary file).
    CHECK(std::distance(fs::directory_iterator(dir.path / "sub"), fs::directory_iterator()) == 1);
}

TEST_CASE("a damaged, truncated, foreign or missing checkpoint is refused", "[parallel]") {
    TempDir dir;
    const fs::path file = dir.path / "run.checkpoint";
    solve::DriveState state{{example2().canonical_domain()}, {}, {}};
    parallel::write_checkpoint(file, {"p", "c", {state}});
    const std::string good = read_bytes(file);
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 50; ++trial) {
        std::string bad = good;
        const std::size_t at = 22 + rng() % (bad.size() - 22);  // past the first line
        bad[at] = static_cast<char>(bad[at] ^ (1 + rng() % 255));
        write_bytes(file, bad);
        CHECK_THROWS_WITH(parallel::read_checkpoint(file), Catch::Contains("damaged"));
    }
    write_bytes(file, good.substr(0, good.size() / 2));
    CHECK_THROWS_WITH(parallel::read_checkpoint(file), Catch::Contains("damaged"));
    write_bytes(file, "robot:\n  base: []\n");
    CHECK_THROWS_WITH(parallel::read_checkpoint(file), Catch::Contains("not a cdpr-dgp checkpoint"));
    CHECK_THROWS_WITH(parallel::read_checkpoint(dir.path / "none"), Catch::Contains("no such file"));
    write_bytes(file, good);
    CHECK_NOTHROW(parallel::read_checkpoint(file));
    solve::DriveState both = state;  // begun and not begun at once: searched twice if accepted
    both.fresh = true;
    parallel::write_checkpoint(file, {"p", "c", {both}});
    CHECK_THROWS_WITH(parallel::read_checkpoint(file), Catch::Contains("a search not begun holds boxes"));
}

TEST_CASE("a checkpoint that cannot be written leaves the old one", "[parallel]") {
    TempDir dir;
    const fs::path blocker = dir.path / "file";
    write_bytes(blocker, "x");
    solve::DriveState state{{example2().canonical_domain()}, {}, {}};
    CHECK_THROWS_AS(parallel::write_checkpoint(blocker / "run.checkpoint", {"p", "c", {state}}), parallel::CheckpointError);
    const fs::path file = dir.path / "run.checkpoint";
    parallel::write_checkpoint(file, {"p", "c", {state}});
    fs::create_directory(dir.path / ("run.checkpoint.tmp-" + std::to_string(::getpid())));  // the temporary cannot be made
    CHECK_THROWS_AS(parallel::write_checkpoint(file, {"q", "c", {}}), parallel::CheckpointError);
    CHECK(parallel::read_checkpoint(file).problem == "p");
}

TEST_CASE("a run resumed from any checkpoint it saved ends with the uninterrupted run's solutions", "[parallel]") {
    TempDir dir;
    solve::DriveResult full;
    const std::vector<solve::DriveState> snaps = snapshots_of_a_full_run(full);
    REQUIRE(full.complete());
    REQUIRE(full.solutions.size() == 5);
    std::mt19937_64 rng(20261213);
    for (int trial = 0; trial < 6; ++trial) {
        const std::size_t k = rng() % snaps.size();
        INFO("resumed from checkpoint " << k << " of " << snaps.size());
        const fs::path file = dir.path / "run.checkpoint";
        parallel::write_checkpoint(file, {"p", "c", {snaps[k]}});
        solve::SerialDriver driver(example2().system(), {});
        const solve::DriveResult resumed = driver.run(parallel::read_checkpoint(file).states.at(0));
        CHECK(resumed.complete());
        CHECK(same_solutions(resumed.solutions, full.solutions, 1e-9));
        CHECK(resumed.stats.boxes >= snaps[k].stats.boxes);
    }
}

TEST_CASE("an interrupted serial run stops soon and keeps what it did not search", "[parallel]") {
    solve::DriveResult full;
    snapshots_of_a_full_run(full);
    int polls = 0;
    solve::DriveControl control;
    control.interrupted = [&] { return ++polls > 5; };
    solve::SerialDriver driver(example2().system(), {});
    const solve::DriveResult cut = driver.run({{example2().canonical_domain()}, {}, {}}, control);
    CHECK(cut.stopped_by == solve::StopReason::Interrupted);
    CHECK(polls == 6);
    REQUIRE_FALSE(cut.pending.empty());
    const solve::DriveResult rest = driver.run(cut.state());
    CHECK(rest.complete());
    CHECK(same_solutions(rest.solutions, full.solutions, 1e-9));
}

TEST_CASE("a batch stopped early saves the instances it did not reach as fresh, and resumes them", "[parallel]") {
    TempDir dir;
    solve::DriveResult full;
    snapshots_of_a_full_run(full);
    const solve::System& s = example2().system();
    solve::SerialDriver driver(std::vector<const solve::System*>{&s, &s, &s}, {});
    solve::DriveControl control;
    control.limits.max_boxes = full.stats.boxes + 100;  // into the second instance
    const solve::BatchResult cut = driver.run_batch({}, control);  // none given: none begun
    REQUIRE(cut.stopped_by == solve::StopReason::MaxBoxes);
    CHECK(cut.instances[0].complete());
    CHECK_FALSE(cut.instances[1].fresh);
    CHECK_FALSE(cut.instances[1].pending.empty());
    REQUIRE(cut.instances.size() == 2);  // the third, not begun, is not held
    CHECK(cut.size == 3);
    CHECK(cut.not_begun() == 1);
    const solve::DriveResult third = cut.instance(2);
    CHECK(third.fresh);
    CHECK(third.pending.empty());
    CHECK(third.pending_count() == 1);
    CHECK(third.stopped_by == solve::StopReason::MaxBoxes);
    CHECK(cut.pending() == cut.instances[1].pending.size() + 1);
    const fs::path file = dir.path / "batch.checkpoint";
    parallel::write_checkpoint(file, {"p", "c", cut.states(), 0, {}, cut.not_begun()});
    const parallel::Checkpoint read = parallel::read_checkpoint(file);
    const std::vector<solve::DriveState> back = read.states;
    REQUIRE(back.size() == 2);
    CHECK(read.not_begun == 1);
    CHECK_FALSE(back[0].fresh);
    CHECK_FALSE(back[1].fresh);
    const solve::BatchResult rest = driver.run_batch(back);
    REQUIRE(rest.complete());
    REQUIRE(rest.instances.size() == 3);
    for (const solve::DriveResult& r : rest.instances) CHECK(same_solutions(r.solutions, full.solutions, 1e-9));
    CHECK(rest.instances[2].stats.boxes == full.stats.boxes);  // searched from its whole domain
}

TEST_CASE("a checkpoint keeps a stream's record, and the unbegun searches at its end as a count", "[parallel]") {
    TempDir dir;
    solve::DriveResult full;
    const std::vector<solve::DriveState> snaps = snapshots_of_a_full_run(full);
    const solve::DriveState& mid = snaps[snaps.size() / 2];
    const fs::path file = dir.path / "stream.checkpoint";
    // 100,000 searches not begun after one begun and one fresh with a solution kept (not a tail).
    solve::DriveState kept_fresh = solve::DriveState::start();
    kept_fresh.solutions = mid.solutions;
    std::vector<solve::DriveState> states = {mid, kept_fresh};
    states.resize(100002, solve::DriveState::start());
    parallel::Checkpoint c{"p", "c", states, 12345, "{\"written\": 7}"};
    const std::size_t bytes = parallel::write_checkpoint(file, c);
    const std::size_t one = parallel::write_checkpoint(dir.path / "one.checkpoint", {"p", "c", {mid, kept_fresh}, 12345, c.output});
    CHECK(bytes < one + 64);  // the tail costs a count
    const parallel::Checkpoint back = parallel::read_checkpoint(file);
    CHECK(back.first == 12345);
    CHECK(back.output == "{\"written\": 7}");
    REQUIRE(back.states.size() == 2);  // the rest as a count
    CHECK(back.not_begun == 100000);
    CHECK(back.states[0].boxes.size() == mid.boxes.size());
    CHECK(back.states[1].fresh);
    CHECK(back.states[1].solutions.size() == mid.solutions.size());
}

TEST_CASE("the serial driver hands each finished instance over once, in order, and skips those handed over before",
          "[parallel]") {
    solve::DriveResult full;
    snapshots_of_a_full_run(full);
    const solve::System& s = example2().system();
    solve::SerialDriver driver(std::vector<const solve::System*>{&s, &s, &s, &s}, {});
    std::vector<std::size_t> order;
    solve::DriveControl control;
    control.on_finished = [&](std::size_t k, solve::DriveResult&& r) {
        order.push_back(k);
        CHECK(r.complete());
        CHECK(same_solutions(r.solutions, full.solutions, 1e-9));
    };
    control.limits.max_boxes = 2 * full.stats.boxes + 100;  // into the third instance
    const solve::BatchResult cut = driver.run_batch({}, control);  // none given: none begun
    CHECK(order == std::vector<std::size_t>{0, 1});
    CHECK(cut.first == 2);  // the two handed over are not held
    CHECK(cut.handed.boxes == 2 * full.stats.boxes);  // their counters are
    REQUIRE(cut.instances.size() == 1);  // the third, begun; the fourth not begun
    CHECK(cut.not_begun() == 1);
    // Resumed from the third: the first two are neither searched nor handed over again.
    control.limits = {};
    control.handed_over = cut.first;
    order.clear();
    const solve::BatchResult rest = driver.run_batch(cut.states(), control);
    CHECK(rest.complete());
    CHECK(order == std::vector<std::size_t>{2, 3});
    CHECK(rest.instances.empty());
    CHECK(rest.first == 4);
    CHECK(rest.stats().boxes == rest.handed.boxes);
    CHECK(rest.handed.boxes > full.stats.boxes + cut.instances[0].stats.boxes);  // the third's from before, and the fourth
}
