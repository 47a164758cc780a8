#pragma once
// Symbolic differentiation on a Graph: the partial derivative of a node with respect to one
// variable, built as new (hash-consed, folded) nodes of the same graph. The Tape puts these on
// the tape, so the interval Jacobian is one forward pass instead of a reverse sweep per equation.
#include <vector>

#include "cdpr/expr/graph.hpp"

namespace cdpr::expr {

inline constexpr int kZeroDerivative = -1;  // the derivative is identically 0

// d node / d x_var; `memo` caches results per node for this variable (size it to g.size() and
// fill with kNotDifferentiated before the first call for a variable).
inline constexpr int kNotDifferentiated = -2;
int derivative(Graph& g, int node, int var, std::vector<int>& memo);

}  // namespace cdpr::expr
