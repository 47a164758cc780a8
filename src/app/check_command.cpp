#include <cmath>
#include <cstdio>
#include <iostream>

#include "cdpr/io/run_report.hpp"
#include "cdpr/io/shortest_number.hpp"
#include "commands.hpp"
#include "exit_status.hpp"

namespace cdpr::app {

// The user's numbers are echoed as typed (io::shortest: 2.8, not 2.7999999999999998).
std::string describe(const io::Config& c, const model::DgpProblem& problem) {
    using io::shortest;
    const model::Instance& in = c.spec.instance;
    std::string limits;
    if (std::isfinite(c.limits.max_time_s)) limits = "max_time " + shortest(c.limits.max_time_s) + " s";
    if (c.limits.max_boxes != solve::Limits{}.max_boxes)
        limits += (limits.empty() ? "" : ", ") + std::string("max_boxes ") + std::to_string(c.limits.max_boxes);
    const std::string cables =
        c.batch ? "a batch of " + std::to_string(c.lengths.size()) + " instances (cable lengths), the first" : "3 cables";
    // The tension bounds searched: tension_max unless search.domain gives a tension its own.
    const interval::Box& asked = problem.requested_domain();
    bool plain = true;
    for (int i = 9; i < 12; ++i) plain = plain && asked[i].lo() == 0.0 && asked[i].hi() == problem.tension_max();
    std::string tensions;
    if (plain && !problem.tension_capped()) tensions = "tensions not capped (no search.tension_max)";
    else if (plain) tensions = "tensions up to " + shortest(problem.tension_max()) + " N";
    else
        tensions = "tensions tau1 [" + shortest(asked[9].lo()) + ", " + shortest(asked[9].hi()) + "], tau2 [" +
                   shortest(asked[10].lo()) + ", " + shortest(asked[10].hi()) + "], tau3 [" + shortest(asked[11].lo()) +
                   ", " + shortest(asked[11].hi()) + "] N";
    return cables + " of lengths " + shortest(in.lengths[0]) + ", " + shortest(in.lengths[1]) + ", " +
           shortest(in.lengths[2]) + " m, load " + shortest(in.robot.load.norm()) + " N, " + tensions + "; " +
           model::to_string(c.spec.formulation) + " (" + c.formulation_chosen_by + "), epsilon " +
           shortest(c.options.epsilon) + ", bisector " + solve::to_string(c.options.bisector) + ", shaving " +
           (c.options.shaving ? "on" : "off") +
           (c.slack_cables ? "; slack cables: also each cable slack (R1) and the one-cable families" : "") +
           "; limits: " + (limits.empty() ? "none" : limits);
}

namespace {
// "x1 [-7.5, 7.5]  y1 [...] ..." over the 12 unknowns; tensions times `force_unit` (to N).
// The requested box (force_unit 1) is the user's: its bounds as typed; the canonical one is
// computed: 6 digits.
std::string box_text(const interval::Box& b, double force_unit) {
    std::string out;
    char buf[96];
    for (int i = 0; i < model::kUnknowns; ++i) {
        const double s = i >= 9 ? force_unit : 1.0;
        if (force_unit == 1.0)
            out += (i ? "  " : "") + std::string(model::kUnknownNames[i]) + " [" + io::shortest(b[i].lo()) + ", " +
                   io::shortest(b[i].hi()) + "]";
        else {
            std::snprintf(buf, sizeof buf, "%s%s [%.6g, %.6g]", i ? "  " : "", model::kUnknownNames[i], b[i].lo() * s, b[i].hi() * s);
            out += buf;
        }
    }
    return out;
}
}  // namespace

int run_check(const CliArgs& args) {
    io::Config config = io::load_config(args.config, args.overrides);
    if (args.formulation) {
        config.spec.formulation = *args.formulation;
        config.formulation_chosen_by = "--formulation";
    }
    const io::ProblemCache problems(config);  // checks every instance
    const std::shared_ptr<const model::DgpProblem> first = problems.problem(0);
    const model::DgpProblem& p = *first;
    std::cout << args.config.string() << ": ok\n" << describe(config, p) << '\n'
              << "search domain (config frame; m, N): " << box_text(p.requested_domain(), 1.0) << '\n'
              << "searched box (canonical frame: origin A1, z along the load, A2 in the xz plane; m, N): "
              << box_text(p.searched_domain(), p.canonical().load_newtons) << '\n';
    return kComplete;
}

}  // namespace cdpr::app
