// Die-wall friction by the slice column (DESIGN 1.6): Janssen on loading, reversed on unloading,
// the medium state being the column mean.
#include <catch2/catch.hpp>

#include <cmath>

#include "granpress/medium/die_wall.hpp"

using namespace granpress::medium;

TEST_CASE("Janssen column: the mean of the axial profile is the medium's stress, friction reverses", "[medium]") {
    const DieColumn die{10e-3, 4e-3, 0.25};
    const double stretch = 0.8, axial = 150e6, radial = 45e6;  // K = 0.3
    const double beta = 4.0 * 0.25 * 0.3 * 4e-3 * 0.8 / 10e-3;
    const PunchPressures load = punch_pressures(die, stretch, axial, radial, true);
    const PunchPressures unload = punch_pressures(die, stretch, axial, radial, false);
    CHECK(load.janssen_exponent == Approx(beta));
    CHECK(load.lower / load.upper == Approx(std::exp(-beta)).epsilon(1e-14));  // Plow = Pup exp(−4μwKH/D)
    CHECK(unload.lower / unload.upper == Approx(std::exp(beta)).epsilon(1e-14));
    // Mean over the height of P_upper exp(∓β z/H), by the midpoint rule on 10^5 slices.
    for (const PunchPressures& p : {load, unload}) {
        double mean = 0.0;
        const int n = 100000;
        for (int i = 0; i < n; ++i) mean += p.upper * std::exp(-p.janssen_exponent * (i + 0.5) / n);
        CHECK(mean / n == Approx(axial).epsilon(1e-9));
    }
    CHECK(load.upper > axial);
    CHECK(unload.upper < axial);
    const PunchPressures none = punch_pressures(DieColumn{}, stretch, axial, radial, true);
    CHECK(none.upper == axial);
    CHECK(none.lower == axial);
}
