#include "cdpr/model/dgp_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "cdpr/interval/fp_state.hpp"
#include "cdpr/interval/tight_ops.hpp"
#include "cdpr/model/filter_hc4_ratio.hpp"
#include "cdpr/model/formulation_r1.hpp"
#include "cdpr/model/homogeneous_newton.hpp"
#include "cdpr/model/lift_to_r1.hpp"
#include "cdpr/model/platform_pose.hpp"
#include "cdpr/model/pose_filter.hpp"
#include "cdpr/model/tension_direction_filter.hpp"
#include "cdpr/model/tension_filter.hpp"
#include "cdpr/model/tension_recovery.hpp"
#include "cdpr/solve/hc4_contractor.hpp"
#include "cdpr/solve/krawczyk.hpp"
#include "cdpr/solve/newton_polish.hpp"
#include "cdpr/solve/solution_set.hpp"

namespace cdpr::model {

using interval::Box;
using interval::Interval;

const std::array<const char*, kUnknowns> kUnknownNames = {"x1", "y1", "z1", "x2", "y2", "z2",
                                                          "x3", "y3", "z3", "tau1", "tau2", "tau3"};

namespace {

const Instance& validated(const Instance& in) {
    validate(in);
    return in;
}

// The axis-aligned box of the sphere of radius rho around a (Sec. 4.2).
std::array<Interval, 3> sphere_box(const Vec3& a, double rho) {
    std::array<Interval, 3> b;
    for (int k = 0; k < 3; ++k) b[k] = {interval::tight_sub(a(k), rho).lo(), interval::tight_add(a(k), rho).hi()};
    return b;
}

// "x3>=4", appended to a ';'-separated list; the bound as the shortest text that reads back exactly.
void append_bound(std::string& list, const char* name, const char* relation, double bound) {
    char text[32];
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, bound);
        if (std::strtod(text, nullptr) == bound) break;
    }
    if (!list.empty()) list += ';';
    list += std::string(name) + relation + text;
}

// Equation names to tape indices; the message names the config key, for the line number.
std::vector<int> equation_indices(const std::vector<std::string>& wanted, const ProblemSpec& spec, const char* key) {
    const Formulation f = spec.formulation;
    const bool redundant = spec.redundant_equations;
    const std::vector<std::string> names = equation_names(f, redundant, spec.r2_tensions);
    std::vector<int> out;
    for (const std::string& w : wanted) {
        const auto it = std::find(names.begin(), names.end(), w);
        if (it == names.end()) {
            std::string valid, extra;
            for (const std::string& n : names) valid += (valid.empty() ? "" : " ") + n;
            const std::vector<std::string> all = equation_names(f, true, spec.r2_tensions);
            for (auto e = all.begin() + static_cast<long>(equation_names(f, false, spec.r2_tensions).size()); e != all.end(); ++e)
                extra += (extra.empty() ? "" : " ") + *e;
            throw std::invalid_argument(std::string(key) + ": unknown equation '" + w + "' for formulation " + to_string(f) +
                                        "; valid: " + valid +
                                        (redundant ? "" : " (" + extra + " need solver.redundant_equations: true)"));
        }
        out.push_back(static_cast<int>(it - names.begin()));
    }
    return out;
}

// R1 without a cap, on a box whose tensions nothing bounds (a wide pose box, or near a singular
// pose): R3's equations (5), (6), (15)-(17), which hold at every equilibrium whatever its
// tensions, by HC4 on the pose. (Krawczyk on them would converge onto R3's spurious roots, where
// the tension system is singular: measured, it cost certificates.)
class UnboundedTensionMinors {
public:
    UnboundedTensionMinors(const CanonicalRobot& robot, const Box& pose, R2Tensions t)
        : r3_(build_system(Formulation::R3, robot, pose, false, t)),
          hc4_(r3_.tape, {0, 1, 2, 3, 4, 5, 6, 7, 8}, kFilterHc4Ratio) {}
    UnboundedTensionMinors(const UnboundedTensionMinors&) = delete;  // hc4_ points into r3_'s tape
    bool contract(Box& b) const {
        thread_local expr::Workspace w;  // one per thread: shared by copies of the filter
        if (w.v.size() != static_cast<std::size_t>(r3_.tape.num_nodes())) r3_.tape.prepare(w);
        Box pose(9);
        for (int i = 0; i < 9; ++i) pose[i] = b[i];
        int rounds = 0;
        if (!hc4_.contract(pose, w, rounds)) return false;
        for (int i = 0; i < 9; ++i) b[i] = pose[i];
        return true;
    }

private:
    solve::System r3_;
    solve::Hc4Contractor hc4_;
};

}  // namespace

namespace {

// The requested box (input frame) and the canonical one (12 unknowns) of a problem; throws on an
// empty one. Cheap: no equations are built.
std::pair<Box, Box> problem_boxes(const ProblemSpec& spec, const CanonicalFrame& frame, const CanonicalRobot& robot) {
    const interval::ScopedFpState fp;  // the domain's enclosures below
    const Instance& in = spec.instance;
    // No cap by default: the tensions are searched in [0, +inf) (tension_filter.hpp bounds them
    // from the pose where it can).
    const double tension_max = spec.tension_max.value_or(std::numeric_limits<double>::infinity());
    if (spec.tension_max && (!(*spec.tension_max > 0.0) || !std::isfinite(*spec.tension_max)))
        throw std::invalid_argument("search.tension_max must be a finite number > 0");
    Box requested(kUnknowns), canonical(kUnknowns);
    for (int i = 0; i < 3; ++i) {
        std::array<Interval, 3> asked = sphere_box(in.robot.base[i], in.lengths[i]);
        for (int k = 0; k < 3; ++k)
            if (spec.domain[3 * i + k]) asked[k] = *spec.domain[3 * i + k];
        const std::array<Interval, 3> around = frame.box_to_canonical(asked);
        const std::array<Interval, 3> sphere = sphere_box(robot.a[i], in.lengths[i]);
        for (int k = 0; k < 3; ++k) {
            requested[3 * i + k] = asked[k];
            canonical[3 * i + k] = interval::intersect(sphere[k], around[k]);
        }
    }
    // The canonical tensions are in units of |load| (canonical_robot.hpp).
    const double Q = robot.load_newtons;
    for (int i = 9; i < 12; ++i) {
        requested[i] = spec.domain[i].value_or(Interval(0.0, tension_max));
        canonical[i] = {interval::tight_div(requested[i].lo(), Q).lo(), interval::tight_div(requested[i].hi(), Q).hi()};
    }
    const int slack = spec.slack_cable;
    if (slack < -1 || slack > 2) throw std::invalid_argument("the slack cable must be 1, 2 or 3");
    if (slack >= 0)  // its slot: s = rho^2 - |b - a|^2 in [0, rho^2] (m^2, no load units)
        requested[9 + slack] = canonical[9 + slack] = Interval(0.0, robot.exact.rho2[slack].hi());
    for (int i = 0; i < kUnknowns; ++i)
        if (requested[i].is_empty() || canonical[i].is_empty())
            throw std::invalid_argument(std::string("search.domain.") + kUnknownNames[i] +
                                        ": the bounds leave nothing to search (lower > upper, or outside the reach of the cable)");
    return {requested, canonical};
}

// The box the problem's system searches: R1's 12 unknowns, or the 9 pose unknowns of R2 and R3.
Box searched_box(const ProblemSpec& spec, const Box& canonical) {
    if (spec.formulation == Formulation::R1 || spec.slack_cable >= 0) return canonical;
    Box pose(9);
    for (int i = 0; i < 9; ++i) pose[i] = canonical[i];
    return pose;
}

}  // namespace

Box DgpProblem::start_box(const ProblemSpec& spec) {
    const CanonicalFrame frame(validated(spec.instance).robot);
    return searched_box(spec, problem_boxes(spec, frame, CanonicalRobot::from(spec.instance, frame)).second);
}

DgpProblem::DgpProblem(const ProblemSpec& spec)
    : spec_(spec),
      frame_(validated(spec.instance).robot),
      robot_(CanonicalRobot::from(spec.instance, frame_)),
      check_(spec.instance, spec.slack_cable) {
    const interval::ScopedFpState fp;
    tension_max_ = spec.tension_max.value_or(std::numeric_limits<double>::infinity());
    Box canonical;
    std::tie(requested_, canonical) = problem_boxes(spec, frame_, robot_);
    const int slack = spec.slack_cable;
    if (slack >= 0) spec_.formulation = Formulation::R1;
    r1_ = build_r1(robot_, canonical, false, slack);
    const std::array<double, 3> cap{canonical[9].hi(), canonical[10].hi(), canonical[11].hi()};
    if (slack >= 0) {
        // The two taut tensions (tension_filter.hpp); where they stay unbounded, the directions
        // of the two (tension_direction_filter.hpp, the slack one's 0). R3's minors hold for
        // three taut cables only: not used here.
        r1_.box_filter = [robot = robot_, cap, slack, directions = TensionDirectionFilter(robot_)](Box& b) {
            const solve::FilterResult f = contract_two_tensions(robot, b, cap, slack);
            if (f != solve::FilterResult::Kept || b.bounded()) return f;
            return directions.contract(b, slack) ? f : solve::FilterResult::Empty;
        };
    }
    Box pose_domain(9);
    for (int i = 0; i < 9; ++i) pose_domain[i] = canonical[i];
    auto minors = std::make_shared<const UnboundedTensionMinors>(robot_, pose_domain, spec.r2_tensions);
    // Only boxes with an unbounded tension need it (it builds a tape; a capped problem's
    // tensions are always bounded).
    std::shared_ptr<const HomogeneousNewton> homogeneous;
    if (slack < 0 && !(std::isfinite(cap[0]) && std::isfinite(cap[1]) && std::isfinite(cap[2])))
        homogeneous = std::make_shared<const HomogeneousNewton>(robot_, pose_domain);
    if (slack < 0) r1_.box_filter = [robot = robot_, cap, directions = TensionDirectionFilter(robot_), minors, homogeneous](Box& b) {
        const solve::FilterResult f = contract_tensions(robot, b, cap);
        if (f != solve::FilterResult::Kept || b.bounded()) return f;
        // Tensions still unbounded (no cap): what holds at an equilibrium with any tensions; then,
        // on a narrow enough pose box, Newton in bounded tensions (homogeneous_newton.hpp).
        if (!directions.contract(b) || !minors->contract(b)) return solve::FilterResult::Empty;
        if (homogeneous && !homogeneous->contract(b)) return solve::FilterResult::Empty;
        return f;
    };
    const Formulation f = spec_.formulation;
    if (f == Formulation::R1) {
        system_ = build_r1(robot_, canonical, spec.redundant_equations && slack < 0, slack);
        system_.box_filter = r1_.box_filter;
    } else {
        // The pose unknowns only; the tensions enter through the filter, over the same range as R1's.
        system_ = build_system(f, robot_, searched_box(spec_, canonical), spec.redundant_equations, spec.r2_tensions);
        system_.box_filter = PoseBoxFilter(robot_, {canonical[9], canonical[10], canonical[11]}, spec.pose_filter,
                                           f == Formulation::R2 && spec.r2_tensions == R2Tensions::Forces);
    }
    const std::vector<std::string>& hc4 =
        spec.hc4_equations.empty() ? default_hc4_equations(f, spec.redundant_equations, spec.r2_tensions) : spec.hc4_equations;
    system_.hc4_equations = equation_indices(hc4, spec_, "solver.hc4_equations");
    system_.shaving_equations = equation_indices(spec.shaving_equations, spec_, "solver.shaving_equations");
}

std::vector<solve::Solution> DgpProblem::lift(const std::vector<solve::Solution>& found,
                                              const solve::SearchOptions& options) const {
    return *lift_until(found, options, {});
}

std::optional<std::vector<solve::Solution>> DgpProblem::lift_until(const std::vector<solve::Solution>& found,
                                                                   const solve::SearchOptions& options,
                                                                   const LiftStop& stop) const {
    const interval::ScopedFpState fp;
    std::optional<std::vector<solve::Solution>> r1 =
        spec_.formulation == Formulation::R1 ? found : lift_to_r1(found, robot_, r1_, options, stop);
    if (!r1) return std::nullopt;
    solve::Krawczyk krawczyk(r1_.tape);
    expr::Workspace w;
    r1_.tape.prepare(w);
    return solve::merge_duplicate_roots(std::move(*r1), [&](const Box& b) { return krawczyk.proves_unique(b, w); });
}

// The point reported for a solution: its own, except where an uncertain box's tension is
// unbounded (no cap, a pose the tension filter cannot bound, near a singular one), whose
// midpoint is +inf. There the least-squares tensions at the box's pose (tension_recovery.hpp),
// clamped into the enclosure, stand for it: a finite point whose residual says how far it is
// from an equilibrium. With a slack cable (or when the recovery is not finite) the enclosure's
// lower bound does.
std::vector<double> DgpProblem::representative_point(const solve::Solution& s, int slack) const {
    std::vector<double> point = s.point;
    bool unbounded = false;
    for (int i = 9; i < 12; ++i) unbounded = unbounded || !std::isfinite(point[i]);
    if (!unbounded) return point;
    const std::array<double, 3> tau = slack < 0 ? recover_tensions(robot_, point.data()) : std::array<double, 3>{};
    const bool recovered = slack < 0 && std::isfinite(tau[0]) && std::isfinite(tau[1]) && std::isfinite(tau[2]);
    for (int i = 9; i < 12; ++i) {
        if (std::isfinite(point[i])) continue;
        const Interval& e = s.enclosure[i];
        point[i] = recovered ? std::clamp(tau[i - 9], e.lo(), e.hi()) : e.lo();
    }
    return point;
}

std::optional<ReportedSolution> DgpProblem::report(const solve::Solution& s) const {
    if (s.point.size() != kUnknowns) throw std::logic_error("DgpProblem::report needs an R1 solution (see lift)");
    const interval::ScopedFpState fp;
    ReportedSolution r;
    r.status = s.status;
    const int slack = spec_.slack_cable;
    const std::vector<double> point = representative_point(s, slack);
    for (int i = 0; i < 3; ++i) {
        const Vec3 p = frame_.to_input(Vec3(point[3 * i], point[3 * i + 1], point[3 * i + 2]));
        const auto e = frame_.box_to_input({s.enclosure[3 * i], s.enclosure[3 * i + 1], s.enclosure[3 * i + 2]});
        for (int k = 0; k < 3; ++k) {
            r.point[3 * i + k] = p(k);
            r.enclosure[3 * i + k] = e[k];
        }
    }
    const double Q = robot_.load_newtons;  // canonical tensions are in units of |load|
    for (int i = 9; i < 12; ++i) {
        if (i == 9 + slack) {  // the slack variable s_j (m^2), the same in both frames
            r.point[i] = point[i];
            r.enclosure[i] = s.enclosure[i];
            continue;
        }
        r.point[i] = point[i] * Q;
        r.enclosure[i] = {interval::tight_mul(s.enclosure[i].lo(), Q).lo(), interval::tight_mul(s.enclosure[i].hi(), Q).hi()};
    }
    if (r.status == solve::SolutionStatus::Certified) {
        Box mapped(kUnknowns);
        for (int i = 0; i < kUnknowns; ++i) mapped[i] = r.enclosure[i];
        if (const std::optional<Box> proved = check_.verify(mapped)) {
            r.verified = true;
            for (int i = 0; i < kUnknowns; ++i) {
                r.enclosure[i] = (*proved)[i];
                r.point[i] = std::clamp(r.point[i], r.enclosure[i].lo(), r.enclosure[i].hi());
            }
        } else {
            r.status = solve::SolutionStatus::Uncertain;
        }
    }
    r.width = 0.0;
    for (const Interval& e : r.enclosure) r.width = std::max(r.width, e.width());
    const auto f = r1_residuals(robot_, point.data(), slack);
    r.residual = solve::max_magnitude(f.data(), f.size());

    const std::string slack_name = "slack" + std::to_string(slack + 1);
    for (int i = 0; i < kUnknowns; ++i) {
        const Interval& asked = requested_[i];
        const Interval& e = r.enclosure[i];
        if (interval::intersect(asked, e).is_empty()) return std::nullopt;
        // The slack variable's bound s >= 0 is the slack cable's |b - A| <= rho: "slack3>=0".
        const char* name = i == 9 + slack ? slack_name.c_str() : kUnknownNames[i];
        if (e.lo() < asked.lo()) append_bound(r.boundary, name, ">=", i == 9 + slack ? 0.0 : asked.lo());
        if (e.hi() > asked.hi() && i != 9 + slack) append_bound(r.boundary, name, "<=", asked.hi());
        r.point[i] = std::clamp(r.point[i], asked.lo(), asked.hi());
    }

    // Stability (canonical frame: a rigid motion of the input one, it changes nothing), the
    // platform's orientation and G (input frame).
    // An uncertain box may hold several equilibria or none: its stability is undecided.
    if (r.status == solve::SolutionStatus::Certified) {
        const StabilityAnalysis st = analyse_stability(robot_, point.data(), slack);
        r.stability = st.status;
        for (int k = 0; k < 4; ++k) r.eigenvalues[k] = st.eigenvalues[k] * Q;  // to N/m (NaN stays NaN)
    } else {
        r.stability = Stability::Undecided;
        r.eigenvalues.fill(std::numeric_limits<double>::quiet_NaN());
    }
    std::array<Vec3, 3> b;
    for (int i = 0; i < 3; ++i) b[i] = Vec3(r.point[3 * i], r.point[3 * i + 1], r.point[3 * i + 2]);
    const Vec3 rpy = roll_pitch_yaw(platform_rotation(spec_.instance.robot.platform, b)) * kDegreesPerRadian;
    for (int k = 0; k < 3; ++k) r.roll_pitch_yaw_deg[k] = rpy(k);
    const Vec3 g = robot_.center_of_mass(Vec3(point[0], point[1], point[2]), Vec3(point[3], point[4], point[5]),
                                         Vec3(point[6], point[7], point[8]));
    r.center_of_mass = frame_.to_input(g);
    if (slack >= 0) {  // the slot back to a tension of 0, and the margin in metres
        const Vec3& A = spec_.instance.robot.base[slack];
        r.slack_cable = slack;
        r.slack_margin = spec_.instance.lengths[slack] - (b[slack] - A).norm();
        r.point[9 + slack] = 0.0;
        r.enclosure[9 + slack] = Interval(0.0);
    }
    return r;
}

}  // namespace cdpr::model
