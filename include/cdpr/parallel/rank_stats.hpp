#pragma once
// What one rank did during a distributed solve (summary.json "ranks").
#include <sys/resource.h>

#include <cstdint>

namespace cdpr::parallel {

struct RankStats {
    int rank = 0;
    std::uint64_t jobs = 0;            // jobs run (worker) or handled (master)
    std::uint64_t boxes = 0;           // boxes processed in Search::run
    double busy_s = 0.0;               // time searching (worker) or handling messages (master)
    double idle_s = 0.0;               // time waiting for a message
    double cpu_s = 0.0;                // CPU time the process used (getrusage), waiting included
    std::uint64_t messages_sent = 0;
    std::uint64_t bytes_sent = 0;
    std::uint64_t max_rss_kb = 0;      // the process's peak resident size (getrusage), kB

    template <class Archive>
    void serialize(Archive& ar, unsigned /*version*/) {
        ar & rank & jobs & boxes & busy_s & idle_s & cpu_s & messages_sent & bytes_sent & max_rss_kb;
    }
};

// CPU time (user + system) this process has used so far.
inline double process_cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// The largest resident size this process has had so far, kB (Linux's ru_maxrss unit).
inline std::uint64_t peak_rss_kb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss > 0 ? static_cast<std::uint64_t>(u.ru_maxrss) : 0;
}

}  // namespace cdpr::parallel
