#pragma once
// A small system in x0..x3 that uses every operation of the graph, for the tape's tests.
#include <vector>

#include "cdpr/expr/expr.hpp"

namespace cdpr::test {

inline std::vector<expr::Expr> mixed_system(expr::Graph& g) {
    std::vector<expr::Expr> v;
    for (int i = 0; i < 4; ++i) v.push_back(expr::variable(g, i));
    return {
        sqr(v[0] - 1.5) + sqr(v[1]) * v[2] - 2.0,
        v[0] * v[1] * v[2] * v[3] - sqrt(sqr(v[3]) + 1.0),
        (v[0] + 2.0 * v[3]) / (sqr(v[1]) + 1.0) - v[2],
        -(v[3] * v[3]) + v[0] - v[1] / 3.0,
    };
}

}  // namespace cdpr::test
