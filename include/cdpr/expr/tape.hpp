#pragma once
// A flat, compiled form of a set of equations f_e(x) = 0 built in a Graph: arrays of opcodes and
// child slots in topological order, one slot per node, and for each equation the list of the
// nodes it depends on (its cone: its leaves, then its operations in topological order). Every
// evaluation is a loop over those arrays (over the operations with a switch on the opcode): no
// allocation (scratch space lives in a Workspace the caller owns) and no virtual call. One tape
// gives point and interval evaluation, HC4-revise (forward-backward projection of one equation
// onto a box), and the Jacobian: by reverse-mode differentiation at a point, and over a box from
// symbolic derivatives that live on the tape too.
#include <cstdint>
#include <utility>
#include <vector>

#include "cdpr/expr/expr.hpp"
#include "cdpr/interval/box.hpp"

namespace cdpr::expr {

// Scratch space for one thread using a Tape.
struct Workspace {
    std::vector<interval::Interval> v, adj;
    std::vector<double> pv, padj;
    std::vector<char> narrowed;  // revise(): nodes narrowed in its backward pass, 0 between calls
};

class Tape {
public:
    Tape() = default;
    // `equations` are the roots; `num_vars` the number of unknowns (variable indices < num_vars).
    Tape(const Graph& g, const std::vector<Expr>& equations, int num_vars);

    int num_vars() const { return num_vars_; }
    int num_equations() const { return static_cast<int>(roots_.size()); }
    int num_nodes() const { return static_cast<int>(op_.size()); }
    void prepare(Workspace& w) const;  // sizes a workspace for this tape

    // Enclosure of f_e over the box (entire if a division by an interval holding 0 occurs).
    interval::Interval eval(int e, const interval::Box& box, Workspace& w) const;
    double eval(int e, const double* x, Workspace& w) const;
    // The same for the first `rows` equations at once into f (one pass over their shared nodes).
    void eval(const interval::Box& box, interval::Interval* f, Workspace& w, int rows = -1) const;

    // HC4-revise: narrows `box` to the hull of the part of it where f_e = 0 can hold, by one
    // forward and one backward pass over the equation's cone. False when that part is empty.
    bool revise(int e, interval::Box& box, Workspace& w) const;

    // f(x) and its Jacobian for the first `rows` equations (-1: all), row-major rows x num_vars.
    void jacobian(const double* x, double* f, double* J, Workspace& w, int rows = -1) const;
    // Enclosures of f and of its Jacobian over the box. Returns false when some entry is
    // unbounded (division by or square root near zero), in which case J must not be used.
    bool jacobian(const interval::Box& box, interval::Interval* f, interval::Interval* J,
                  Workspace& w, int rows = -1) const;

    // The first `rows` equations at the centre c (a point, here usually mid(box)) and their
    // slope matrix S(box, c) (slope.hpp): f(x) - f(c) in S (x - c) for every x in the box.
    // False when some entry is unbounded or undefined, in which case f_centre and S must not be used.
    bool slopes(const interval::Box& box, const double* centre, interval::Interval* f_centre, interval::Interval* S,
                Workspace& w, int rows = -1) const;

    // Indices of the variables equation e depends on, ascending.
    std::vector<int> variables_of(int e) const;
    // Indices of the variables d f_e / d x_j depends on as a formula, ascending (empty when it is
    // identically 0): d^2 f_e / dx_j dx_l is identically 0 for every other l.
    std::vector<int> variables_of_derivative(int e, int j) const;
    // The degree of f_e as a polynomial in the variables (0 for a constant), or -1 when it is not
    // one (a division by, or a square root of, a non-constant).
    int polynomial_degree(int e) const;

private:
    enum class Forward { Ok, Unbounded, Undefined };
    template <class T, class Input>
    Forward forward(const int* first, const int* last, const Input& x, T* v) const;
    template <class T, class Input>
    Forward forward(const int* vars, const int* consts, const int* ops, const int* last, const Input& x, T* v) const;
    template <class T, class Input>
    Forward forward(int e, const Input& x, T* v) const;
    // One forward pass over the union of the cones of equations [0, rows): each node once.
    template <class T, class Input>
    Forward forward_rows(int rows, const Input& x, T* v) const;

    int num_vars_ = 0;
    std::vector<Op> op_;
    std::vector<int> a_, b_;         // child slots (or variable index for Var)
    std::vector<interval::Interval> const_;
    std::vector<double> const_mid_;
    std::vector<double> scalar_;     // c of AddC and MulC
    std::vector<int> roots_;
    std::vector<int> cone_begin_;    // cone of e: cone_[cone_begin_[e] .. cone_begin_[e+1])
    std::vector<int> cone_consts_;   // where its variables end and its constants begin
    std::vector<int> cone_ops_;      // where its constants end and its operations begin
    std::vector<int> cone_;
    // d f_e / d x_j at jac_roots_[e * num_vars + j] (-1: identically 0); the slope of f_e in x_j
    // at slope_roots_[e * num_vars + j] (-1: identically 0) and f_e at the centre at
    // centre_roots_[e].
    std::vector<int> jac_roots_;
    std::vector<int> slope_roots_, centre_roots_;
    // The nodes one pass over equations [0, rows) evaluates (leaves first), kept for the two
    // counts the solver uses (all equations, the square system's num_vars); any other is made on
    // demand. One list per kept count rather than per prefix: the tape is most of a problem's
    // memory, and a batch holds one problem per instance.
    enum class Pass { Eval, Jacobian, Slopes };
    // Nodes ordered by leaves_first(): variables [0, consts), constants [consts, ops), then
    // the operations.
    struct NodeList {
        std::vector<int> nodes;
        int consts = 0, ops = 0;
    };
    struct RowUnion {
        NodeList all, square;
    };
    RowUnion unions_[3];
    NodeList make_union(Pass pass, int rows) const;
    std::pair<int, int> leaves_first(std::vector<int>& nodes, int begin) const;
    template <class T, class Input>
    Forward forward_union(Pass pass, int rows, const Input& x, T* v) const;
};

}  // namespace cdpr::expr
