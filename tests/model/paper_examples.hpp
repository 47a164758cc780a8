#pragma once
// The paper's two examples (EXAMPLES.md), for the model tests.
#include <array>
#include <cmath>
#include <vector>

#include "cdpr/model/dgp_problem.hpp"

namespace cdpr::test {

inline model::ProblemSpec paper_example(int which) {
    const double s = which == 1 ? 1.0 : 7.0, r2 = std::sqrt(2.0);
    model::ProblemSpec spec;
    auto& r = spec.instance.robot;
    r.base = {model::Vec3(0, 0, 0), model::Vec3(10, 0, 0), model::Vec3(0, 12, 0)};
    r.platform = {model::Vec3(0, 0, 0), s * model::Vec3(r2, 0, 0), s * model::Vec3(r2 / 2, r2 / 2, 1)};
    r.center_of_mass = s * model::Vec3(r2 / 2, r2 / 2, 0);
    r.load = model::Vec3(0, 0, 1);
    spec.instance.lengths = {7.5, 10.0, 9.5};
    spec.tension_max = 2.0;  // the paper's bound, as in configs/example*.yaml
    return spec;
}

inline std::vector<std::array<double, 12>> paper_solutions(int which) {
    if (which == 1)
        return {{1.682, 3.674, 6.318, 2.800, 4.126, 5.580, 1.933, 5.060, 6.193, 0.546, 0.326, 0.550},
                {1.379, 4.481, 5.854, 2.623, 3.904, 5.507, 1.535, 3.834, 4.606, 0.684, 0.305, 0.614},
                {2.787, 4.995, 4.851, 3.511, 6.151, 4.478, 4.200, 4.959, 4.800, 0.289, 0.787, 0.912},
                {3.515, 4.063, 5.233, 2.475, 3.244, 5.732, 2.260, 4.630, 5.553, 0.526, 0.511, 0.581},
                {3.603, 5.329, 3.857, 2.233, 4.976, 3.863, 3.224, 3.968, 3.916, 0.590, 0.783, 0.956},
                {1.344, 3.471, 6.511, 2.397, 3.329, 5.578, 1.359, 4.259, 5.337, 0.676, 0.251, 0.486}};
    return {{5.537, 5.000, 0.771, 3.925, -1.862, 7.722, -1.787, 6.214, 7.320, 0.682, 0.660, 0.545},
            {3.131, -1.218, 6.705, 1.220, 4.679, -1.013, 4.909, 8.500, 7.341, 0.766, 0.655, 0.494},
            {-1.423, 1.949, 7.101, 7.949, 4.796, 8.532, 4.475, 3.646, -0.666, 0.581, 0.567, 0.481},
            {-0.760, 0.132, 7.460, 8.658, 2.254, 9.650, 1.979, 9.527, 8.957, 0.226, 0.427, 0.385},
            {-3.982, 6.248, 1.166, 5.434, 8.889, -0.368, 1.724, 8.892, 8.810, 0.140, 0.261, 1.065}};
}

}  // namespace cdpr::test
