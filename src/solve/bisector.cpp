#include "cdpr/solve/bisector.hpp"

#include <cstring>

namespace cdpr::solve {

std::size_t choose_bisection_variable(Bisector rule, const interval::Box& box, const interval::Interval* J, int m,
                                      const bool* candidate) {
    const std::size_t n = box.size();
    auto allowed = [&](std::size_t j) { return candidate == nullptr || candidate[j]; };
    std::size_t widest = n;
    for (std::size_t j = 0; j < n; ++j)
        if (allowed(j) && (widest == n || box[j].width() > box[widest].width())) widest = j;
    if (widest == n) widest = box.widest();  // no candidate: the caller's contract is broken
    if (rule == Bisector::LargestFirst || J == nullptr) return widest;
    std::size_t best = widest;
    double best_smear = -1.0;
    for (std::size_t j = 0; j < n; ++j) {
        const double w = box[j].width();
        if (!allowed(j) || w <= 0.0) continue;
        double s = 0.0;
        for (int e = 0; e < m; ++e) s += J[e * n + j].mag();
        s *= w;
        if (s > best_smear) {
            best_smear = s;
            best = j;
        }
    }
    return best;
}

const char* to_string(Bisector b) { return b == Bisector::Smear ? "smear" : "largest_first"; }

bool parse_bisector(const std::string& s, Bisector& out) {
    if (s == "largest_first") out = Bisector::LargestFirst;
    else if (s == "smear") out = Bisector::Smear;
    else return false;
    return true;
}

}  // namespace cdpr::solve
