#include "cdpr/expr/graph.hpp"

#include <stdexcept>
#include <utility>

namespace cdpr::expr {

using interval::Interval;

int Graph::intern(const Node& n) {
    const auto key = std::make_tuple(static_cast<int>(n.op), n.a, n.b, n.var,
                                     n.op == Op::Const ? n.value.lo() : 0.0,
                                     n.op == Op::Const ? n.value.hi() : 0.0);
    const auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    nodes_.push_back(n);
    const int id = size() - 1;
    index_.emplace(key, id);
    return id;
}

int Graph::variable(int index) {
    if (index < 0) throw std::invalid_argument("expr: negative variable index");
    return intern(Node{Op::Var, -1, -1, index, Interval(0.0)});
}

int Graph::constant(const Interval& value) {
    if (value.is_empty()) throw std::invalid_argument("expr: empty constant");
    return intern(Node{Op::Const, -1, -1, -1, value});
}

bool Graph::is_constant(int id, double c) const {
    const Node& n = nodes_[id];
    return n.op == Op::Const && n.value.lo() == c && n.value.hi() == c;
}

int Graph::unary(Op op, int a) {
    const Node& na = nodes_[a];
    if (na.op == Op::Const) {
        switch (op) {
            case Op::Neg: return constant(-na.value);
            case Op::Sqr: return constant(interval::sqr(na.value));
            case Op::Sqrt: {
                const Interval r = interval::sqrt(na.value);
                if (r.is_empty()) throw std::domain_error("expr: sqrt of a negative constant");
                return constant(r);
            }
            default: break;
        }
    }
    if (op == Op::Neg && na.op == Op::Neg) return na.a;  // -(-x) = x
    return intern(Node{op, a, -1, -1, Interval(0.0)});
}

int Graph::binary(Op op, int a, int b) {
    const Node na = nodes_[a], nb = nodes_[b];
    if (na.op == Op::Const && nb.op == Op::Const) {
        switch (op) {
            case Op::Add: return constant(na.value + nb.value);
            case Op::Sub: return constant(na.value - nb.value);
            case Op::Mul: return constant(na.value * nb.value);
            case Op::Div:
                if (nb.value.contains_zero()) throw std::domain_error("expr: division by a zero constant");
                return constant(na.value / nb.value);
            default: break;
        }
    }
    switch (op) {
        case Op::Add:
            if (is_constant(a, 0.0)) return b;
            if (is_constant(b, 0.0)) return a;
            if (a > b) std::swap(a, b);  // commutative: one canonical order for sharing
            break;
        case Op::Sub:
            if (is_constant(b, 0.0)) return a;
            if (is_constant(a, 0.0)) return unary(Op::Neg, b);
            if (a == b) return constant(Interval(0.0));
            break;
        case Op::Mul:
            if (is_constant(a, 0.0) || is_constant(b, 0.0)) return constant(Interval(0.0));
            if (is_constant(a, 1.0)) return b;
            if (is_constant(b, 1.0)) return a;
            if (is_constant(a, -1.0)) return unary(Op::Neg, b);
            if (is_constant(b, -1.0)) return unary(Op::Neg, a);
            if (a == b) return unary(Op::Sqr, a);
            if (a > b) std::swap(a, b);
            break;
        case Op::Div:
            if (is_constant(b, 1.0)) return a;
            if (nb.op == Op::Const && nb.value.contains_zero())
                throw std::domain_error("expr: division by a zero constant");
            break;
        default: throw std::invalid_argument("expr: not a binary operation");
    }
    return intern(Node{op, a, b, -1, Interval(0.0)});
}

}  // namespace cdpr::expr
