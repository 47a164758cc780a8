#pragma once
// Symbolic interval slopes on a Graph. For a node u and a centre c, the slope expressions
// S_j(x, c) satisfy, for every x where u is defined,
//   u(x) - u(c) = sum_j S_j(x, c) (x_j - c_j),
// so their natural interval extension over (X, c) encloses the slope set S(X, c). That is all the
// mean-value form and Krawczyk's contraction need, and it is about half as wide as the
// derivative over X (x^2: X + c instead of 2X; x y: one factor at the centre). A slope does not
// prove uniqueness (that needs the derivative over X x X), so the certificate stays with
// derivative.hpp. The centre enters as extra variables: centre coordinate c_j is variable
// `num_vars + j`.
#include <vector>

#include "cdpr/expr/derivative.hpp"
#include "cdpr/expr/graph.hpp"

namespace cdpr::expr {

// The node with every variable x_j replaced by the centre variable num_vars + j. `memo` caches
// per node (size it to g.size(), fill with kNotDifferentiated); the graph only grows, so the
// memo is resized as needed.
int centre(Graph& g, int node, int num_vars, std::vector<int>& memo);

// S_var of `node` (kZeroDerivative when identically 0). `slope_memo` caches per node for this
// variable (fill with kNotDifferentiated before the first call for a variable), `centre_memo`
// is shared by all variables.
int slope(Graph& g, int node, int var, int num_vars, std::vector<int>& slope_memo, std::vector<int>& centre_memo);

}  // namespace cdpr::expr
