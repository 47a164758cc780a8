#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "exit_status.hpp"

namespace cdpr::app {

model::DgpProblem make_problem(const io::Config& config) {
    try {
        return model::DgpProblem(config.spec);
    } catch (const std::invalid_argument& e) {
        throw io::ConfigError(config.locate(e.what()));
    }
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
    std::snprintf(buf, sizeof buf,
                  "3 cables of lengths %g, %g, %g m, load %g N, tensions up to %g N; %s, epsilon %g, "
                  "bisector %s, shaving %s; limits: %s",
                  in.lengths[0], in.lengths[1], in.lengths[2], in.robot.load.norm(), problem.tension_max(),
                  model::to_string(c.spec.formulation), c.options.epsilon, solve::to_string(c.options.bisector),
                  c.options.shaving ? "on" : "off", limits.empty() ? "none" : limits.c_str());
    return buf;
}

int run_check(const CliArgs& args) {
    io::Config config = io::load_config(args.config);
    if (args.formulation) config.spec.formulation = *args.formulation;
    const model::DgpProblem problem = make_problem(config);
    std::cout << args.config.string() << ": ok\n" << describe(config, problem) << '\n';
    return kComplete;
}

}  // namespace cdpr::app
