#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "exit_status.hpp"

namespace cdpr::app {

std::vector<model::DgpProblem> make_problems(const io::Config& config) {
    std::vector<model::DgpProblem> out;
    out.reserve(config.lengths.size());
    for (std::size_t k = 0; k < config.lengths.size(); ++k) {
        try {
            out.emplace_back(config.instance(k));
        } catch (const std::invalid_argument& e) {
            if (!config.batch) throw io::ConfigError(config.locate(e.what()));
            const auto& l = config.lengths[k];
            char where[160];
            std::snprintf(where, sizeof where, "cables.batch: instance %zu (lengths %g, %g, %g): ", k, l[0], l[1], l[2]);
            throw io::ConfigError(config.locate(where + std::string(e.what())));
        }
    }
    return out;
}

std::string describe(const io::Config& c, const model::DgpProblem& problem) {
    const model::Instance& in = c.spec.instance;
    char buf[512];
    std::string limits;
    if (std::isfinite(c.limits.max_time_s)) {
        std::snprintf(buf, sizeof buf, "max_time %g s", c.limits.max_time_s);
        limits = buf;
    }
    if (c.limits.max_boxes != solve::Limits{}.max_boxes)
        limits += (limits.empty() ? "" : ", ") + std::string("max_boxes ") + std::to_string(c.limits.max_boxes);
    std::string cables;
    if (c.batch) cables = "a batch of " + std::to_string(c.lengths.size()) + " instances (cable lengths), the first";
    else cables = "3 cables";
    // The tension bounds searched: tension_max unless search.domain gives a tension its own.
    const interval::Box& asked = problem.requested_domain();
    std::string tensions;
    bool plain = true;
    for (int i = 9; i < 12; ++i) plain = plain && asked[i].lo() == 0.0 && asked[i].hi() == problem.tension_max();
    if (plain) {
        std::snprintf(buf, sizeof buf, "tensions up to %g N", problem.tension_max());
        tensions = buf;
    } else {
        std::snprintf(buf, sizeof buf, "tensions tau1 [%g, %g], tau2 [%g, %g], tau3 [%g, %g] N", asked[9].lo(), asked[9].hi(),
                      asked[10].lo(), asked[10].hi(), asked[11].lo(), asked[11].hi());
        tensions = buf;
    }
    std::snprintf(buf, sizeof buf,
                  "%s of lengths %g, %g, %g m, load %g N, %s; %s, epsilon %g, "
                  "bisector %s, shaving %s; limits: %s",
                  cables.c_str(), in.lengths[0], in.lengths[1], in.lengths[2], in.robot.load.norm(), tensions.c_str(),
                  model::to_string(c.spec.formulation), c.options.epsilon, solve::to_string(c.options.bisector),
                  c.options.shaving ? "on" : "off", limits.empty() ? "none" : limits.c_str());
    return buf;
}

namespace {
// "x1 [-7.5, 7.5]  y1 [...] ..." over the 12 unknowns; tensions times `force_unit` (to N).
std::string box_text(const interval::Box& b, double force_unit) {
    std::string out;
    char buf[96];
    for (int i = 0; i < model::kUnknowns; ++i) {
        const double s = i >= 9 ? force_unit : 1.0;
        std::snprintf(buf, sizeof buf, "%s%s [%.6g, %.6g]", i ? "  " : "", model::kUnknownNames[i], b[i].lo() * s, b[i].hi() * s);
        out += buf;
    }
    return out;
}
}  // namespace

int run_check(const CliArgs& args) {
    io::Config config = io::load_config(args.config, args.overrides);
    if (args.formulation) config.spec.formulation = *args.formulation;
    const std::vector<model::DgpProblem> problems = make_problems(config);
    const model::DgpProblem& p = problems[0];
    std::cout << args.config.string() << ": ok\n" << describe(config, p) << '\n'
              << "search domain (config frame; m, N): " << box_text(p.requested_domain(), 1.0) << '\n'
              << "searched box (canonical frame: origin A1, z along the load, A2 in the xz plane; m, N): "
              << box_text(p.searched_domain(), p.canonical().load_newtons) << '\n';
    return kComplete;
}

}  // namespace cdpr::app
