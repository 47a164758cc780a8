#include "cdpr/model/formulation.hpp"

#include "cdpr/model/formulation_r1.hpp"
#include "cdpr/model/formulation_r3.hpp"

namespace cdpr::model {

const char* to_string(Formulation f) {
    switch (f) {
        case Formulation::R1: return "R1";
        case Formulation::R2: return "R2";
        case Formulation::R3: return "R3";
    }
    return "?";
}

bool parse_formulation(const std::string& s, Formulation& out) {
    for (Formulation f : {Formulation::R1, Formulation::R2, Formulation::R3})
        if (s == to_string(f)) {
            out = f;
            return true;
        }
    return false;
}

solve::System build_system(Formulation f, const CanonicalRobot& robot, const interval::Box& domain, bool redundant,
                           R2Tensions r2) {
    switch (f) {
        case Formulation::R1: return build_r1(robot, domain, redundant);
        case Formulation::R2: return build_r2(robot, domain, redundant, r2);
        case Formulation::R3: return build_r3(robot, domain, redundant);
    }
    return {};
}

std::vector<std::string> equation_names(Formulation f, bool redundant, R2Tensions r2) {
    switch (f) {
        case Formulation::R1: return r1_equation_names(redundant);
        case Formulation::R2: return r2_equation_names(redundant, r2);
        case Formulation::R3: return r3_equation_names(redundant);
    }
    return {};
}

std::vector<std::string> default_hc4_equations(Formulation f, bool redundant, R2Tensions r2) {
    // (5) first, then the tape's equations from (6) on, without Newton's rows 5a'-5c' (HC4
    // revises (5) instead, see pose_terms.hpp) and, for R2 and R3, without the three minors.
    const std::vector<std::string> all = equation_names(f, redundant, r2);
    std::vector<std::string> names = {"5a", "5b", "5c"};
    for (std::size_t i = 3; i < all.size(); ++i)
        if (!(f != Formulation::R1 && i >= 6 && i < 9) && all[i] != "5a" && all[i] != "5b" && all[i] != "5c")
            names.push_back(all[i]);
    return names;
}

}  // namespace cdpr::model
