#pragma once
// A handle to a node of a Graph with the usual arithmetic operators, so that equations are
// written as formulas: `sqr(x1 - a21) + sqr(y2) - rho2 * rho2`.
#include "cdpr/expr/graph.hpp"

namespace cdpr::expr {

class Expr {
public:
    Expr() = default;
    Expr(Graph* g, int id) : g_(g), id_(id) {}

    Graph* graph() const { return g_; }
    int id() const { return id_; }
    bool valid() const { return g_ != nullptr; }

private:
    Graph* g_ = nullptr;
    int id_ = -1;
};

inline Expr variable(Graph& g, int index) { return {&g, g.variable(index)}; }
inline Expr constant(Graph& g, double c) { return {&g, g.constant(c)}; }
inline Expr constant(Graph& g, const interval::Interval& c) { return {&g, g.constant(c)}; }

namespace detail {
inline Expr lift(const Expr& like, double c) { return constant(*like.graph(), c); }
inline Expr bin(Op op, const Expr& a, const Expr& b) { return {a.graph(), a.graph()->binary(op, a.id(), b.id())}; }
}  // namespace detail

inline Expr operator+(const Expr& a, const Expr& b) { return detail::bin(Op::Add, a, b); }
inline Expr operator-(const Expr& a, const Expr& b) { return detail::bin(Op::Sub, a, b); }
inline Expr operator*(const Expr& a, const Expr& b) { return detail::bin(Op::Mul, a, b); }
inline Expr operator/(const Expr& a, const Expr& b) { return detail::bin(Op::Div, a, b); }
inline Expr operator-(const Expr& a) { return {a.graph(), a.graph()->unary(Op::Neg, a.id())}; }
inline Expr sqr(const Expr& a) { return {a.graph(), a.graph()->unary(Op::Sqr, a.id())}; }
inline Expr sqrt(const Expr& a) { return {a.graph(), a.graph()->unary(Op::Sqrt, a.id())}; }

inline Expr operator+(const Expr& a, double c) { return a + detail::lift(a, c); }
inline Expr operator+(double c, const Expr& a) { return detail::lift(a, c) + a; }
inline Expr operator-(const Expr& a, double c) { return a - detail::lift(a, c); }
inline Expr operator-(double c, const Expr& a) { return detail::lift(a, c) - a; }
inline Expr operator*(const Expr& a, double c) { return a * detail::lift(a, c); }
inline Expr operator*(double c, const Expr& a) { return detail::lift(a, c) * a; }
inline Expr operator/(const Expr& a, double c) { return a / detail::lift(a, c); }
inline Expr operator/(double c, const Expr& a) { return detail::lift(a, c) / a; }

}  // namespace cdpr::expr
