#include "cdpr/expr/slope.hpp"

#include <stdexcept>

#include "zero_terms.hpp"

namespace cdpr::expr {

namespace {
int& memo_at(std::vector<int>& memo, int node) {
    if (node >= static_cast<int>(memo.size())) memo.resize(node + 1, kNotDifferentiated);
    return memo[node];
}
}  // namespace

using detail::add;
using detail::div;
using detail::mul;
using detail::neg;
using detail::sub;

int centre(Graph& g, int node, int num_vars, std::vector<int>& memo) {
    if (memo_at(memo, node) != kNotDifferentiated) return memo[node];
    const Node n = g.node(node);  // a copy: building nodes may reallocate
    int c = node;
    switch (n.op) {
        case Op::Var: c = g.variable(num_vars + n.var); break;
        case Op::Const: break;
        case Op::Add: case Op::Sub: case Op::Mul: case Op::Div:
            c = g.binary(n.op, centre(g, n.a, num_vars, memo), centre(g, n.b, num_vars, memo));
            break;
        case Op::Sqr: case Op::Sqrt: case Op::Neg: c = g.unary(n.op, centre(g, n.a, num_vars, memo)); break;
        default: throw std::invalid_argument("centre: operation made by the tape, not the graph");
    }
    memo_at(memo, node) = c;
    return c;
}

// The rules, with u_c = centre(u) and U the node over the box:
//   (a b)' = a' B + a_c b'            since a b - a_c b_c = (a - a_c) b + a_c (b - b_c)
//   (a^2)' = (A + a_c) a'             since a^2 - a_c^2 = (a + a_c)(a - a_c)
//   (a / b)' = (a' - (a/b)_c b') / B  since a/b - a_c/b_c = ((a - a_c) - (a_c/b_c)(b - b_c)) / b
//   (sqrt a)' = a' / (sqrt A + sqrt a_c)
// Each is exact for every x, so the interval extension over (X, c) encloses the slope.
int slope(Graph& g, int node, int var, int num_vars, std::vector<int>& slope_memo, std::vector<int>& centre_memo) {
    if (memo_at(slope_memo, node) != kNotDifferentiated) return slope_memo[node];
    const Node n = g.node(node);
    auto S = [&](int child) { return slope(g, child, var, num_vars, slope_memo, centre_memo); };
    auto C = [&](int child) { return centre(g, child, num_vars, centre_memo); };
    int s = kZeroDerivative;
    switch (n.op) {
        case Op::Var: s = n.var == var ? g.constant(1.0) : kZeroDerivative; break;
        case Op::Const: break;
        case Op::Add: s = add(g, S(n.a), S(n.b)); break;
        case Op::Sub: s = sub(g, S(n.a), S(n.b)); break;
        case Op::Neg: s = neg(g, S(n.a)); break;
        case Op::Mul: s = add(g, mul(g, n.b, S(n.a)), mul(g, C(n.a), S(n.b))); break;
        case Op::Sqr: s = mul(g, g.binary(Op::Add, n.a, C(n.a)), S(n.a)); break;
        case Op::Div: {
            const int sa = S(n.a), sb = S(n.b);
            s = div(g, sub(g, sa, mul(g, C(node), sb)), n.b);
            break;
        }
        case Op::Sqrt: s = div(g, S(n.a), g.binary(Op::Add, node, C(node))); break;
        default: throw std::invalid_argument("slope: operation made by the tape, not the graph");
    }
    memo_at(slope_memo, node) = s;
    return s;
}

}  // namespace cdpr::expr
