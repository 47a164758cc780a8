// Example 2 of the paper through the installed library's public API: once built in code, once
// loaded from a config (argv[1], e.g. the installed example2.yaml); each solved serially. Prints
// the number of solutions of each (5).
#include <cmath>
#include <iostream>

#include "cdpr/io/config.hpp"
#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/solve/serial_driver.hpp"

using namespace cdpr;

int count_solutions(const model::ProblemSpec& spec, const solve::SearchOptions& options = {}) {
    const model::DgpProblem problem(spec);
    solve::SerialDriver driver(problem.system(), options);
    const auto result = driver.run();
    if (!result.complete()) return -1;
    int n = 0;
    for (const auto& s : problem.lift(result.solutions, {})) n += problem.report(s).has_value();
    return n;
}

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: consumer EXAMPLE2.yaml\n";
        return 2;
    }
    const double s = 7.0, r2 = std::sqrt(2.0);
    model::ProblemSpec spec;
    auto& robot = spec.instance.robot;
    robot.base = {model::Vec3(0, 0, 0), model::Vec3(10, 0, 0), model::Vec3(0, 12, 0)};
    robot.platform = {model::Vec3(0, 0, 0), s * model::Vec3(r2, 0, 0), s * model::Vec3(r2 / 2, r2 / 2, 1)};
    robot.center_of_mass = s * model::Vec3(r2 / 2, r2 / 2, 0);
    robot.load = model::Vec3(0, 0, 1);
    spec.instance.lengths = {7.5, 10.0, 9.5};
    std::cout << "built in code: " << count_solutions(spec) << " solutions\n";
    const io::Config config = io::load_config(argv[1]);
    std::cout << "loaded from " << argv[1] << ": " << count_solutions(config.spec, config.options) << " solutions\n";
}
