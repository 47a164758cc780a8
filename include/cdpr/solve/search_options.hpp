#pragma once
// The tunable parts of the search. hc4_ratio and fixpoint_ratio: of the settings fastest on the
// robot population (their times tie within the noise; docs/performance.md, "Choosing the
// defaults"), the one with the fewest boxes. newton_iterations, the bisector and shaving were
// chosen on the paper's examples and checked on the population; epsilon is the user's
// resolution, and shaving_delta matters only with shaving.
#include <cstdint>
#include <string>

namespace cdpr::solve {

enum class Bisector { LargestFirst, Smear };

struct SearchOptions {
    double epsilon = 1e-3;          // boxes narrower than this in every variable stop splitting
    bool shaving = false;           // run 3B shaving (filter F2) once per box before bisecting
    double shaving_delta = 1e-2;    // the first slice width of 3B (doubled after each success)
    double hc4_ratio = 0.3;         // repeat HC4 while some variable shrinks by more than this
    double fixpoint_ratio = 0.7;    // repeat HC4 -> Newton while the box shrinks below this
    int newton_iterations = 8;      // at most this many Krawczyk steps per round
    Bisector bisector = Bisector::LargestFirst;
};

const char* to_string(Bisector b);
bool parse_bisector(const std::string& s, Bisector& out);

}  // namespace cdpr::solve
