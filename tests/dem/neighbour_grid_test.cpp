// The cell-grid search against the definition: every pair i < j with |x_j − x_i| < R_i + R_j + skin,
// found by trying all pairs, for a wide sieve cut (the search box follows each sphere's own reach).
#include <catch2/catch.hpp>

#include <random>

#include "granpress/dem/neighbour_grid.hpp"

using namespace granpress;
using namespace granpress::dem;

namespace {

using PairList = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

PairList all_pairs_within(const std::vector<Vec3>& x, const std::vector<double>& r, double skin) {
    PairList out;
    for (std::uint32_t i = 0; i < x.size(); ++i)
        for (std::uint32_t j = i + 1; j < x.size(); ++j) {
            const double cut = r[i] + r[j] + skin;
            if (norm2(x[j] - x[i]) < cut * cut) out.emplace_back(i, j);
        }
    return out;
}

}  // namespace

TEST_CASE("the neighbour search finds exactly the pairs within R_i + R_j + skin", "[dem][neighbours]") {
    std::mt19937_64 rng(7);
    // Radii 100–355 µm (the MCC sieve cut), at about the density of a packed bed, in a flat box
    // (offset from the origin, and one sphere far out so the grid is not a cube).
    std::uniform_real_distribution<double> radius(100e-6, 355e-6), across(-5e-3, 5e-3), up(1e-3, 2.5e-3);
    for (const double skin : {0.0, 20e-6, 300e-6}) {
        std::vector<Vec3> x;
        std::vector<double> r;
        for (int k = 0; k < 2000; ++k) {
            x.push_back({across(rng), across(rng), up(rng)});
            r.push_back(radius(rng));
        }
        x.push_back({0.0, 0.0, 12e-3});
        r.push_back(355e-6);
        const PairList expected = all_pairs_within(x, r, skin);
        INFO("skin " << skin << " m: " << expected.size() << " pairs");
        REQUIRE(expected.size() > 2000);
        CHECK(find_neighbour_pairs(x, r, skin, false) == expected);
        CHECK(find_neighbour_pairs(x, r, skin, true) == expected);
    }
}
