// The medium's size classes: the Gauss rule of the surface measure, exact mean volume.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "granpress/material/size_distribution.hpp"

using namespace granpress;

namespace {
SizeDistribution sieve_fraction() {
    SizeDistribution s;
    s.shape = SizeShape::uniform_by_volume;
    s.min_diameter = 200e-6;
    s.max_diameter = 710e-6;
    return s;
}
}  // namespace

TEST_CASE("size classes carry the surface moments <d^k>_S exactly for k < 2n (uniform by volume)", "[material][size]") {
    // Uniform by volume: n(d) ∝ d^-3, surface measure ∝ d^-1, so <d^k>_S = (b^k − a^k)/(k ln(b/a)).
    const SizeDistribution s = sieve_fraction();
    const double a = s.min_diameter, b = s.max_diameter;
    for (int n : {1, 2, 3, 6}) {
        const auto classes = s.to_classes(n);
        REQUIRE(classes.size() == static_cast<std::size_t>(n));
        // A class's surface share is its volume fraction / d (surface ∝ n d², volume ∝ n d³).
        double surface = 0.0, volume = 0.0;
        for (const auto& c : classes) {
            surface += c.volume_fraction / c.diameter;
            volume += c.volume_fraction;
        }
        CHECK(volume == Approx(1.0).epsilon(1e-14));
        for (int k = 1; k < 2 * n; ++k) {
            double moment = 0.0;
            for (const auto& c : classes) moment += c.volume_fraction / c.diameter * std::pow(c.diameter, k) / surface;
            INFO("n = " << n << ", k = " << k);
            CHECK(moment == Approx((std::pow(b, k) - std::pow(a, k)) / (k * std::log(b / a))).epsilon(1e-11));
        }
    }
}

TEST_CASE("the mean granule volume by number is exact, whatever the classes", "[material][size]") {
    // Uniform by volume: <d³>/<1> = ∫d^0 / ∫d^-3 = (b − a) / ((a^-2 − b^-2)/2).
    const SizeDistribution s = sieve_fraction();
    const double a = s.min_diameter, b = s.max_diameter;
    const double d3 = (b - a) / (0.5 * (1.0 / (a * a) - 1.0 / (b * b)));
    CHECK(s.mean_particle_volume() == Approx(std::numbers::pi / 6.0 * d3).epsilon(1e-9));
    SizeDistribution mono;
    mono.diameter = 400e-6;
    CHECK(mono.mean_particle_volume() == Approx(std::numbers::pi / 6.0 * 6.4e-11).epsilon(1e-15));
}
