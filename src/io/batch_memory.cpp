#include "cdpr/io/batch_memory.hpp"

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace cdpr::io {

namespace {
std::optional<std::uint64_t> read_number(const char* path) {
    std::ifstream in(path);
    std::uint64_t v = 0;
    if (in >> v) return v;
    return std::nullopt;  // unreadable, or "max"
}

void lower(std::optional<std::uint64_t>& bound, std::uint64_t v) {
    if (!bound || v < *bound) bound = v;
}
}  // namespace

std::optional<std::uint64_t> available_memory_bytes() {
    std::optional<std::uint64_t> out;
    std::ifstream in("/proc/meminfo");
    std::string key, unit;
    std::uint64_t kb = 0;
    while (in >> key >> kb >> unit)
        if (key == "MemAvailable:") lower(out, kb * 1024);
    // A batch job's own limit (cgroup v2, as SLURM sets it) is usually far below the node's memory.
    const auto max = read_number("/sys/fs/cgroup/memory.max"), current = read_number("/sys/fs/cgroup/memory.current");
    if (max && current) lower(out, *max > *current ? *max - *current : 0);
    // And the process's address-space limit (ulimit -v), less what it maps already.
    struct rlimit as;
    if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
        std::ifstream statm("/proc/self/statm");
        std::uint64_t pages = 0;
        statm >> pages;
        const std::uint64_t mapped = pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
        lower(out, as.rlim_cur > mapped ? as.rlim_cur - mapped : 0);
    }
    return out;
}

std::optional<std::uint64_t> heap_in_use_bytes() {
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33))
    const struct mallinfo2 m = mallinfo2();
    const std::uint64_t used = static_cast<std::uint64_t>(m.uordblks) + static_cast<std::uint64_t>(m.hblkhd);
    if (used == 0) return std::nullopt;  // another allocator (a sanitizer's) answers for malloc
    return used;
#else
    return std::nullopt;
#endif
}

namespace {
std::string gigabytes(double bytes) {
    char s[32];
    std::snprintf(s, sizeof s, "%.1f GB", bytes / 1e9);
    return s;
}
}  // namespace

std::optional<std::string> batch_memory_error(std::uint64_t instances, std::uint64_t bytes_each, int copies,
                                              std::uint64_t available) {
    const double each = 1.25 * static_cast<double>(bytes_each) * copies;
    const double need = each * static_cast<double>(instances), usable = 0.9 * static_cast<double>(available);
    if (need <= usable) return std::nullopt;
    std::ostringstream m;
    m << "cables.batch: " << instances << " instances need about " << gigabytes(need) << " of memory ("
      << (bytes_each + 512) / 1024 << " kB each";
    if (copies > 1) m << ", on each of the " << copies << " ranks on this machine";
    m << ": a batch holds every instance's equations at once), but " << gigabytes(static_cast<double>(available))
      << " are available; split the batch into runs of at most "
      << static_cast<std::uint64_t>(usable / each) << " instances";
    return m.str();
}

}  // namespace cdpr::io
