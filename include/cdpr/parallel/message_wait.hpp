#pragma once
// Waiting for a message without spinning a core. Open MPI's blocking receive busy-polls, which
// on a machine with as many ranks as cores halves the workers' speed; instead probe, and sleep
// between probes, starting at min_sleep and doubling up to max_sleep while nothing arrives.
// The wake-up latency is at most max_sleep plus one probe.
#include <boost/mpi/communicator.hpp>
#include <boost/mpi/status.hpp>
#include <chrono>
#include <optional>
#include <thread>

namespace cdpr::parallel {

struct BackoffWait {
    std::chrono::microseconds min_sleep{20};
    std::chrono::microseconds max_sleep{500};

    // Blocks until a message from `source` (any_source allowed) with any tag is pending.
    boost::mpi::status wait(const boost::mpi::communicator& comm, int source) const {
        return *wait(comm, source, [] { return false; });
    }
    // The same, but gives up (nullopt) as soon as give_up() is true; it is asked between probes.
    template <class GiveUp>
    std::optional<boost::mpi::status> wait(const boost::mpi::communicator& comm, int source, GiveUp give_up) const {
        auto sleep = min_sleep;
        for (;;) {
            if (auto s = comm.iprobe(source, boost::mpi::any_tag)) return *s;
            if (give_up()) return std::nullopt;
            std::this_thread::sleep_for(sleep);
            sleep = std::min(sleep * 2, max_sleep);
        }
    }
};

}  // namespace cdpr::parallel
