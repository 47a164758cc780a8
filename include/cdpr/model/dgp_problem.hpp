#pragma once
// One DGP instance ready to solve: the input moved into the canonical frame, the search domain
// (Sec. 4.2, with the user's overrides), the System of the chosen formulation, and the way back:
// R2 and R3 solutions are lifted to R1 solutions (lift()), then mapped to the input frame and
// those whose enclosure misses the requested domain dropped (report()).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "cdpr/model/canonical_robot.hpp"
#include "cdpr/model/formulation.hpp"
#include "cdpr/model/input_frame_check.hpp"
#include "cdpr/model/lift_to_r1.hpp"
#include "cdpr/model/pose_filter.hpp"
#include "cdpr/model/stability.hpp"
#include "cdpr/solve/search_options.hpp"
#include "cdpr/solve/solution.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::model {

inline constexpr int kUnknowns = 12;
extern const std::array<const char*, kUnknowns> kUnknownNames;  // x1 .. z3, tau1 .. tau3

struct ProblemSpec {
    Instance instance;
    Formulation formulation = Formulation::R1;  // the default: fastest on the robot population (docs/performance.md)
    R2Tensions r2_tensions = R2Tensions::Forces;  // R2: which rows of (10) give the tensions
    std::optional<double> tension_max;  // N; none: no cap (tensions in [0, +inf))
    // Bounds of any unknown in the input frame (pose) or in N (tensions), by index in kUnknownNames.
    std::array<std::optional<interval::Interval>, kUnknowns> domain;
    // Which equations HC4 (2B) and 3B shaving use, by name (equation_names of the formulation);
    // empty: the formulation's default (default_equations).
    std::vector<std::string> hc4_equations, shaving_equations;
    bool redundant_equations = false;  // add the formulation's redundant equations (HC4 only)
    PoseFilter pose_filter = PoseFilter::Equilibrium;  // R2, R3: the box filter (pose_filter.hpp)
    // The two-taut sub-problem of the full problem with this cable (0..2) slack, -1: all three
    // taut (the paper's problem). A sub-problem is always solved with R1 (formulation_r1.hpp:
    // its tension slot holds the slack variable), whatever `formulation` says.
    int slack_cable = -1;
};

// A solution in the input frame.
struct ReportedSolution {
    solve::SolutionStatus status;
    // Certified solutions only: the certificate was re-proved on the user's own numbers
    // (input_frame_check.hpp). A solution whose re-proof fails is reported uncertain instead.
    bool verified = false;
    std::array<double, kUnknowns> point;            // polished point, clamped into the requested box
    std::array<interval::Interval, kUnknowns> enclosure;
    // The bounds of the requested box (a coordinate bound, tau_i >= 0, tau_i <= tension_max) that
    // the enclosure straddles, e.g. "tau3>=0;x3>=4"; empty when the enclosure lies inside. A
    // certified solution with a boundary holds exactly one root of the equations, on or next to
    // the bound: whether it lies inside cannot be decided at this precision (or it lies on it).
    std::string boundary;
    double width;                                    // largest width of the enclosure
    double residual;                                 // largest |f| of the R1 equations at the point
    // Stability at the polished point and the eigenvalues of the reduced Hessian, ascending (N/m;
    // see stability.hpp for the scaling and the tolerance).
    Stability stability = Stability::Undecided;
    // All three taut: three eigenvalues (the fourth NaN); one cable slack: four.
    std::array<double, 4> eigenvalues{};
    // The slack cable (0..2) of a two-taut solution, -1 when all are taut; its tension is 0 and
    // slack_margin = rho_j - |b_j - A_j| >= 0 (m) at the point.
    int slack_cable = -1;
    double slack_margin = 0.0;
    // The platform's orientation, R with b_i = b_1 + R (B_i' - B_1') in the input frame, as
    // roll, pitch, yaw about the base frame's axes in degrees (platform_pose.hpp), and the
    // position of G in the input frame (m).
    std::array<double, 3> roll_pitch_yaw_deg{};
    Vec3 center_of_mass = Vec3::Zero();
};

class DgpProblem {
public:
    // Throws std::invalid_argument on degenerate input or an empty domain.
    explicit DgpProblem(const ProblemSpec& spec);
    // The box system() of DgpProblem(spec) searches, without building its equations (a few
    // microseconds, where building them takes a millisecond): what a batch checks for each of
    // its instances up front and starts each search from. Throws as the constructor does.
    static interval::Box start_box(const ProblemSpec& spec);

    // The system searched: R1's 12 unknowns, or R2's or R3's 9 pose unknowns.
    const solve::System& system() const { return system_; }
    const CanonicalRobot& canonical() const { return robot_; }
    const CanonicalFrame& frame() const { return frame_; }
    // The slack cable of a two-taut sub-problem (ProblemSpec::slack_cable), -1 when all are taut.
    int slack_cable() const { return spec_.slack_cable; }
    // The cap on every tension (N): search.tension_max, +inf when none was set.
    double tension_max() const { return tension_max_; }
    bool tension_capped() const { return std::isfinite(tension_max_); }
    // The box system() searches (canonical frame; the search starts from it), the same box over
    // all 12 unknowns (for R2 and R3 the tensions are those their filter admits) and the box
    // requested (input frame).
    const interval::Box& canonical_domain() const { return system_.domain; }
    const interval::Box& searched_domain() const { return r1_.domain; }
    const interval::Box& requested_domain() const { return requested_; }

    // The solutions of system() as R1 solutions (12 unknowns, R1's certificate), de-duplicated
    // and sorted: R1's as found, R2's and R3's lifted (lift_to_r1.hpp); then two certified ones
    // that are one root reached from two boxes are merged (solve::merge_duplicate_roots).
    // `options`: the search's.
    std::vector<solve::Solution> lift(const std::vector<solve::Solution>& found, const solve::SearchOptions& options) const;
    // The same, stoppable between pieces of work (lift_to_r1.hpp): nullopt when `stop` stopped it.
    std::optional<std::vector<solve::Solution>> lift_until(const std::vector<solve::Solution>& found,
                                                           const solve::SearchOptions& options, const LiftStop& stop) const;

    // Maps an R1 solution (canonical frame, from lift) to the input frame, re-proving a certified
    // one there on the user's numbers (its enclosure is then the box so proved); nullopt when its
    // enclosure there is disjoint from the requested domain (no root of it lies inside). One
    // that straddles a bound is reported with `boundary` set: membership is decided on the
    // enclosure, never on the rounded point.
    std::optional<ReportedSolution> report(const solve::Solution& s) const;

private:
    std::vector<double> representative_point(const solve::Solution& s, int slack) const;

    ProblemSpec spec_;
    CanonicalFrame frame_;
    CanonicalRobot robot_;
    double tension_max_;
    interval::Box requested_;
    solve::System system_;
    solve::System r1_;  // R2, R3: the R1 system the solutions are lifted to
    InputFrameCheck check_;
};

}  // namespace cdpr::model
