#pragma once
// R1 without a tension cap leaves a box with an unbounded tension where the tension filters cannot
// bound it from the pose (a wide pose box, or poses near one where the cables cannot hold the
// load); Krawczyk needs a bounded box, so only HC4 and the filters work there, and on the slowest
// robots of the population that was half of all boxes. The same box in homogeneous tensions
// w_i = tau_i / (1 + tau_1 + tau_2 + tau_3) (formulation_r1.hpp, build_r1h) is bounded: this
// runs the tension sweep, HC4 and one Krawczyk step there and maps the result back. Where w_0 =
// 1 - w_1 - w_2 - w_3 comes out bounded away from 0, every tension is bounded, and R1's own
// Newton runs on the box from then on.
//
// Sound: every R1 zero of the box maps into the w-box (w_i increases with tau_i and decreases
// with the other tensions, so its bounds come from the tension bounds', rounded outward), the
// contractors keep every zero of R1h there, which are R1's on w_0 > 0, and the way back,
// tau_i = w_i / (1 - sum w), increases with every w.
#include <cstdint>

#include "cdpr/interval/box.hpp"
#include "cdpr/model/canonical_robot.hpp"
#include "cdpr/solve/hc4_contractor.hpp"
#include "cdpr/solve/krawczyk.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::model {

class HomogeneousNewton {
public:
    // Measured on the population (seed 2, no cap): on boxes wider than this share of the pose
    // domain in some coordinate it costs more than it saves (docs/performance.md).
    static constexpr double kMaxRelativeWidth = 0.2;

    // `pose`: the pose domain searched (x1..z3, canonical frame).
    HomogeneousNewton(const CanonicalRobot& robot, const interval::Box& pose);
    HomogeneousNewton(const HomogeneousNewton&) = delete;  // hc4_ and newton_ point into r1h_'s tape

    // R1 layout (pose at 0..8, tensions in units of |load| at 9..11); narrows the box in place and
    // returns false when it holds no equilibrium. Boxes wider than kMaxRelativeWidth of the pose
    // domain are left as they are. Safe to call from several threads at once.
    bool contract(interval::Box& b) const;
    // Whether contract() works on the box: its pose within kMaxRelativeWidth of the domain.
    bool applies(const interval::Box& b) const;

private:
    CanonicalRobot robot_;
    solve::System r1h_;
    solve::Hc4Contractor hc4_;
    solve::Krawczyk newton_;  // the prototype of each thread's copy (its buffers are its state)
    double inverse_width_[9];
    std::uint64_t id_;  // which HomogeneousNewton a thread's copy belongs to
};

}  // namespace cdpr::model
