#pragma once
// The problems of a config (Config::sub_problem: one per instance, or four with slack cables),
// built when asked for and forgotten when not used for a while: a problem's tapes and filters
// take ~200 kB and a millisecond to build, so a batch of 10^6 instances holds a few of them
// (the `keep` used last, plus those whose pointers are held), never all. Every problem is
// checked up front without building it (DgpProblem::start_box: microseconds), and the first
// instance's are built, so a bad config fails before any search; DgpProblem's
// std::invalid_argument becomes a located ConfigError. The Config must outlive the cache.
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <utility>

#include "cdpr/io/config.hpp"
#include "cdpr/model/dgp_problem.hpp"
#include "cdpr/solve/system_source.hpp"

namespace cdpr::io {

class ProblemCache final : public solve::SystemSource {
public:
    explicit ProblemCache(const Config& config, std::size_t keep = 16);

    std::size_t size() const override { return config_->problem_count(); }
    // Problem p, built if it is not kept; safe from several threads (two may build it at once).
    std::shared_ptr<const model::DgpProblem> problem(std::size_t p) const;
    std::shared_ptr<const solve::System> system(std::size_t p) const override;
    interval::Box domain(std::size_t p) const override;

private:
    const Config* config_;
    std::size_t keep_;
    mutable std::mutex mutex_;
    mutable std::list<std::pair<std::size_t, std::shared_ptr<const model::DgpProblem>>> kept_;  // front = used last
};

}  // namespace cdpr::io
