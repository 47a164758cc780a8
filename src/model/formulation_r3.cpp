#include "cdpr/model/formulation_r3.hpp"

#include "minor_equations.hpp"
#include "pose_system.hpp"
#include "pose_terms.hpp"

namespace cdpr::model {

namespace {
template <class T, class Lift>
std::array<T, 9> r3_equations(const CanonicalRobot& r, const T* y, Lift lift) {
    std::array<T, 9> f;
    const auto geometric = detail::geometric_equations<T>(r, y, lift);
    std::copy(geometric.begin(), geometric.end(), f.begin());
    for (int pole = 0; pole < 3; ++pole) f[6 + pole] = detail::moment_minor<T>(r, y, lift, pole);
    return f;
}
}  // namespace

solve::System build_r3(const CanonicalRobot& robot, const interval::Box& domain, bool redundant) {
    return detail::build_pose_system(domain, [&](const expr::Expr* y, auto lift) {
        const auto f = r3_equations<expr::Expr>(robot, y, lift);
        std::vector<expr::Expr> extra;
        if (redundant) {
            const auto r2 = detail::r2_paper_equations<expr::Expr>(robot, y, lift);
            extra = {r2[0], r2[1]};
        }
        return detail::tape_order(detail::platform_newton_rows(robot, y, lift), std::vector<expr::Expr>(f.begin(), f.end()),
                                  extra);
    });
}

std::vector<std::string> r3_equation_names(bool redundant) {
    return detail::tape_order_names({"5a", "5b", "5c", "6a", "6b", "6c", "15", "16", "17"},
                                    redundant ? std::vector<std::string>{"11b", "11c"} : std::vector<std::string>{});
}

std::array<double, 9> r3_residuals(const CanonicalRobot& robot, const double* pose) {
    return r3_equations<double>(robot, pose, detail::PointLift{});
}

}  // namespace cdpr::model
