#pragma once
// Where a driver (serial, MPI master or worker) gets the systems of a batch. A batch of 10^6
// instances cannot hold them all (a system's tapes take ~200 kB): a source may build each one
// when it is asked for and forget it later, and gives the box a search starts from without
// building anything.
#include <cstddef>
#include <memory>
#include <vector>

#include "cdpr/solve/system.hpp"

namespace cdpr::solve {

class SystemSource {
public:
    virtual ~SystemSource() = default;
    virtual std::size_t size() const = 0;
    // System k, built if need be; it stays alive while the pointer is held. Safe to call from
    // several threads at once.
    virtual std::shared_ptr<const System> system(std::size_t k) const = 0;
    // System k's domain (the box its search starts from), without building the system.
    virtual interval::Box domain(std::size_t k) const = 0;
};

// Systems that exist already, owned by the caller (a single problem, tests).
class SystemList final : public SystemSource {
public:
    explicit SystemList(std::vector<const System*> systems) : systems_(std::move(systems)) {}
    std::size_t size() const override { return systems_.size(); }
    std::shared_ptr<const System> system(std::size_t k) const override {
        return std::shared_ptr<const System>(std::shared_ptr<void>(), systems_.at(k));  // not owned
    }
    interval::Box domain(std::size_t k) const override { return systems_.at(k)->domain; }

private:
    std::vector<const System*> systems_;
};

}  // namespace cdpr::solve
