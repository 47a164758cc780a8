#pragma once
// FNV-1a, 64 bits: a fast hash of bytes (not cryptographic), to tell a damaged or changed file
// from the one recorded. Incremental: fnv1a64(fnv1a64(kFnv1aStart, a), b) hashes a then b.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace cdpr::io {

inline constexpr std::uint64_t kFnv1aStart = 14695981039346656037ull;

inline std::uint64_t fnv1a64(std::uint64_t h, std::string_view bytes) {
    for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    return h;
}

}  // namespace cdpr::io
