#include "cdpr/solve/hc4_contractor.hpp"

#include <numeric>

namespace cdpr::solve {

Hc4Contractor::Hc4Contractor(const expr::Tape& tape, std::vector<int> equations, double ratio, int max_rounds)
    : tape_(&tape), equations_(std::move(equations)), ratio_(ratio), max_rounds_(max_rounds) {
    if (equations_.empty()) {
        equations_.resize(tape.num_equations());
        std::iota(equations_.begin(), equations_.end(), 0);
    }
}

bool Hc4Contractor::contract(interval::Box& box, expr::Workspace& w, int& rounds) const {
    const std::size_t n = box.size();
    double before[interval::kMaxDim];
    for (rounds = 1; rounds <= max_rounds_; ++rounds) {
        for (std::size_t i = 0; i < n; ++i) before[i] = box[i].width();
        for (const int e : equations_)
            if (!tape_->revise(e, box, w)) return false;
        bool again = false;
        for (std::size_t i = 0; i < n && !again; ++i)
            again = box[i].width() < (1.0 - ratio_) * before[i];
        if (!again) break;
    }
    return true;
}

}  // namespace cdpr::solve
