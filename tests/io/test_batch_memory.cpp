// The batch memory check: what fits is accepted, what does not is refused with the figures a user
// needs (the need, what one instance takes, what is available, how many instances would fit).
#include <catch2/catch.hpp>

#include "cdpr/io/batch_memory.hpp"
#include "cdpr/io/config.hpp"
#include "cdpr/io/run_report.hpp"

using namespace cdpr;

TEST_CASE("a batch that fits in 90 % of the memory is accepted, a larger one refused with its figures", "[io]") {
    const std::uint64_t each = 200 * 1024;  // bytes per instance, 250 kB with the quarter for searches
    const std::uint64_t available = 10'000'000'000ULL;
    const std::uint64_t fits = static_cast<std::uint64_t>(0.9 * available / (1.25 * each));
    CHECK_FALSE(io::batch_memory_error(fits, each, 1, available));
    const auto too_many = io::batch_memory_error(fits + 1000, each, 1, available);
    REQUIRE(too_many);
    CHECK_THAT(*too_many, Catch::Contains("cables.batch: " + std::to_string(fits + 1000) + " instances") &&
                              Catch::Contains("200 kB each") && Catch::Contains("10.0 GB are available") &&
                              Catch::Contains("at most " + std::to_string(fits) + " instances"));
    // Ranks on one machine each hold the whole batch.
    CHECK_FALSE(io::batch_memory_error(fits / 4, each, 4, available));
    const auto ranks = io::batch_memory_error(fits / 2, each, 4, available);
    REQUIRE(ranks);
    CHECK_THAT(*ranks, Catch::Contains("on each of the 4 ranks"));
}

TEST_CASE("this machine's memory and heap are read", "[io]") {
    const auto available = io::available_memory_bytes();
    REQUIRE(available);  // Linux
    CHECK(*available > 0);
    const auto heap = io::heap_in_use_bytes();
#if defined(__SANITIZE_ADDRESS__)
    CHECK_FALSE(heap);  // AddressSanitizer's allocator: glibc's counters read 0, so no figure
    return;
#endif
    REQUIRE(heap);
    std::vector<char> block(50'000'000, 1);
    const auto more = io::heap_in_use_bytes();
    REQUIRE(more);
    CHECK(*more >= *heap + 50'000'000 - 4096);
    CHECK(block[123] == 1);
}
