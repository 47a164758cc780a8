#pragma once
// Private to expr/: building sums and products of derivative or slope nodes where
// kZeroDerivative stands for an identically zero term, so that zero terms build no nodes.
#include "cdpr/expr/derivative.hpp"
#include "cdpr/expr/graph.hpp"

namespace cdpr::expr::detail {

inline int add(Graph& g, int a, int b) {
    if (a == kZeroDerivative) return b;
    if (b == kZeroDerivative) return a;
    return g.binary(Op::Add, a, b);
}
inline int sub(Graph& g, int a, int b) {
    if (b == kZeroDerivative) return a;
    if (a == kZeroDerivative) return g.unary(Op::Neg, b);
    return g.binary(Op::Sub, a, b);
}
inline int neg(Graph& g, int a) { return a == kZeroDerivative ? kZeroDerivative : g.unary(Op::Neg, a); }
// factor * term and term / divisor, where factor and divisor are ordinary nodes.
inline int mul(Graph& g, int factor, int term) {
    return term == kZeroDerivative ? kZeroDerivative : g.binary(Op::Mul, factor, term);
}
inline int div(Graph& g, int term, int divisor) {
    return term == kZeroDerivative ? kZeroDerivative : g.binary(Op::Div, term, divisor);
}

}  // namespace cdpr::expr::detail
