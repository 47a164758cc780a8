#pragma once
// Another rank count, bisections-per-job or a resume splits the domain otherwise, so a root is
// found in other boxes: searching boxes of many sizes and random offsets around each certified
// root must give it back with the same point, residual and enclosure, bit for bit.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <random>
#include <vector>

#include "cdpr/solve/search.hpp"

namespace cdpr::test {

// Boxes x - r u1 .. x + r u2 per coordinate (r = size (1 + |x|), u in [0.05, 1) from the
// generator's bits in a fixed order), cut to the domain; returns how often a root came back.
inline int check_same_bits_around(const solve::System& sys, const std::vector<solve::Solution>& roots,
                                  std::initializer_list<double> sizes, int boxes_per_size, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    auto unit = [&] { return 0.05 + 0.95 * static_cast<double>(rng() >> 11) * 0x1p-53; };
    int found_again = 0;
    for (const auto& root : roots) {
        REQUIRE(root.status == solve::SolutionStatus::Certified);
        for (const double size : sizes)
            for (int k = 0; k < boxes_per_size; ++k) {
                interval::Box box(sys.num_vars());
                for (int i = 0; i < sys.num_vars(); ++i) {
                    const double x = root.point[i], r = size * (1.0 + std::fabs(x));
                    const double below = unit(), above = unit();
                    box[i] = interval::intersect(interval::Interval(x - r * below, x + r * above), sys.domain[i]);
                }
                solve::Search part(sys, {});
                for (const auto& f : part.run(box).solutions) {
                    if (!f.enclosure.intersects(root.enclosure)) continue;
                    ++found_again;
                    CHECK(f.point == root.point);
                    CHECK(f.residual == root.residual);
                    CHECK(f.enclosure.subset_of(f.unique_region));
                    for (int i = 0; i < sys.num_vars(); ++i) {
                        CHECK(f.enclosure[i].lo() == root.enclosure[i].lo());
                        CHECK(f.enclosure[i].hi() == root.enclosure[i].hi());
                    }
                }
            }
    }
    return found_again;
}

}  // namespace cdpr::test
