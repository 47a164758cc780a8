#include "cdpr/solve/newton_polish.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace cdpr::solve {

double max_residual(const expr::Tape& tape, const std::vector<double>& x, expr::Workspace& w) {
    std::vector<double> f(static_cast<std::size_t>(tape.num_vars()));
    for (int e = 0; e < tape.num_vars(); ++e) f[e] = tape.eval(e, x.data(), w);
    return max_magnitude(f.data(), f.size());
}

double newton_polish(const expr::Tape& tape, const interval::Box& region, std::vector<double>& x,
                     expr::Workspace& w, int max_iterations) {
    const int n = tape.num_vars(), m = n;  // the square system
    Eigen::MatrixXd J(m, n);
    Eigen::VectorXd f(m);
    std::vector<double> Jrow(static_cast<std::size_t>(m) * n), fv(m), trial(n);
    double best = max_residual(tape, x, w);
    for (int it = 0; it < max_iterations && best > 0.0; ++it) {
        tape.jacobian(x.data(), fv.data(), Jrow.data(), w, m);
        for (int e = 0; e < m; ++e) {
            f(e) = fv[e];
            for (int j = 0; j < n; ++j) J(e, j) = Jrow[e * n + j];
        }
        const Eigen::VectorXd dx = J.colPivHouseholderQr().solve(-f);
        for (int j = 0; j < n; ++j) trial[j] = x[j] + dx(j);
        if (!region.contains(trial)) break;
        const double r = max_residual(tape, trial, w);
        if (!(r < best)) break;
        best = r;
        x = trial;
    }
    return best;
}

}  // namespace cdpr::solve
