// interval/angles.hpp: acos and atan2 enclosures hold the long double (x87, 64-bit mantissa)
// results of random arguments and of random points of random boxes; pi's enclosure holds
// long double pi.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "cdpr/interval/angles.hpp"

using cdpr::interval::Interval;

TEST_CASE("pi and 2 pi enclosures hold them", "[interval][angles]") {
    const long double pi = 3.141592653589793238462643383279502884L;
    CHECK(cdpr::interval::pi_enclosure().lo() <= pi);
    CHECK(cdpr::interval::pi_enclosure().hi() >= pi);
    CHECK(cdpr::interval::two_pi_enclosure().lo() <= 2 * pi);
    CHECK(cdpr::interval::two_pi_enclosure().hi() >= 2 * pi);
    CHECK(cdpr::interval::pi_enclosure().width() < 1e-14);
}

TEST_CASE("acos encloses every point of its argument", "[interval][angles]") {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int n = 0; n < 20000; ++n) {
        double a = u(rng), b = u(rng);
        if (n % 4 == 0) b = a;  // points
        const Interval x(std::min(a, b), std::max(a, b));
        const Interval r = cdpr::interval::acos(x);
        for (const double p : {x.lo(), x.hi(), x.mid()}) {
            const long double exact = acosl(static_cast<long double>(p));
            CHECK(r.lo() <= exact);
            CHECK(r.hi() >= exact);
        }
        CHECK(r.width() < 1e-13 + 4 * (std::acos(x.lo()) - std::acos(x.hi())));
    }
    CHECK(cdpr::interval::acos(Interval(1.5, 2.0)).is_empty());
    CHECK(cdpr::interval::acos(Interval(0.5, 3.0)).lo() == 0.0);  // the part in [-1, 1]
}

TEST_CASE("atan2 encloses the angle of every point of a box that misses the origin", "[interval][angles]") {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int boxes = 0;
    for (int n = 0; n < 20000; ++n) {
        const double cx = 3 * u(rng), cy = 3 * u(rng), w = n % 3 == 0 ? 0.0 : std::fabs(u(rng)) * (n % 2 ? 1e-9 : 0.5);
        const Interval x(cx - w, cx + w), y(cy - w, cy + w);
        const Interval r = cdpr::interval::atan2(y, x);
        if (x.lo() <= 0 && x.hi() >= 0 && y.lo() <= 0 && y.hi() >= 0) {
            CHECK(r.lo() == -INFINITY);
            continue;
        }
        ++boxes;
        for (int k = 0; k < 5; ++k) {
            const double px = x.lo() + (x.hi() - x.lo()) * (k / 4.0), py = y.hi() - (y.hi() - y.lo()) * ((k * 3 % 5) / 4.0);
            long double exact = atan2l(static_cast<long double>(py), static_cast<long double>(px));
            // The enclosure may be shifted by a turn: compare modulo 2 pi.
            const long double turn = 6.283185307179586476925286766559005768L;
            while (exact < r.lo() - 1e-9) exact += turn;
            while (exact > r.hi() + 1e-9) exact -= turn;
            CHECK(r.lo() <= exact);
            CHECK(r.hi() >= exact);
        }
        CHECK(r.width() < M_PI);
    }
    CHECK(boxes > 15000);
}
