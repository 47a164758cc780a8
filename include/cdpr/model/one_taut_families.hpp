#pragma once
// The equilibria of the full problem with one cable taut (search.slack_cables; docs/user-guide.md,
// "Slack cables"). Hanging on cable i alone, the cable and the load are the only forces on the
// platform, so they balance only along one line: b_i = A_i + rho_i L / |L| (the cable along the
// load), tau_i = |L|, and G on the line through b_i along L: beyond b_i by h = |G' - B_i'|
// (hanging) or before it (inverted). The platform may turn about that line by an angle theta: a
// one-parameter family. Each other cable k must be slack, |b_k - A_k| <= rho_k, which reads
// R_k cos(theta - beta_k) <= q_k: one arc of theta, all of it or none; the family is the
// intersection of the two, at most two arcs. With G' = B_i' (h = 0) the platform may take any
// orientation about b_i: a three-parameter family, reported as such.
//
// theta: the platform point B_k (k the first index other than i whose offset from the line is
// not 0) has its offset from the load line at the angle theta in the plane perpendicular to the
// load, measured from e1 counterclockwise about +L, where e1 is the projection of the base
// frame's axis least aligned with L (x, y, z in that order on ties), normalised.
//
// Every number derived from the input is an enclosure (interval arithmetic; acos and atan2 from
// interval/angles.hpp): an arc's ends are intervals that hold the exact ends. Where a decision
// cannot be made at this precision (an end enclosure overlapping another, or a slack condition
// that holds with equality at a tangency) the family is `uncertain`: it may hold more or less.
#include <array>
#include <vector>

#include "cdpr/interval/interval.hpp"
#include "cdpr/model/robot.hpp"

namespace cdpr::model {

struct ThetaArc {
    interval::Interval from, to;  // the arc runs counterclockwise from `from` to `to` (radians)
    bool full = false;            // the whole circle (then from = 0, to = 2 pi)
};

struct OneTautFamily {
    int cable = 0;             // 0..2, the taut one
    bool hanging = true;       // G beyond b_i along the load; false: inverted (G before b_i)
    bool free_rotation = false;  // G' = B_i': any orientation about b_i (no arcs)
    bool certified = true;     // every decision made at this precision (see above)
    std::vector<ThetaArc> arcs;  // where the other two cables are slack (empty: no equilibrium)
};

// Both kinds (hanging, inverted) for each cable; families with no arc are left out.
std::vector<OneTautFamily> one_taut_families(const Instance& instance);

// The platform points b1, b2, b3 (input frame) of family `f` at angle theta (double).
std::array<Vec3, 3> one_taut_pose(const Instance& instance, const OneTautFamily& f, double theta);

}  // namespace cdpr::model
