// The DEM memory estimate that guards the filling (issue 7) must bound what the engine really
// holds at its densest state, and a bed that does not fit must be refused before filling.
#include <catch2/catch.hpp>

#include "granpress/core/error.hpp"
#include "granpress/core/memory_budget.hpp"
#include "granpress/dem/die_compaction.hpp"
#include "granpress/dem/memory_estimate.hpp"
#include "test_material.hpp"

using namespace granpress;
using namespace granpress::dem;

namespace {
DieRunInput dense_run() {
    DieRunInput in;
    in.material = test::mcc();
    in.die.diameter = 2.5e-3;
    in.fill.particle_count = 150;
    in.protocol.target_pressure = 100e6;  // dense: the most contacts per granule the engine sees
    in.protocol.punch_speed = 0.05;
    in.protocol.unload = false;
    in.settings.seed = 3;
    in.settings.time_step_factor = 0.02;
    in.settings.density_scaling = 1e4;
    in.settings.damping_ratio = 0.05;
    in.settings.curve_samples = 50;
    return in;
}
}  // namespace

TEST_CASE("DEM memory estimate bounds the engine's heap at the peak of a dense compaction", "[dem][memory]") {
    const DieRunInput in = dense_run();
    std::size_t measured = 0;
    double peak_density = 0.0;
    DieObservers obs;
    obs.on_snapshot = [&](const std::string& label, const Simulation& sim, const ReferenceBed&) {
        if (label == "peak") measured = sim.memory_bytes();
    };
    const DieRunResult result = run_die_compaction(in, obs);
    peak_density = result.peak_density;
    REQUIRE(measured > 0);
    REQUIRE(peak_density > 0.8);
    const double estimate = estimated_memory_bytes(result.particle_count);
    INFO("measured " << measured << " B, estimate " << estimate << " B");
    CHECK(static_cast<double>(measured) <= estimate);
    // An upper bound, not a wild one: within 4x of the real figure.
    CHECK(estimate <= 4.0 * static_cast<double>(measured));
}

TEST_CASE("DEM: a bed that cannot fit the memory budget is refused before filling", "[dem][memory]") {
    DieRunInput in = dense_run();
    in.fill.particle_count = 100'000'000;
    set_memory_budget(std::size_t{24} << 30);
    try {
        (void)run_die_compaction(in, {});
        set_memory_budget(0);
        FAIL("no InputError");
    } catch (const InputError& e) {
        set_memory_budget(0);
        const std::string m = e.what();
        CHECK_THAT(m, Catch::Contains("a DEM bed of 100000000 granules needs about"));
        CHECK_THAT(m, Catch::Contains("GiB"));
        CHECK_THAT(m, Catch::Contains("reduce [die] particle_count"));
    }
}
