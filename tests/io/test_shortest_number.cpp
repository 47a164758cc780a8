#include <catch2/catch.hpp>
#include <cstdlib>
#include <random>

#include "cdpr/io/shortest_number.hpp"

using cdpr::io::shortest;

TEST_CASE("a user's number is echoed as typed and reads back exactly", "[io]") {
    CHECK(shortest(2.8) == "2.8");
    CHECK(shortest(10.0) == "10");
    CHECK(shortest(0.1 + 0.2) == "0.30000000000000004");  // not what anyone typed: all its digits
    CHECK(shortest(1e300) == "1e+300");
    CHECK(shortest(-7.5) == "-7.5");
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1e6, 1e6);
    for (int i = 0; i < 10000; ++i) {
        const double v = u(rng);
        CHECK(std::strtod(shortest(v).c_str(), nullptr) == v);
    }
}
