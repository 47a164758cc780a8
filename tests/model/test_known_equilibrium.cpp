// Property test: random robots built around a known equilibrium. Pick a pose and positive
// tensions whose cable wrench is a pure force (zero pitch), put G on its line of action, take the
// load equal and opposite and the cable lengths from the pose: the solver must return that pose.
// It cannot know the other equilibria; it checks that this one is never lost. Each case has a
// time cap; a capped run must still hold the pose in a found solution or an unexplored box.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <random>

#include "cdpr/solve/serial_driver.hpp"
#include "known_equilibrium.hpp"

using namespace cdpr;

TEST_CASE("random robots with a known equilibrium: the solver returns it", "[model][property]") {
    std::mt19937_64 rng(1788);
    int found_certified = 0, cases = 0;
    for (int attempts = 0; cases < 6; ++attempts) {
        REQUIRE(attempts < 10000);  // the generator accepts about one draw in four
        const auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        ++cases;
        const model::DgpProblem p(known->spec);
        solve::SerialDriver driver(p.system(), {});
        solve::DriveControl control;
        control.limits.max_time_s = 8.0;
        const auto r = driver.run({{p.canonical_domain()}, {}, {}}, control);
        bool held = false;
        for (const auto& s : r.solutions) {
            const auto rep = p.report(s);
            if (!rep) continue;
            // Every certified solution is re-proved on the user's numbers (input_frame_check.hpp).
            if (s.status == solve::SolutionStatus::Certified) CHECK(rep->verified);
            CHECK(rep->verified == (rep->status == solve::SolutionStatus::Certified));
            bool same = true;
            for (int i = 0; i < 12; ++i) same = same && std::fabs(rep->point[i] - known->pose[i]) < 1e-6;
            if (same) {
                held = true;
                found_certified += s.status == solve::SolutionStatus::Certified;
            }
        }
        // Capped: the pose must lie in a box that is still to be searched (canonical frame).
        const auto canonical = test::to_canonical(p, known->pose);
        for (const auto& b : r.pending) held = held || b.contains(canonical);
        INFO("case " << cases << ": complete " << r.complete() << ", " << r.solutions.size() << " solutions, "
                     << r.stats.boxes << " boxes");
        CHECK(held);
    }
    CHECK(found_certified >= 3);  // most cases finish within the cap
}

TEST_CASE("with 3B shaving and no tension cap the solver returns the known equilibrium", "[model][property]") {
    // The shaving once cut slices off the unbounded end of a tension: its bounds became NaN and
    // the whole domain was discarded at the first box.
    std::mt19937_64 rng(2412);
    solve::SearchOptions options;
    options.shaving = true;
    int cases = 0, found = 0;
    for (int attempts = 0; cases < 4; ++attempts) {
        REQUIRE(attempts < 10000);
        auto known = test::random_known_equilibrium(rng);
        if (!known) continue;
        known->spec.tension_max.reset();
        ++cases;
        const model::DgpProblem p(known->spec);
        solve::SerialDriver driver(p.system(), options);
        solve::DriveControl control;
        control.limits.max_boxes = 50000;  // not a time: the same runs under the sanitizers
        const auto r = driver.run({{p.canonical_domain()}, {}, {}}, control);
        const auto canonical = test::to_canonical(p, known->pose);
        bool held = false;
        for (const auto& s : r.solutions) {
            bool close = true;
            for (int i = 0; i < 12; ++i) close = close && std::fabs(s.point[i] - canonical[i]) < 1e-6;
            held = held || close || s.enclosure.contains(canonical);
        }
        for (const auto& b : r.pending) held = held || b.contains(canonical);
        INFO("case " << cases << ": complete " << r.complete() << ", " << r.solutions.size() << " solutions, "
                     << r.stats.boxes << " boxes");
        CHECK(held);
        found += r.complete() && held;
    }
    CHECK(found == cases);  // each takes a few thousand boxes
}
