#pragma once
// The final check of every certified solution, on the user's own numbers. The search runs on a
// rounded copy of the problem (the canonical frame's rotation, A_i - A_1, |load| and the
// constants derived from them are floating-point results), so its certificate is for that copy.
// This check writes the R1 equations in the config's own frame, with the full load vector and
// interval enclosures of every constant derived from the config's values (|B_j' - B_i'|^2,
// rho_i^2, 1/rho_i, and alpha, beta, gamma of Eq. (8) by a verified 3x3 solve), and proves with
// Krawczyk's test (the interval Jacobian) that a box around the solution, mapped outward from the
// canonical frame and inflated a little where needed, holds exactly one root of them.
//
// Unknowns (input frame): b1, b2, b3 (m) and tau1..tau3 (N). Equations: |b_j - b_i|^2 =
// |B_j' - B_i'|^2 (5), |b_i - A_i|^2 = rho_i^2 (6), and the balance of the cable forces
// (tau_i / rho_i)(A_i - b_i) and the load L at g (Eq. 7), forces and moments about A_1.
#include <optional>

#include "cdpr/expr/tape.hpp"
#include "cdpr/interval/box.hpp"
#include "cdpr/model/robot.hpp"

namespace cdpr::model {

class InputFrameCheck {
public:
    // Throws std::invalid_argument when Eq. (8) cannot be solved with a proof (platform points
    // that are collinear to within rounding).
    // `slack` (0..2, -1: none): the two-taut sub-problem with that cable slack, as build_r1 writes
    // it (its tension slot holds s_j = rho_j^2 - |b_j - A_j|^2, its tension is 0).
    explicit InputFrameCheck(const Instance& instance, int slack = -1);
    // The equations for every length triple between those of `from` and `to` (the same robot):
    // rho_i^2 and 1/rho_i are the hulls of their enclosures at the two. A box it proves holds,
    // for each such triple, exactly one root.
    InputFrameCheck(const Instance& from, const Instance& to, int slack = -1);

    // A box in the input frame (12 unknowns) proved to hold exactly one root of the user's
    // equations, found from `enclosure` (the solution mapped from the canonical frame), tightened
    // by Krawczyk steps; nullopt when no proof was found.
    std::optional<interval::Box> verify(const interval::Box& enclosure) const;

    // Krawczyk's test on the box as given: exactly one root in it (for every length triple of a
    // segment's check).
    bool proves_unique(const interval::Box& box) const;
    // The same on boxes grown from `start` by epsilon-inflation (each the hull of `start` and the
    // last one's Krawczyk image, widened by a tenth): the first of them proved to hold exactly one
    // root (it holds `start`), or nothing.
    std::optional<interval::Box> proves_unique_around(const interval::Box& start) const;

    const expr::Tape& tape() const { return tape_; }

private:
    expr::Tape tape_;
};

}  // namespace cdpr::model
