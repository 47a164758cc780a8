// How long the master's non-spinning wait (parallel/message_wait.hpp) takes to notice a message,
// and what CPU it uses meanwhile. Run with two ranks on one machine:
//   mpirun --allow-run-as-root -np 2 build/tests/bench/bench_wait_latency [ROUNDS [MIN_US MAX_US]]
// Rank 1 sleeps a random 0-5 ms, stamps the steady clock (system-wide on Linux) and sends;
// rank 0 waits with BackoffWait and stamps when the probe sees the message.
#include <algorithm>
#include <boost/mpi.hpp>
#include <chrono>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

#include "cdpr/parallel/message_wait.hpp"
#include "cdpr/parallel/rank_stats.hpp"

int main(int argc, char** argv) {
    boost::mpi::environment env(argc, argv);
    boost::mpi::communicator comm;
    const int rounds = argc > 1 ? std::atoi(argv[1]) : 300;
    using Clock = std::chrono::steady_clock;
    if (comm.size() != 2) {
        if (comm.rank() == 0) std::fprintf(stderr, "run with exactly 2 ranks\n");
        return 2;
    }
    if (comm.rank() == 1) {
        std::mt19937 rng(1);
        std::uniform_int_distribution<int> delay_us(0, 5000);
        for (int r = 0; r < rounds; ++r) {
            comm.recv(0, 1);  // go
            std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
            const double stamp = std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
            comm.send(0, 2, stamp);
        }
        return 0;
    }
    cdpr::parallel::BackoffWait waiter;  // the defaults unless given
    if (argc > 3) {
        waiter.min_sleep = std::chrono::microseconds(std::atoi(argv[2]));
        waiter.max_sleep = std::chrono::microseconds(std::atoi(argv[3]));
    }
    std::vector<double> latency_us;
    double waiting_s = 0.0;
    const double cpu0 = cdpr::parallel::process_cpu_seconds();
    for (int r = 0; r < rounds; ++r) {
        comm.send(1, 1);
        const auto from = Clock::now();
        waiter.wait(comm, 1);
        const auto seen = Clock::now();
        waiting_s += std::chrono::duration<double>(seen - from).count();
        double stamp = 0.0;
        comm.recv(1, 2, stamp);
        latency_us.push_back(1e6 * (std::chrono::duration<double>(seen.time_since_epoch()).count() - stamp));
    }
    const double cpu = cdpr::parallel::process_cpu_seconds() - cpu0;
    std::sort(latency_us.begin(), latency_us.end());
    std::printf("backoff %lld-%lld us: ", static_cast<long long>(waiter.min_sleep.count()),
                static_cast<long long>(waiter.max_sleep.count()));
    std::printf("wake-up latency over %d messages: median %.0f us, 90%% %.0f us, max %.0f us\n", rounds,
                latency_us[latency_us.size() / 2], latency_us[latency_us.size() * 9 / 10], latency_us.back());
    std::printf("rank 0 CPU while waiting: %.3f s of %.3f s waited (%.1f%% of a core)\n", cpu, waiting_s,
                100.0 * cpu / waiting_s);
}
