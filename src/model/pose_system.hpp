#pragma once
// Private to model/: a System over the 9 pose unknowns x1 .. z3, its equations made by `build`
// from the variables and a constant maker (R2 and R3 share this).
#include <vector>

#include "cdpr/expr/expr.hpp"
#include "cdpr/solve/system.hpp"

namespace cdpr::model::detail {

template <class Build>
solve::System build_pose_system(const interval::Box& domain, Build build) {
    expr::Graph graph;  // the tape copies what it needs
    expr::Expr y[9];
    for (int i = 0; i < 9; ++i) y[i] = expr::variable(graph, i);
    auto lift = [&](const auto& c) { return expr::constant(graph, c); };
    solve::System s;
    s.tape = expr::Tape(graph, build(static_cast<const expr::Expr*>(y), lift), 9);
    s.names = {"x1", "y1", "z1", "x2", "y2", "z2", "x3", "y3", "z3"};
    s.domain = domain;
    return s;
}

}  // namespace cdpr::model::detail
