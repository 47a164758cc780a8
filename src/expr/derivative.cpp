#include "cdpr/expr/derivative.hpp"

#include <stdexcept>

#include "zero_terms.hpp"

namespace cdpr::expr {

using detail::add;
using detail::div;
using detail::mul;
using detail::neg;
using detail::sub;

// The usual rules; each derivative is an expression of the node's own operands, so its natural
// interval extension encloses the derivative over any box where the node is defined.
int derivative(Graph& g, int node, int var, std::vector<int>& memo) {
    if (memo[node] != kNotDifferentiated) return memo[node];
    const Node n = g.node(node);  // a copy: building nodes may reallocate
    int d = kZeroDerivative;
    switch (n.op) {
        case Op::Var: d = n.var == var ? g.constant(1.0) : kZeroDerivative; break;
        case Op::Const: break;
        case Op::Add: d = add(g, derivative(g, n.a, var, memo), derivative(g, n.b, var, memo)); break;
        case Op::Sub: d = sub(g, derivative(g, n.a, var, memo), derivative(g, n.b, var, memo)); break;
        case Op::Mul:  // a' b + a b'
            d = add(g, mul(g, n.b, derivative(g, n.a, var, memo)), mul(g, n.a, derivative(g, n.b, var, memo)));
            break;
        case Op::Div: {  // a' / b - (a / b) b' / b
            const int da = derivative(g, n.a, var, memo), db = derivative(g, n.b, var, memo);
            d = div(g, sub(g, da, mul(g, node, db)), n.b);
            break;
        }
        case Op::Sqr: d = mul(g, g.binary(Op::Mul, g.constant(2.0), n.a), derivative(g, n.a, var, memo)); break;
        case Op::Sqrt: {  // a' / (2 sqrt a)
            const int da = derivative(g, n.a, var, memo);
            d = da == kZeroDerivative ? kZeroDerivative
                                      : g.binary(Op::Div, da, g.binary(Op::Mul, g.constant(2.0), node));
            break;
        }
        case Op::Neg: d = neg(g, derivative(g, n.a, var, memo)); break;
        default: throw std::invalid_argument("derivative: operation made by the tape, not the graph");
    }
    memo[node] = d;
    return d;
}

}  // namespace cdpr::expr
