#include "cdpr/expr/tape.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "cdpr/expr/derivative.hpp"
#include "cdpr/expr/slope.hpp"
#include "cdpr/interval/projections.hpp"
#include "cdpr/interval/simd_clones.hpp"

namespace cdpr::expr {

using interval::Box;
using interval::Interval;

Tape::Tape(const Graph& graph, const std::vector<Expr>& equations, int num_vars) : num_vars_(num_vars) {
    for (const Expr& e : equations)
        if (e.graph() != &graph) throw std::invalid_argument("tape: equation from another graph");
    // The partial derivatives of every equation, built in a copy of the graph (so they share
    // the equations' nodes), then kept on the tape with the equations.
    Graph g = graph;
    const int n = num_vars, m = static_cast<int>(equations.size());
    std::vector<int> jac_ids(static_cast<std::size_t>(m) * n, kZeroDerivative);
    // Keep only the nodes some root needs, renumbered in their (topological) order.
    std::vector<char> used;
    auto mark = [&](std::vector<int> stack) {
        used.assign(g.size(), 0);
        while (!stack.empty()) {
            const int id = stack.back();
            stack.pop_back();
            if (used[id]) continue;
            used[id] = 1;
            const Node& nd = g.node(id);
            if (nd.a >= 0) stack.push_back(nd.a);
            if (nd.b >= 0) stack.push_back(nd.b);
        }
    };
    std::vector<int> roots;
    for (const Expr& e : equations) roots.push_back(e.id());
    mark(roots);
    for (int id = 0; id < g.size(); ++id)
        if (used[id] && g.node(id).op == Op::Var && g.node(id).var >= num_vars)
            throw std::invalid_argument("tape: variable index out of range");
    for (int j = 0; j < n; ++j) {
        std::vector<int> memo(graph.size(), kNotDifferentiated);
        for (int e = 0; e < m; ++e) jac_ids[e * n + j] = derivative(g, equations[e].id(), j, memo);
    }
    // Slopes (slope.hpp), with the centre as variables n .. 2n - 1, and each equation at the centre.
    std::vector<int> slope_ids(static_cast<std::size_t>(m) * n, kZeroDerivative), centre_ids(m);
    std::vector<int> centre_memo(graph.size(), kNotDifferentiated);
    for (int e = 0; e < m; ++e) centre_ids[e] = centre(g, equations[e].id(), n, centre_memo);
    for (int j = 0; j < n; ++j) {
        std::vector<int> memo(graph.size(), kNotDifferentiated);
        for (int e = 0; e < m; ++e) slope_ids[e * n + j] = slope(g, equations[e].id(), j, n, memo, centre_memo);
    }
    for (const int id : jac_ids)
        if (id >= 0) roots.push_back(id);
    for (const int id : slope_ids)
        if (id >= 0) roots.push_back(id);
    roots.insert(roots.end(), centre_ids.begin(), centre_ids.end());
    mark(roots);
    std::vector<int> slot(g.size(), -1);
    for (int id = 0; id < g.size(); ++id) {
        if (!used[id]) continue;
        const Node& nd = g.node(id);
        slot[id] = num_nodes();
        op_.push_back(nd.op);
        a_.push_back(nd.op == Op::Var ? nd.var : (nd.a >= 0 ? slot[nd.a] : -1));
        b_.push_back(nd.b >= 0 ? slot[nd.b] : -1);
        const_.push_back(nd.op == Op::Const ? nd.value : Interval(0.0));
        const_mid_.push_back(nd.op == Op::Const ? nd.value.mid() : 0.0);
    }
    // A constant operand that is an exact double turns Add, Sub and Mul into AddC and MulC.
    scalar_.assign(num_nodes(), 0.0);
    auto exact = [&](int s) { return op_[s] == Op::Const && const_[s].lo() == const_[s].hi(); };
    for (int i = 0; i < num_nodes(); ++i) {
        const Op op = op_[i];
        if (op != Op::Add && op != Op::Sub && op != Op::Mul) continue;
        int keep = -1;
        double c = 0.0;
        if (exact(b_[i])) keep = a_[i], c = const_[b_[i]].lo();
        else if (op != Op::Sub && exact(a_[i])) keep = b_[i], c = const_[a_[i]].lo();
        if (keep < 0) continue;
        op_[i] = op == Op::Mul ? Op::MulC : Op::AddC;
        scalar_[i] = op == Op::Sub ? -c : c;  // x - c = x + (-c), exactly
        a_[i] = keep;
        b_[i] = -1;
    }
    for (const Expr& e : equations) roots_.push_back(slot[e.id()]);
    for (const int id : jac_ids) jac_roots_.push_back(id >= 0 ? slot[id] : -1);
    for (const int id : slope_ids) slope_roots_.push_back(id >= 0 ? slot[id] : -1);
    for (const int id : centre_ids) centre_roots_.push_back(slot[id]);

    // Cones: the nodes a set of roots needs, collected in slot order (children have smaller
    // slots), then reordered leaves first (below).
    std::vector<char> in_cone(num_nodes(), 0);
    auto close_cone = [&](std::vector<int>& out) {
        for (int i = num_nodes() - 1; i >= 0; --i) {
            if (!in_cone[i] || op_[i] == Op::Var || op_[i] == Op::Const) continue;
            in_cone[a_[i]] = 1;
            if (b_[i] >= 0) in_cone[b_[i]] = 1;
        }
        for (int i = 0; i < num_nodes(); ++i)
            if (in_cone[i]) out.push_back(i);
    };
    // Each cone holds its variables first, then its constants, then its operations
    // (leaves_first): forward() and revise() handle the leaves, nearly half of a cone, in loops
    // of their own instead of the opcode switch.
    for (int e = 0; e < m; ++e) {
        std::fill(in_cone.begin(), in_cone.end(), 0);
        in_cone[roots_[e]] = 1;
        const int begin = static_cast<int>(cone_.size());
        cone_begin_.push_back(begin);
        close_cone(cone_);
        const auto [consts, ops] = leaves_first(cone_, begin);
        cone_consts_.push_back(consts);
        cone_ops_.push_back(ops);
    }
    cone_begin_.push_back(static_cast<int>(cone_.size()));
    // The unions the solver's passes use: of all equations, and of the square system's rows.
    for (const Pass pass : {Pass::Eval, Pass::Jacobian, Pass::Slopes}) {
        RowUnion& u = unions_[static_cast<int>(pass)];
        u.all = make_union(pass, m);
        u.square = make_union(pass, std::min(n, m));
    }
}

// Reorders nodes[begin ..] as its variables, its constants, then its operations, each group in
// slot order (still topological: leaves have no children); returns where the constants and
// the operations begin.
std::pair<int, int> Tape::leaves_first(std::vector<int>& nodes, int begin) const {
    const auto first = nodes.begin() + begin;
    const auto consts = std::stable_partition(first, nodes.end(), [&](int i) { return op_[i] == Op::Var; });
    const auto ops = std::stable_partition(consts, nodes.end(), [&](int i) { return op_[i] == Op::Const; });
    return {static_cast<int>(consts - nodes.begin()), static_cast<int>(ops - nodes.begin())};
}

// The nodes of the cones of equations [0, rows) for a pass (Eval: the equations; Jacobian: with
// their derivatives; Slopes: the equations at the centre with their slopes), leaves first.
Tape::NodeList Tape::make_union(Pass pass, int rows) const {
    const int n = num_vars_;
    const std::vector<int>& first = pass == Pass::Slopes ? centre_roots_ : roots_;
    const std::vector<int>* per_var = pass == Pass::Eval ? nullptr : pass == Pass::Jacobian ? &jac_roots_ : &slope_roots_;
    std::vector<char> in(num_nodes(), 0);
    for (int e = 0; e < rows; ++e) {
        in[first[e]] = 1;
        if (per_var)
            for (int j = 0; j < n; ++j)
                if ((*per_var)[e * n + j] >= 0) in[(*per_var)[e * n + j]] = 1;
    }
    for (int i = num_nodes() - 1; i >= 0; --i) {  // children have smaller slots
        if (!in[i] || op_[i] == Op::Var || op_[i] == Op::Const) continue;
        in[a_[i]] = 1;
        if (b_[i] >= 0) in[b_[i]] = 1;
    }
    NodeList out;
    for (int i = 0; i < num_nodes(); ++i)
        if (in[i]) out.nodes.push_back(i);
    std::tie(out.consts, out.ops) = leaves_first(out.nodes, 0);
    return out;
}

template <class T, class Input>
Tape::Forward Tape::forward_union(Pass pass, int rows, const Input& x, T* v) const {
    const RowUnion& u = unions_[static_cast<int>(pass)];
    const NodeList* nodes = rows == num_equations() ? &u.all : rows == std::min(num_vars_, num_equations()) ? &u.square : nullptr;
    const NodeList other = nodes ? NodeList{} : make_union(pass, rows);  // a count the solver does not use
    const NodeList& list = nodes ? *nodes : other;
    const int* p = list.nodes.data();
    return forward(p, p + list.consts, p + list.ops, p + list.nodes.size(), x, v);
}

void Tape::prepare(Workspace& w) const {
    w.v.assign(num_nodes(), Interval(0.0));
    w.adj.assign(num_nodes(), Interval(0.0));
    w.pv.assign(num_nodes(), 0.0);
    w.padj.assign(num_nodes(), 0.0);
    w.narrowed.assign(num_nodes(), 0);
}

std::vector<int> Tape::variables_of(int e) const {
    std::vector<int> vars;
    for (int k = cone_begin_[e]; k < cone_begin_[e + 1]; ++k)
        if (op_[cone_[k]] == Op::Var) vars.push_back(a_[cone_[k]]);
    std::sort(vars.begin(), vars.end());
    return vars;
}

std::vector<int> Tape::variables_of_derivative(int e, int j) const {
    std::vector<int> vars;
    const int root = jac_roots_[e * num_vars_ + j];
    if (root < 0) return vars;
    std::vector<char> seen(num_nodes(), 0);
    std::vector<int> stack{root};
    while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        if (seen[i]) continue;
        seen[i] = 1;
        if (op_[i] == Op::Var) {
            vars.push_back(a_[i]);
        } else if (op_[i] != Op::Const) {
            stack.push_back(a_[i]);
            if (b_[i] >= 0) stack.push_back(b_[i]);
        }
    }
    std::sort(vars.begin(), vars.end());
    vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
    return vars;
}

int Tape::polynomial_degree(int e) const {
    std::vector<int> degree(num_nodes(), 0);  // -1: not a polynomial
    auto sum = [](int a, int b) { return a < 0 || b < 0 ? -1 : a + b; };
    for (int k = cone_begin_[e]; k < cone_begin_[e + 1]; ++k) {
        const int i = cone_[k];
        const int a = op_[i] == Op::Var || op_[i] == Op::Const ? 0 : degree[a_[i]];
        const int b = b_[i] >= 0 ? degree[b_[i]] : 0;
        switch (op_[i]) {
            case Op::Var: degree[i] = 1; break;
            case Op::Const: degree[i] = 0; break;
            case Op::Add:
            case Op::Sub: degree[i] = a < 0 || b < 0 ? -1 : std::max(a, b); break;
            case Op::Mul: degree[i] = sum(a, b); break;
            case Op::Div: degree[i] = b == 0 ? a : -1; break;
            case Op::Sqr: degree[i] = sum(a, a); break;
            case Op::Sqrt: degree[i] = a == 0 ? 0 : -1; break;
            case Op::Neg:
            case Op::AddC:
            case Op::MulC: degree[i] = a; break;
        }
    }
    return degree[roots_[e]];
}

namespace {
inline double sq(double x) { return x * x; }
inline Interval sq(const Interval& x) { return interval::sqr(x); }
inline double root(double x) { return std::sqrt(x); }
inline Interval root(const Interval& x) { return interval::sqrt(x); }
inline double constant_of(double, const Interval&, double mid) { return mid; }
inline Interval constant_of(const Interval&, const Interval& c, double) { return c; }
inline bool divisor_ok(double) { return true; }
inline bool divisor_ok(const Interval& d) { return !d.contains_zero(); }
inline bool root_ok(double x) { return x >= 0.0; }
inline bool root_ok(const Interval& x) { return x.hi() >= 0.0; }

// The input of a slope pass: the box for variables 0 .. n - 1, the centre for n .. 2n - 1.
struct BoxAndCentre {
    const Box& box;
    const double* centre;
    int n;
    Interval operator[](int i) const { return i < n ? box[i] : Interval(centre[i - n]); }
};
}  // namespace

// Evaluates the nodes [first, last) into v, in order (their children evaluated before them).
// Unbounded: a division by an interval holding 0 (the equation gives no information on this
// box); Undefined: sqrt of negative numbers only (the equation cannot hold on this box).
template <class T, class Input>
CDPR_SIMD_CLONES Tape::Forward Tape::forward(const int* first, const int* last, const Input& x, T* v) const {
    for (const int* p = first; p != last; ++p) {
        const int i = *p;
        switch (op_[i]) {
            case Op::Var: v[i] = x[a_[i]]; break;
            case Op::Const: v[i] = constant_of(T{}, const_[i], const_mid_[i]); break;
            case Op::Add: v[i] = v[a_[i]] + v[b_[i]]; break;
            case Op::Sub: v[i] = v[a_[i]] - v[b_[i]]; break;
            case Op::Mul: v[i] = v[a_[i]] * v[b_[i]]; break;
            case Op::Div:
                if (!divisor_ok(v[b_[i]])) return Forward::Unbounded;
                v[i] = v[a_[i]] / v[b_[i]];
                break;
            case Op::Sqr: v[i] = sq(v[a_[i]]); break;
            case Op::Sqrt:
                if (!root_ok(v[a_[i]])) return Forward::Undefined;
                v[i] = root(v[a_[i]]);
                break;
            case Op::Neg: v[i] = -v[a_[i]]; break;
            case Op::AddC: v[i] = v[a_[i]] + T(scalar_[i]); break;
            case Op::MulC: v[i] = scalar_[i] * v[a_[i]]; break;
        }
    }
    return Forward::Ok;
}

// A list ordered by leaves_first(): its leaves in loops of their own, then the operations.
template <class T, class Input>
Tape::Forward Tape::forward(const int* vars, const int* consts, const int* ops, const int* last, const Input& x, T* v) const {
    for (const int* p = vars; p != consts; ++p) v[*p] = x[a_[*p]];
    for (const int* p = consts; p != ops; ++p) v[*p] = constant_of(T{}, const_[*p], const_mid_[*p]);
    return forward(ops, last, x, v);
}

template <class T, class Input>
Tape::Forward Tape::forward(int e, const Input& x, T* v) const {
    const int* c = cone_.data();
    return forward(c + cone_begin_[e], c + cone_consts_[e], c + cone_ops_[e], c + cone_begin_[e + 1], x, v);
}

// Node values do not depend on which cone they are computed in, so on Ok every root holds what
// forward(e, ...) would give. Otherwise (some division or root failed) callers fall back to the
// per-equation passes, which tell which equations are affected.
template <class T, class Input>
Tape::Forward Tape::forward_rows(int rows, const Input& x, T* v) const {
    return forward_union(Pass::Eval, rows, x, v);
}

Interval Tape::eval(int e, const Box& box, Workspace& w) const {
    switch (forward(e, box, w.v.data())) {
        case Forward::Ok: return w.v[roots_[e]];
        case Forward::Unbounded: return Interval::entire();
        case Forward::Undefined: break;
    }
    return Interval::empty();
}

void Tape::eval(const Box& box, Interval* f, Workspace& w, int rows) const {
    const int m = rows < 0 ? num_equations() : rows;
    if (m == 0) return;
    if (forward_rows(m, box, w.v.data()) == Forward::Ok) {
        for (int e = 0; e < m; ++e) f[e] = w.v[roots_[e]];
        return;
    }
    for (int e = 0; e < m; ++e) f[e] = eval(e, box, w);
}

double Tape::eval(int e, const double* x, Workspace& w) const {
    if (forward(e, x, w.pv.data()) != Forward::Ok) return std::numeric_limits<double>::quiet_NaN();
    return w.pv[roots_[e]];
}

// The backward pass projects only from nodes that some projection (or the root's = 0) narrowed.
// A node still holding its forward value z = op(x, y) cannot narrow its children: every point of
// x × y (or of narrower children, narrowed by another parent) maps into z, so it satisfies the
// relation, and a projection never removes such a point; intersected with a superset, a child
// keeps its exact bounds. The one exception is sqrt, whose projection also drops x < 0 (no point
// there maps into z), so it always runs. The results are those of projecting at every node
// (tests/expr/test_tape.cpp checks it against such a pass).
CDPR_SIMD_CLONES bool Tape::revise(int e, Box& box, Workspace& w) const {
    Interval* v = w.v.data();
    char* narrowed = w.narrowed.data();
    const Forward status = forward(e, box, v);
    if (status == Forward::Undefined) return false;
    if (status == Forward::Unbounded) return true;  // no information: keep the box
    const int r = roots_[e];
    const Interval root = v[r];
    v[r] = interval::intersect(v[r], Interval(0.0));
    if (v[r].is_empty()) return false;
    narrowed[r] = v[r].lo() != root.lo() || v[r].hi() != root.hi();
    auto mark = [&](int c, const Interval& before) {
        if (v[c].lo() != before.lo() || v[c].hi() != before.hi()) narrowed[c] = 1;
    };
    const int first = cone_begin_[e];
    for (int k = cone_begin_[e + 1] - 1; k >= cone_ops_[e]; --k) {
        const int i = cone_[k];
        const Op op = op_[i];
        if (!narrowed[i] && op != Op::Sqrt) continue;
        narrowed[i] = 0;
        const int a = a_[i], b = b_[i];
        const Interval va = v[a];
        const Interval vb = b >= 0 ? v[b] : Interval(0.0);
        bool ok = true;
        switch (op) {
            case Op::Var:
            case Op::Const: break;  // not in this range: the leaves come after the loop
            case Op::Add: ok = interval::project_add(v[i], v[a], v[b]); break;
            case Op::Sub: ok = interval::project_sub(v[i], v[a], v[b]); break;
            case Op::Mul: ok = interval::project_mul(v[i], v[a], v[b]); break;
            case Op::Div: ok = interval::project_div(v[i], v[a], v[b]); break;
            case Op::Sqr: ok = interval::project_sqr(v[i], v[a]); break;
            case Op::Sqrt: ok = interval::project_sqrt(v[i], v[a]); break;
            case Op::Neg: ok = interval::project_neg(v[i], v[a]); break;
            case Op::AddC: ok = interval::project_shift(v[i], v[a], scalar_[i]); break;
            case Op::MulC: ok = interval::project_scale(v[i], v[a], scalar_[i]); break;
        }
        if (!ok) {
            for (--k; k >= first; --k) narrowed[cone_[k]] = 0;  // leave the flags clear for the next call
            return false;
        }
        mark(a, va);
        if (b >= 0) mark(b, vb);
    }
    for (int k = cone_begin_[e]; k < cone_consts_[e]; ++k) {  // the variables a projection narrowed
        const int i = cone_[k];
        if (narrowed[i]) box[a_[i]] = v[i];
        narrowed[i] = 0;
    }
    for (int k = cone_consts_[e]; k < cone_ops_[e]; ++k) narrowed[cone_[k]] = 0;
    return true;
}

namespace {
// Reverse sweep of one cone: adj holds d root / d node on exit for every cone node. The root
// is the cone's last node (the highest slot among its operations, or a one-node cone).
template <class T>
void reverse(const std::vector<Op>& op, const std::vector<int>& a, const std::vector<int>& b,
             const std::vector<double>& scalar, const int* first, const int* last, const T* v, T* adj) {
    for (const int* p = first; p != last; ++p) adj[*p] = T(0.0);
    adj[*(last - 1)] = T(1.0);
    for (const int* p = last; p != first;) {
        const int i = *--p;
        const T d = adj[i];
        switch (op[i]) {
            case Op::Var:
            case Op::Const: break;
            case Op::Add: adj[a[i]] += d; adj[b[i]] += d; break;
            case Op::Sub: adj[a[i]] += d; adj[b[i]] -= d; break;
            case Op::Mul: adj[a[i]] += d * v[b[i]]; adj[b[i]] += d * v[a[i]]; break;
            case Op::Div:  // d(a/b)/db = -(a/b)/b
                adj[a[i]] += d / v[b[i]];
                adj[b[i]] -= d * (v[i] / v[b[i]]);
                break;
            case Op::Sqr: adj[a[i]] += d * (T(2.0) * v[a[i]]); break;
            case Op::Sqrt: adj[a[i]] += d / (T(2.0) * v[i]); break;
            case Op::Neg: adj[a[i]] -= d; break;
            case Op::AddC: adj[a[i]] += d; break;
            case Op::MulC: adj[a[i]] += scalar[i] * d; break;
        }
    }
}
inline bool bounded(double x) { return std::isfinite(x); }
inline bool bounded(const Interval& x) { return std::isfinite(x.lo()) && std::isfinite(x.hi()); }
}  // namespace

void Tape::jacobian(const double* x, double* f, double* J, Workspace& w, int rows) const {
    const int n = num_vars_, m = rows < 0 ? num_equations() : rows;
    std::fill(J, J + m * n, 0.0);
    for (int e = 0; e < m; ++e) {
        const int* first = cone_.data() + cone_begin_[e];
        const int* last = cone_.data() + cone_begin_[e + 1];
        if (forward(e, x, w.pv.data()) != Forward::Ok) {
            f[e] = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        f[e] = w.pv[roots_[e]];
        reverse(op_, a_, b_, scalar_, first, last, w.pv.data(), w.padj.data());
        for (const int* p = first; p != last; ++p)
            if (op_[*p] == Op::Var) J[e * n + a_[*p]] = w.padj[*p];
    }
}

// One forward pass over the equations and their derivatives (derivative.hpp). A failed
// division or root anywhere leaves J unusable, as documented.
bool Tape::jacobian(const Box& box, Interval* f, Interval* J, Workspace& w, int rows) const {
    const int n = num_vars_, m = rows < 0 ? num_equations() : rows;
    if (m == 0) return true;
    const Interval* v = w.v.data();
    if (forward_union(Pass::Jacobian, m, box, w.v.data()) != Forward::Ok) {
        std::fill(f, f + m, Interval::entire());
        return false;
    }
    bool ok = true;
    for (int e = 0; e < m; ++e) {
        f[e] = v[roots_[e]];
        for (int j = 0; j < n; ++j) {
            const int r = jac_roots_[e * n + j];
            J[e * n + j] = r >= 0 ? v[r] : Interval(0.0);
            ok = ok && bounded(J[e * n + j]);
        }
    }
    return ok;
}

// One forward pass over the equations at the centre and their slopes.
bool Tape::slopes(const Box& box, const double* centre, Interval* f_centre, Interval* S, Workspace& w, int rows) const {
    const int n = num_vars_, m = rows < 0 ? num_equations() : rows;
    if (m == 0) return true;
    const Interval* v = w.v.data();
    if (forward_union(Pass::Slopes, m, BoxAndCentre{box, centre, n}, w.v.data()) != Forward::Ok) {
        std::fill(f_centre, f_centre + m, Interval::entire());
        return false;
    }
    bool ok = true;
    for (int e = 0; e < m; ++e) {
        f_centre[e] = v[centre_roots_[e]];
        ok = ok && bounded(f_centre[e]);
        for (int j = 0; j < n; ++j) {
            const int r = slope_roots_[e * n + j];
            S[e * n + j] = r >= 0 ? v[r] : Interval(0.0);
            ok = ok && bounded(S[e * n + j]);
        }
    }
    return ok;
}

}  // namespace cdpr::expr
