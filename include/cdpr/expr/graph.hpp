#pragma once
// The symbolic expression DAG that equations are built in. Nodes are hash-consed, so a
// sub-expression built twice is stored once (common sub-expressions are shared on the tape), and
// constant operands are folded with interval arithmetic (a folded constant is an enclosure, so
// folding never changes the set of solutions). Children always precede their parents, so node
// order is a topological order.
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "cdpr/interval/interval.hpp"

namespace cdpr::expr {

// AddC (x + c) and MulC (c * x) with an exact scalar c are made by the Tape, never by the Graph:
// they spare the hot loops a constant operand's interval work.
enum class Op : std::uint8_t { Var, Const, Add, Sub, Mul, Div, Sqr, Sqrt, Neg, AddC, MulC };

struct Node {
    Op op;
    int a = -1, b = -1;                // children (node ids), -1 when unused
    int var = -1;                      // variable index for Var
    interval::Interval value{0.0};     // enclosure of the constant for Const
};

class Graph {
public:
    int variable(int index);
    int constant(const interval::Interval& value);
    int unary(Op op, int a);
    int binary(Op op, int a, int b);

    const Node& node(int id) const { return nodes_[id]; }
    int size() const { return static_cast<int>(nodes_.size()); }
    bool is_constant(int id) const { return nodes_[id].op == Op::Const; }
    // True when `id` is the constant exactly equal to c (degenerate interval).
    bool is_constant(int id, double c) const;

private:
    int intern(const Node& n);

    std::vector<Node> nodes_;
    std::map<std::tuple<int, int, int, int, double, double>, int> index_;
};

}  // namespace cdpr::expr
