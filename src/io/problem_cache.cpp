#include "cdpr/io/problem_cache.hpp"

#include <stdexcept>
#include <string>

#include "cdpr/io/shortest_number.hpp"

namespace cdpr::io {

namespace {

// Calls `f`, a DgpProblem's std::invalid_argument turned into a ConfigError naming the instance.
template <class F>
auto located(const Config& config, std::size_t p, F&& f) {
    try {
        return f();
    } catch (const std::invalid_argument& e) {
        if (!config.batch) throw ConfigError(config.locate(e.what()));
        const std::size_t k = p / config.problems_per_instance();
        const auto& l = config.lengths[k];
        throw ConfigError(config.locate("cables.batch: instance " + std::to_string(k) + " (lengths " + shortest(l[0]) +
                                        ", " + shortest(l[1]) + ", " + shortest(l[2]) + "): " + e.what()));
    }
}

}  // namespace

ProblemCache::ProblemCache(const Config& config, std::size_t keep) : config_(&config), keep_(keep < 1 ? 1 : keep) {
    // The first instance's problems in full (what no box check sees: equation names), then
    // every problem's boxes.
    for (std::size_t p = 0; p < config.problems_per_instance() && p < size(); ++p) problem(p);
    for (std::size_t p = config.problems_per_instance(); p < size(); ++p) domain(p);
}

std::shared_ptr<const model::DgpProblem> ProblemCache::problem(std::size_t p) const {
    if (p >= size()) throw std::out_of_range("ProblemCache: problem " + std::to_string(p) + " of " + std::to_string(size()));
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        for (auto it = kept_.begin(); it != kept_.end(); ++it)
            if (it->first == p) {
                kept_.splice(kept_.begin(), kept_, it);
                return it->second;
            }
    }
    auto made = located(*config_, p, [&] { return std::make_shared<const model::DgpProblem>(config_->sub_problem(p)); });
    const std::lock_guard<std::mutex> lock(mutex_);
    kept_.emplace_front(p, made);
    if (kept_.size() > keep_) kept_.pop_back();
    return made;
}

std::shared_ptr<const solve::System> ProblemCache::system(std::size_t p) const {
    std::shared_ptr<const model::DgpProblem> made = problem(p);
    return {made, &made->system()};  // keeps the problem alive
}

interval::Box ProblemCache::domain(std::size_t p) const {
    if (p >= size()) throw std::out_of_range("ProblemCache: problem " + std::to_string(p) + " of " + std::to_string(size()));
    return located(*config_, p, [&] { return model::DgpProblem::start_box(config_->sub_problem(p)); });
}

}  // namespace cdpr::io
