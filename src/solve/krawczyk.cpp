#include "cdpr/solve/krawczyk.hpp"

#include <Eigen/Dense>
#include <stdexcept>

namespace cdpr::solve {

using interval::Box;
using interval::Interval;
using interval::kMaxDim;

namespace {
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxDim, kMaxDim>;
}

Krawczyk::Krawczyk(const expr::Tape& tape) : tape_(&tape), n_(tape.num_vars()) {
    if (tape.num_equations() != n_) throw std::invalid_argument("Krawczyk needs a square system");
}

bool Krawczyk::krawczyk_image(const Box& box, expr::Workspace& w, bool& excluded) {
    const int n = n_;
    excluded = false;
    jacobian_valid_ = tape_->jacobian(box, fX_.data(), J_.data(), w);
    if (!jacobian_valid_) return false;

    // C = mid(J)^-1 in double: any matrix is a valid preconditioner, so no rounding concern.
    Matrix mid(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) mid(i, j) = J_[i * n + j].mid();
    Eigen::PartialPivLU<Matrix> lu(mid);
    if (!(lu.rcond() > 1e-13)) return false;
    const Matrix C = lu.inverse();

    box.midpoint(m_);
    Box mbox(n);
    for (int i = 0; i < n; ++i) mbox[i] = Interval(m_[i]);
    for (int e = 0; e < n; ++e) fm_[e] = tape_->eval(e, mbox, w);

    Interval d[kMaxDim];  // X - m
    for (int j = 0; j < n; ++j) d[j] = box[j] - Interval(m_[j]);

    // Mean-value form: 0 must lie in f(m) + J(X)(X - m) for every equation.
    for (int e = 0; e < n; ++e) {
        Interval s = fm_[e];
        for (int j = 0; j < n; ++j) s += J_[e * n + j] * d[j];
        if (!s.contains_zero()) {
            excluded = true;
            return true;
        }
    }

    for (int i = 0; i < n; ++i) {
        Interval cf(0.0);
        for (int k = 0; k < n; ++k) cf += C(i, k) * fm_[k];
        Interval acc = Interval(m_[i]) - cf;
        for (int j = 0; j < n; ++j) {
            Interval cj(i == j ? 1.0 : 0.0);  // (I - C J)_ij
            for (int k = 0; k < n; ++k) cj -= C(i, k) * J_[k * n + j];
            acc += cj * d[j];
        }
        K_[i] = acc;
    }
    return true;
}

Krawczyk::Outcome Krawczyk::step(Box& box, expr::Workspace& w) {
    bool excluded = false;
    if (!krawczyk_image(box, w, excluded)) return Outcome::Unknown;
    if (excluded) return Outcome::NoSolution;
    bool inside = true;
    for (int i = 0; i < n_; ++i) {
        inside = inside && box[i].interior_contains(K_[i]);
        box[i] = interval::intersect(box[i], K_[i]);
        if (box[i].is_empty()) return Outcome::NoSolution;
    }
    return inside ? Outcome::Unique : Outcome::Unknown;
}

bool Krawczyk::proves_unique(const Box& box, expr::Workspace& w) {
    bool excluded = false;
    if (!krawczyk_image(box, w, excluded) || excluded) return false;
    for (int i = 0; i < n_; ++i)
        if (!box[i].interior_contains(K_[i])) return false;
    return true;
}

}  // namespace cdpr::solve
