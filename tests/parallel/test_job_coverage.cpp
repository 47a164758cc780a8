// What a worker does with one job, without MPI: Search::run(box, N) on sub-boxes of Example 2's
// domain must lose no part of the box that may hold a solution, and the protocol messages must
// survive a Boost.Serialization round trip unchanged.
//  (a) the residual boxes are sub-boxes of the job box with pairwise disjoint interiors;
//  (b) a solution of Example 2 (found by the serial solver) whose enclosure lies in the job box
//      meets a residual box or the enclosure of a solution the job returned;
//  (c) finishing the residual boxes and merging their solutions with the job's gives exactly the
//      solutions of searching the job box to the end in one go.
#include <catch2/catch.hpp>

#include <algorithm>
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/archive/text_iarchive.hpp>
#include <boost/archive/text_oarchive.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>

#include "../model/paper_examples.hpp"
#include "cdpr/parallel/protocol.hpp"
#include "cdpr/parallel/rank_stats.hpp"
#include "cdpr/solve/search.hpp"
#include "cdpr/solve/solution_set.hpp"

using namespace cdpr;
using interval::Box;
using interval::Interval;

namespace {

const model::DgpProblem& example2() {
    static const model::DgpProblem p(test::paper_example(2));
    return p;
}

// Example 2's solutions in the canonical frame, from the serial solver.
const std::vector<solve::Solution>& example2_solutions() {
    static const std::vector<solve::Solution> all = [] {
        solve::Search search(example2().system(), {});
        const solve::SearchResult r = search.run(example2().canonical_domain());
        REQUIRE(r.residual.empty());
        return r.solutions;
    }();
    return all;
}

bool interiors_disjoint(const Box& a, const Box& b) {
    for (std::size_t i = 0; i < a.size(); ++i) {
        const Interval c = intersect(a[i], b[i]);
        if (c.is_empty() || c.width() == 0.0) return true;
    }
    return false;
}

// A random sub-box of `outer`: each side a random sub-interval of at least 1/20 of the width.
Box random_sub_box(const Box& outer, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Box b(outer.size());
    for (std::size_t i = 0; i < outer.size(); ++i) {
        const double w = outer[i].width(), len = w * (0.05 + 0.95 * u(rng) * u(rng));
        const double lo = outer[i].lo() + (w - len) * u(rng);
        b[i] = {lo, std::min(lo + len, outer[i].hi())};
    }
    return b;
}

// A random sub-box of `outer` that holds the box `inner` (itself inside outer).
Box random_box_around(const Box& inner, const Box& outer, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Box b(outer.size());
    for (std::size_t i = 0; i < outer.size(); ++i) {
        const double w = outer[i].width();
        const double lo = std::max(outer[i].lo(), inner[i].lo() - 0.3 * w * u(rng));
        const double hi = std::min(outer[i].hi(), inner[i].hi() + 0.3 * w * u(rng));
        b[i] = {lo, hi};
    }
    return b;
}

void check_residual_partition(const Box& job, const solve::SearchResult& r) {
    for (std::size_t k = 0; k < r.residual.size(); ++k) {
        INFO("residual box " << k << " of " << r.residual.size());
        CHECK(r.residual[k].size() == job.size());
        CHECK_FALSE(r.residual[k].is_empty());
        CHECK(r.residual[k].subset_of(job));
        for (std::size_t j = 0; j < k; ++j) {
            INFO("and residual box " << j);
            CHECK(interiors_disjoint(r.residual[k], r.residual[j]));
        }
    }
}

bool meets_what_is_left(const Box& e, const solve::SearchResult& r) {
    for (const Box& b : r.residual)
        if (b.intersects(e)) return true;
    for (const solve::Solution& s : r.solutions)
        if (s.enclosure.intersects(e)) return true;
    return false;
}

// (c): the job's solutions plus those of its residual boxes searched to the end are the
// solutions of the job box searched to the end.
void check_finish_gives_the_same(solve::Search& search, const Box& job, const solve::SearchResult& r) {
    const solve::SearchResult whole = search.run(job);
    REQUIRE(whole.residual.empty());
    solve::SolutionSet merged;
    merged.add(r.solutions);
    for (const Box& b : r.residual) {
        const solve::SearchResult rest = search.run(b);
        REQUIRE(rest.residual.empty());
        merged.add(rest.solutions);
    }
    const std::vector<solve::Solution> got = merged.sorted();
    REQUIRE(got.size() == whole.solutions.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
        INFO("solution " << k);
        CHECK(got[k].status == whole.solutions[k].status);
        CHECK(got[k].enclosure.intersects(whole.solutions[k].enclosure));
        for (std::size_t i = 0; i < got[k].point.size(); ++i)
            CHECK(got[k].point[i] == Approx(whole.solutions[k].point[i]).margin(1e-9));
    }
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_box(const Box& a, const Box& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!same_bits(a[i].lo(), b[i].lo()) || !same_bits(a[i].hi(), b[i].hi())) return false;
    return true;
}

bool same_solution(const solve::Solution& a, const solve::Solution& b) {
    if (a.status != b.status || !same_box(a.enclosure, b.enclosure) || !same_box(a.unique_region, b.unique_region) ||
        a.point.size() != b.point.size() || !same_bits(a.residual, b.residual))
        return false;
    for (std::size_t i = 0; i < a.point.size(); ++i)
        if (!same_bits(a.point[i], b.point[i])) return false;
    return true;
}

bool same_stats(const solve::SearchStats& a, const solve::SearchStats& b) {
    return a.boxes == b.boxes && a.bisections == b.bisections && a.contractions == b.contractions &&
           a.newton_steps == b.newton_steps && a.discarded == b.discarded && a.certified == b.certified &&
           a.uncertain == b.uncertain;
}

template <class OArchive, class IArchive, class T>
T round_trip(const T& value) {
    std::stringstream buffer;
    {
        OArchive out(buffer);
        out << value;
    }
    T back;
    IArchive in(buffer);
    in >> back;
    return back;
}

}  // namespace

TEST_CASE("the serial solver finds Example 2's 5 solutions, all certified", "[parallel]") {
    const auto& all = example2_solutions();
    REQUIRE(all.size() == 5);
    for (const auto& s : all) {
        CHECK(s.status == solve::SolutionStatus::Certified);
        CHECK(s.enclosure.subset_of(example2().canonical_domain()));
    }
}

TEST_CASE("a job's residual boxes are disjoint sub-boxes of its box and lose no solution", "[parallel]") {
    const model::DgpProblem& p = example2();
    const Box& domain = p.canonical_domain();
    const auto& known = example2_solutions();
    REQUIRE(known.size() == 5);
    solve::Search search(p.system(), {});
    std::mt19937_64 rng(4242);
    int held = 0, with_residual = 0;
    for (const std::uint64_t n : {1, 5, 50}) {
        for (int trial = 0; trial < 24; ++trial) {
            // Half the jobs anywhere in the domain, half around one of the known solutions.
            const bool around = trial % 2 == 1;
            const Box job = around ? random_box_around(known[(trial / 2) % known.size()].enclosure, domain, rng)
                                   : random_sub_box(domain, rng);
            INFO("N = " << n << ", trial " << trial);
            const solve::SearchResult r = search.run(job, n);
            CHECK(r.stats.bisections <= n);
            CHECK(r.residual.size() <= n + 1);
            with_residual += !r.residual.empty();
            check_residual_partition(job, r);
            for (std::size_t k = 0; k < known.size(); ++k) {
                if (!known[k].enclosure.subset_of(job)) continue;
                INFO("known solution " << k);
                ++held;
                CHECK(meets_what_is_left(known[k].enclosure, r));
            }
            if (trial < 4) check_finish_gives_the_same(search, job, r);
        }
    }
    INFO(held << " jobs held a known solution, " << with_residual << " of 72 left work");
    CHECK(held >= 36);           // every box built around a solution holds it
    CHECK(with_residual >= 16);  // many jobs end with work left, or (a) shows nothing
}

TEST_CASE("the whole domain split into jobs of N bisections gives the serial solutions", "[parallel]") {
    // The master's loop without MPI: a stack of boxes, each a job of N bisections.
    const model::DgpProblem& p = example2();
    const auto& known = example2_solutions();
    solve::Search search(p.system(), {});
    for (const std::uint64_t n : {5, 50}) {
        std::vector<Box> boxes{p.canonical_domain()};
        solve::SolutionSet found;
        std::uint64_t jobs = 0;
        while (!boxes.empty()) {
            const Box box = boxes.back();
            boxes.pop_back();
            if (found.covers(box)) continue;
            const solve::SearchResult r = search.run(box, n);
            check_residual_partition(box, r);
            found.add(r.solutions);
            for (auto it = r.residual.begin(); it != r.residual.end(); ++it) boxes.push_back(*it);
            ++jobs;
        }
        const auto got = found.sorted();
        INFO("N = " << n << ", " << jobs << " jobs");
        CHECK(jobs > 10);
        REQUIRE(got.size() == known.size());
        for (std::size_t k = 0; k < got.size(); ++k) {
            CHECK(got[k].status == known[k].status);
            for (std::size_t i = 0; i < got[k].point.size(); ++i)
                CHECK(got[k].point[i] == Approx(known[k].point[i]).margin(1e-9));
        }
    }
}

TEST_CASE("Job, Result and RankStats survive binary and text archives unchanged", "[parallel]") {
    const model::DgpProblem& p = example2();
    solve::Search search(p.system(), {});
    // Real residual boxes (a job on the whole domain) and real solutions (the serial ones).
    const auto& known = example2_solutions();
    const Box around = p.canonical_domain();
    solve::SearchResult r = search.run(around, 100);
    REQUIRE(r.residual.size() > 5);
    r.solutions.insert(r.solutions.end(), known.begin(), known.begin() + 2);

    parallel::Job job{17, 4, around, 1000, 0, 0};
    job.box[3] = {-0.0, 0.1};  // a signed zero must stay a signed zero
    const parallel::Job chunk{18, 8, {}, 1000, 12, 123456789012ULL};
    parallel::Result result{42, 4, {{r.residual, r.solutions, r.stats, {}}}, 0.125};
    // A chunk's second system with a worker's report (any text, a comma and a newline in it).
    result.parts.push_back({{}, {known.front()}, r.stats, "{\"files\": [\"0,1\\n\"]}\n"});
    auto& first = result.parts.front();
    solve::Solution uncertain;
    uncertain.status = solve::SolutionStatus::Uncertain;
    uncertain.enclosure = uncertain.unique_region = known[1].enclosure;
    uncertain.point = {1.0 / 3.0, -2.5e-300, 1e300};
    uncertain.residual = 6.02214076e-23;
    first.solutions.push_back(uncertain);
    REQUIRE(first.solutions.size() >= 3);
    parallel::RankStats stats{3, 11, 12345, 1.5, 0.25, 1.75, 12, 98765, 4321};

    SECTION("binary archives") {
        const auto j = round_trip<boost::archive::binary_oarchive, boost::archive::binary_iarchive>(job);
        CHECK(j.id == 17);
        CHECK(j.instance == 4);
        CHECK(j.budget == 1000);
        CHECK(same_box(j.box, job.box));
        CHECK(std::signbit(j.box[3].lo()));
        parallel::Job unbounded = job;  // a tension without a cap
        unbounded.box[11] = {0.0, std::numeric_limits<double>::infinity()};
        CHECK(same_box(round_trip<boost::archive::binary_oarchive, boost::archive::binary_iarchive>(unbounded).box, unbounded.box));
        const auto c = round_trip<boost::archive::binary_oarchive, boost::archive::binary_iarchive>(chunk);
        CHECK(c.searches == 12);
        CHECK(c.box.size() == 0);
        CHECK(c.boxes_left == 123456789012ULL);
        const auto back = round_trip<boost::archive::binary_oarchive, boost::archive::binary_iarchive>(result);
        CHECK(back.id == 42);
        CHECK(back.instance == 4);
        CHECK(same_bits(back.busy_s, 0.125));
        REQUIRE(back.parts.size() == 2);
        CHECK(back.parts[1].report == result.parts[1].report);
        CHECK(back.parts[0].report.empty());
        for (std::size_t p = 0; p < 2; ++p) {
            const parallel::Part &got = back.parts[p], &sent = result.parts[p];
            CHECK(same_stats(got.stats, sent.stats));
            REQUIRE(got.residual.size() == sent.residual.size());
            for (std::size_t k = 0; k < got.residual.size(); ++k) CHECK(same_box(got.residual[k], sent.residual[k]));
            REQUIRE(got.solutions.size() == sent.solutions.size());
            for (std::size_t k = 0; k < got.solutions.size(); ++k) CHECK(same_solution(got.solutions[k], sent.solutions[k]));
        }
        const auto s = round_trip<boost::archive::binary_oarchive, boost::archive::binary_iarchive>(stats);
        CHECK(s.rank == 3);
        CHECK(s.jobs == 11);
        CHECK(s.boxes == 12345);
        CHECK(s.busy_s == 1.5);
        CHECK(s.idle_s == 0.25);
        CHECK(s.cpu_s == 1.75);
        CHECK(s.messages_sent == 12);
        CHECK(s.bytes_sent == 98765);
        CHECK(s.max_rss_kb == 4321);
    }
    SECTION("text archives") {
        const auto j = round_trip<boost::archive::text_oarchive, boost::archive::text_iarchive>(job);
        CHECK(j.id == 17);
        CHECK(j.budget == 1000);
        CHECK(same_box(j.box, job.box));
        const auto back = round_trip<boost::archive::text_oarchive, boost::archive::text_iarchive>(result);
        CHECK(back.id == 42);
        REQUIRE(back.parts.size() == 2);
        CHECK(back.parts[1].report == result.parts[1].report);
        const parallel::Part& got = back.parts[0];
        CHECK(same_stats(got.stats, first.stats));
        REQUIRE(got.residual.size() == first.residual.size());
        for (std::size_t k = 0; k < got.residual.size(); ++k) CHECK(same_box(got.residual[k], first.residual[k]));
        REQUIRE(got.solutions.size() == first.solutions.size());
        for (std::size_t k = 0; k < got.solutions.size(); ++k) CHECK(same_solution(got.solutions[k], first.solutions[k]));
    }
    SECTION("an empty result (a job that found nothing and left nothing)") {
        const parallel::Result none{5, 0, {{}}, 0.0};
        const auto back = round_trip<boost::archive::binary_oarchive, boost::archive::binary_iarchive>(none);
        CHECK(back.id == 5);
        REQUIRE(back.parts.size() == 1);
        CHECK(back.parts[0].residual.empty());
        CHECK(back.parts[0].solutions.empty());
    }
}
