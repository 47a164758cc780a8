#pragma once
// A batch holds every instance's problem (its equations on tapes, its filters) in memory at once,
// on every rank, for the whole run: about 240 kB per instance with R1 (10,000 instances: 2.4 GB).
// Rather than have a large batch killed by the kernel after minutes of setup, make_problems
// measures what one instance takes and refuses, with one line, a batch that cannot fit.
#include <cstdint>
#include <optional>
#include <string>

namespace cdpr::io {

// What this process may still allocate, in bytes: the least of MemAvailable (/proc/meminfo), the
// cgroup's memory.max less memory.current (a batch job's limit) and the address-space limit
// (ulimit -v) less what the process maps; nothing where none can be read (not Linux).
std::optional<std::uint64_t> available_memory_bytes();

// The heap in use now (glibc's mallinfo2), in bytes; nothing where unknown (another C library, or
// a sanitizer's allocator: the check is then skipped).
std::optional<std::uint64_t> heap_in_use_bytes();

// Why `instances` problems of `bytes_each` (measured on one instance), held by `copies` processes
// on this machine (MPI ranks), do not fit in 90 % of `available` bytes; nothing when they fit.
// Counts a quarter more for the searches and buffers each instance also gets.
std::optional<std::string> batch_memory_error(std::uint64_t instances, std::uint64_t bytes_each, int copies,
                                              std::uint64_t available);

}  // namespace cdpr::io
