#pragma once
// Interval Newton in Krawczyk's form, with the midpoint-inverse preconditioner C = mid(J(X))^-1:
//   K(X) = m - C f(m) + (I - C J(X)) (X - m),   m = mid(X).
// Every zero of f in X lies in K(X), so X can be replaced by X ∩ K(X); and K(X) ⊂ int X proves
// that X holds exactly one zero (the uniqueness certificate). The contracting step uses the
// slope matrix S(X, m) in place of J(X) (f(x) - f(m) = S(x, m)(x - m), expr/slope.hpp): it is
// valid for contraction and exclusion and about half as wide, which on the paper's Example 1
// cut the boxes from 204,015 to 75,867 and the time 2.6x. A slope proves existence only, so
// when the slope image lands inside the box the step re-runs the test with J over the new box,
// and only that certifies. Before the Krawczyk operator the
// step also applies the slope form f(X) ⊂ f(m) + S(X, m)(X - m) as a cheap exclusion test,
// and optionally a Hansen-Sengupta (preconditioned Gauss-Seidel) sweep, which contracts more
// than K on boxes where Newton cannot yet certify.
// When those equations are polynomials of degree <= 2 (R1), the step uses the exact expansion
// f(m + d) = f(m) + J(m) d + sum c_jl d_j d_l instead (quadratic_terms.hpp), preconditioned term by
// term: K(X) ⊂ m - C f(m) + (I - C J(m)) d - sum (C c_jl) d_j d_l, with d_j^2 in [0, r_j^2];
// the slope matrix S(X, m) = J(m) + H d / 2 and J(X) = J(m) + H d come from the same terms,
// preconditioned too, for Hansen-Sengupta and the uniqueness test; and f(m), J(m) from the
// coefficients (QuadraticTerms::at) when they are thin.
// Uses the first num_vars equations of the tape (the square system; any further ones are
// redundant and left to HC4). All buffers are members: one Krawczyk per thread, no allocation.
#include <array>
#include <optional>
#include <vector>

#include "cdpr/expr/tape.hpp"
#include "cdpr/interval/box.hpp"
#include "cdpr/solve/quadratic_terms.hpp"

namespace cdpr::solve {

class Krawczyk {
public:
    // hansen_sengupta: also contract with a Hansen-Sengupta sweep (the certificate stays K's).
    explicit Krawczyk(const expr::Tape& tape, bool hansen_sengupta = true);

    enum class Outcome { NoSolution, Unique, Unknown };
    // X <- X ∩ K(X). Unique: the (new) box holds exactly one zero.
    Outcome step(interval::Box& box, expr::Workspace& w);
    // The test alone on a given box (for inflation): K(box) ⊂ int(box).
    bool proves_unique(const interval::Box& box, expr::Workspace& w);
    // K(box) itself, with J(X) (what proves_unique compares), for epsilon-inflation; nullopt when
    // it cannot be formed (unbounded, singular midpoint matrix) or the box holds no zero.
    std::optional<interval::Box> image(const interval::Box& box, expr::Workspace& w);
    // For the smear bisector: an enclosure of the slopes S(X, m) over the box of the last step or
    // proves_unique (J(X) there on the path without quadratic terms), row-major, and whether it
    // was bounded.
    const interval::Interval* last_jacobian();
    bool last_jacobian_valid() const { return jacobian_valid_; }

private:
    // Slopes contract about twice as much; the uniqueness proof needs derivatives.
    enum class Enclosure { Slopes, Derivatives };
    // Computes K(box) into K_ from the given enclosure of f(X) - f(m); false when it is
    // unbounded or its midpoint matrix is singular.
    bool krawczyk_image(const interval::Box& box, expr::Workspace& w, bool& excluded, Enclosure enclosure);
    // The cheap exclusion tests before preconditioning: 0 ∉ f(m) + J_ (X - m), and with the
    // quadratic terms 0 ∉ f(m) + J(m) d + sum c_jl d_j d_l.
    bool excluded_first_order() const;
    double radius_product(int j, int l) const;
    bool excluded_second_order() const;
    // M = I - C J and C f(m); then, with the quadratic terms, their part (krawczyk.cpp).
    void first_order(const double (&C)[interval::kMaxDim][interval::kMaxDim], bool point);
    void second_order(const double (&C)[interval::kMaxDim][interval::kMaxDim], Enclosure enclosure, double* lower,
                      double* upper);

    // Jm_, Jr_ from J_: the midpoint-radius form first_order() and the inverse work on.
    void split_jacobian();

    const expr::Tape* tape_;
    int n_;
    std::array<interval::Interval, interval::kMaxDim * interval::kMaxDim> J_{};
    // J in midpoint-radius form (J in [Jm_ - Jr_, Jm_ + Jr_]); with thin quadratic terms only
    // these hold J(m) (from QuadraticTerms::at), and J_ is made from them on demand
    // (last_jacobian); on the tape's paths they are split from J_.
    std::array<double, interval::kMaxDim * interval::kMaxDim> Jm_{}, Jr_{};
    // M = I - C J(X): its entries' magnitudes, and M_ii (1 - M_ii: Hansen-Sengupta's divisors).
    std::array<double, interval::kMaxDim * interval::kMaxDim> M_mag_{};
    std::array<interval::Interval, interval::kMaxDim> fX_{}, fm_{}, K_{}, Cf_{}, H_{}, M_diag_{};
    std::array<double, interval::kMaxDim> r_{};  // r_j >= |X_j - m_j|
    std::optional<QuadraticTerms> quadratic_;
    // Per pair p and row i of C (at p * kMaxDim + i): bounds of |Q_ip|, max(Q_ip, 0), max(-Q_ip, 0).
    std::vector<double> Q_mag_, Q_pos_, Q_neg_;
    bool slopes_pending_ = false;  // Jm_, Jr_ hold J(m): last_jacobian() makes S(X, m) in J_
    bool hansen_sengupta_ = true;
    std::array<double, interval::kMaxDim> m_{};
    bool jacobian_valid_ = false;
};

}  // namespace cdpr::solve
