#pragma once
// Branches along a path of cable lengths (cables.batch.path): which certified equilibrium at one
// length triple continues into which at the next. Enclosures at different lengths never meet,
// so a link is proved, never guessed: a box X holding both enclosures is shown to hold exactly
// one root of the user's equations (input_frame_check.hpp, the solutions' taut set) for every
// length triple between the two, by Krawczyk's test with rho_i^2 and 1/rho_i as intervals. The
// roots in X then form a closed graph over the segment with one point per triple, so the root
// moves continuously (J regular all along) from the one to the other. X is grown from the hull
// of the two enclosures by epsilon-inflation. Where that fails, the segment is cut at its middle
// triple, the root there found near the middle of the two (Newton, then certified) and each half
// proved, down to kMaxLinkCuts levels; each half's triples reach a few doubles past the rounded
// middle, so the halves cover the straight segment. A link alone says nothing of the tensions
// between the two (the root may leave the searched set and come back); `stays` says when the
// proof's boxes show it does not.
//
// What the links prove beyond themselves, when both searches are complete and every solution of
// both triples is certified: a solution at the first triple with no link `vanishes` within the
// segment (leaves the searched set: a fold, a tension reaching 0 or its cap, a bound) if every
// solution at the second has a link from another one, since a branch through a regular root is
// unique and each of those is taken; likewise one at the second `appears`. Otherwise a solution
// without a link is `unmatched`: it may continue, the proof was not found.
#include <vector>

#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/model/robot.hpp"

namespace cdpr::model {

inline constexpr int kMaxLinkCuts = 4;  // a segment is cut into at most 2^4 pieces

struct SegmentLinks {
    std::vector<int> next;      // per solution of the first triple: the index at the second, or -1
    std::vector<int> previous;  // per solution of the second: the index at the first, or -1
    // Per solution of the first triple with a link: whether every box of its proof lies in
    // `searched` (its pose bounds and tensions; a slack cable's s_j >= 0), so the equilibrium
    // stays in the searched set all along the segment.
    std::vector<bool> stays;
};

// `from` and `to`: the robot at two consecutive length triples; `a`, `b`: their solutions (input
// frame); `searched`: the box searched (input frame, the all-taut problem's: pose bounds, tension
// bounds in N). Only certified solutions of one taut set are linked.
SegmentLinks link_segment(const Instance& from, const std::vector<ReportedSolution>& a, const Instance& to,
                          const std::vector<ReportedSolution>& b, const interval::Box& searched);

}  // namespace cdpr::model
