#include "cdpr/model/formulation_r2.hpp"

#include "minor_equations.hpp"
#include "pose_system.hpp"

namespace cdpr::model {

namespace {
template <class T, class Lift>
std::array<T, 9> r2_all(const CanonicalRobot& r, const T* y, Lift lift, R2Tensions rows) {
    std::array<T, 9> f;
    const auto geometric = detail::geometric_equations<T>(r, y, lift);
    const auto eliminated = rows == R2Tensions::Forces ? detail::r2_force_equations<T>(r, y, lift)
                                                       : detail::r2_paper_equations<T>(r, y, lift);
    std::copy(geometric.begin(), geometric.end(), f.begin());
    std::copy(eliminated.begin(), eliminated.end(), f.begin() + 6);
    return f;
}
}  // namespace

solve::System build_r2(const CanonicalRobot& robot, const interval::Box& domain, bool redundant, R2Tensions rows) {
    return detail::build_pose_system(domain, [&](const expr::Expr* y, auto lift) {
        const auto f = r2_all<expr::Expr>(robot, y, lift, rows);
        std::vector<expr::Expr> extra;
        if (redundant)
            for (int pole : {1, 2}) extra.push_back(detail::moment_minor<expr::Expr>(robot, y, lift, pole));
        return detail::tape_order(detail::platform_newton_rows(robot, y, lift), std::vector<expr::Expr>(f.begin(), f.end()),
                                  extra);
    });
}

std::vector<std::string> r2_equation_names(bool redundant, R2Tensions rows) {
    std::vector<std::string> names = {"5a", "5b", "5c", "6a", "6b", "6c"};
    if (rows == R2Tensions::Forces) names.insert(names.end(), {"11d", "11e", "11f"});
    else names.insert(names.end(), {"11b", "11c", "11f"});
    return detail::tape_order_names(names, redundant ? std::vector<std::string>{"16", "17"} : std::vector<std::string>{});
}

std::array<double, 9> r2_residuals(const CanonicalRobot& robot, const double* pose, R2Tensions rows) {
    return r2_all<double>(robot, pose, detail::PointLift{}, rows);
}

}  // namespace cdpr::model
