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
    std::snprintf(buf, sizeof buf,
                  "%s of lengths %g, %g, %g m, load %g N, tensions up to %g N; %s, epsilon %g, "
                  "bisector %s, shaving %s; limits: %s",
                  cables.c_str(), in.lengths[0], in.lengths[1], in.lengths[2], in.robot.load.norm(), problem.tension_max(),
                  model::to_string(c.spec.formulation), c.options.epsilon, solve::to_string(c.options.bisector),
                  c.options.shaving ? "on" : "off", limits.empty() ? "none" : limits.c_str());
    return buf;
}

int run_check(const CliArgs& args) {
    io::Config config = io::load_config(args.config, args.overrides);
    if (args.formulation) config.spec.formulation = *args.formulation;
    const std::vector<model::DgpProblem> problems = make_problems(config);
    std::cout << args.config.string() << ": ok\n" << describe(config, problems[0]) << '\n';
    return kComplete;
}

}  // namespace cdpr::app
