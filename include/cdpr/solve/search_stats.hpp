#pragma once
// Counters of one search (or the sum of several).
#include <cstdint>

namespace cdpr::solve {

struct SearchStats {
    std::uint64_t boxes = 0;          // boxes taken from the stack and processed
    std::uint64_t bisections = 0;
    std::uint64_t contractions = 0;   // contractor calls (HC4 rounds, Newton steps, shaving)
    std::uint64_t newton_steps = 0;
    std::uint64_t discarded = 0;      // boxes proved to hold no solution
    std::uint64_t beyond_cap = 0;     // of those, boxes discarded only because of a cap (FilterResult)
    std::uint64_t certified = 0;      // boxes proved to hold exactly one solution
    std::uint64_t uncertain = 0;      // boxes narrower than epsilon, not certified

    SearchStats& operator+=(const SearchStats& o) {
        boxes += o.boxes; bisections += o.bisections; contractions += o.contractions;
        newton_steps += o.newton_steps; discarded += o.discarded; beyond_cap += o.beyond_cap; certified += o.certified;
        uncertain += o.uncertain;
        return *this;
    }
    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar & boxes & bisections & contractions & newton_steps & discarded & beyond_cap & certified & uncertain;
    }
};

}  // namespace cdpr::solve
