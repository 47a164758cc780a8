#pragma once
// R2 and R3 search the pose alone, and their equations also vanish at poses that are no
// equilibrium. lift_to_r1 turns their solutions into R1 solutions (pose and tensions, the R1
// system's certificate), so that every formulation reports the same thing, de-duplicated:
// - the sound 12-box of a pose solution is its enclosure times the tensions in range that some
//   pose of it can balance (enclose_tensions); when there are none it holds no equilibrium;
// - a certified pose root: the tensions are recovered in double (recover_tensions), the point is
//   Newton-polished on R1, and when all twelve R1 residuals are small there, the R1 search on a
//   small box around it gives R1's Krawczyk certificate (and inflates its unique region); it is
//   taken only when its pose enclosure lies in the pose root's unique region (Newton may have
//   converged to a neighbouring root);
// - otherwise (an uncertain box, a root whose point is no equilibrium, no certificate): the R1
//   search on the sound 12-box, which proves a spurious root's box empty, certifies, or leaves
//   uncertain boxes. Either way nothing is reported that R1 did not confirm.
// Two pose solutions that lift to the same R1 solution are reported once (SolutionSet).
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "cdpr/model/canonical_robot.hpp"
#include "cdpr/solve/search_options.hpp"
#include "cdpr/solve/solution.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::model {

// Called between pieces of the lift's work (at most kLiftChunk bisections) with the boxes its R1
// searches have processed so far; true stops the lift (a limit or a signal).
using LiftStop = std::function<bool(std::uint64_t boxes)>;
inline constexpr std::uint64_t kLiftChunk = 1000;

// `r1`: the R1 system of the same robot (its domain bounds the tensions); `options`: those of
// the search (epsilon decides when an R1 box is left uncertain). nullopt when `stop` (may be
// empty) stopped it.
std::optional<std::vector<solve::Solution>> lift_to_r1(const std::vector<solve::Solution>& pose_solutions,
                                                       const CanonicalRobot& robot, const solve::System& r1,
                                                       const solve::SearchOptions& options, const LiftStop& stop = {});

}  // namespace cdpr::model
