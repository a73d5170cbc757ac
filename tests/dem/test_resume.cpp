// A die run taken up again from a checkpoint (issue 7, long runs) continues bitwise: from the
// fill, early and late loading, the dwell and unloading, the rows, snapshots and results after the
// checkpoint are those of the run that was never stopped. No files: the state goes through memory.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "granpress/dem/die_compaction.hpp"
#include "granpress/dem/die_run_state.hpp"
#include "test_material.hpp"

using namespace granpress;
using namespace granpress::dem;

namespace {

// 40 granules to 5 MPa with a dwell and unloading: every phase in about a second.
DieRunInput tiny_run() {
    DieRunInput in;
    in.material = test::mcc();
    in.die.diameter = 2e-3;
    in.fill.particle_count = 40;
    in.protocol.target_pressure = 5e6;
    in.protocol.punch_speed = 0.05;
    in.protocol.dwell = 2e-4;
    in.protocol.unload = true;
    in.settings.seed = 5;
    in.settings.time_step_factor = 0.02;
    in.settings.density_scaling = 1e4;
    in.settings.curve_samples = 200;
    in.settings.snapshot_densities = {0.35};
    return in;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same_row(const CurveRow& a, const CurveRow& b) {
    const BedState &x = a.bed, &y = b.bed;
    for (auto [u, v] : {std::pair{x.time, y.time}, {x.punch_position, y.punch_position}, {x.bed_height, y.bed_height},
                        {x.relative_density, y.relative_density}, {x.upper_punch_pressure, y.upper_punch_pressure},
                        {x.lower_punch_pressure, y.lower_punch_pressure}, {x.die_wall_pressure, y.die_wall_pressure},
                        {x.coordination_number, y.coordination_number},
                        {x.mechanical_coordination_number, y.mechanical_coordination_number},
                        {x.fraction_elastic, y.fraction_elastic}, {x.fraction_plastic, y.fraction_plastic},
                        {x.fraction_unloading, y.fraction_unloading}, {x.fraction_capped, y.fraction_capped},
                        {x.kinetic_energy, y.kinetic_energy}, {x.elastic_energy, y.elastic_energy},
                        {a.inertial_number, b.inertial_number}, {a.punch_work, b.punch_work}})
        if (!same_bits(u, v)) return false;
    return x.contacts == y.contacts && a.phase == b.phase;
}

struct Recorded {
    std::vector<CurveRow> rows;
    std::vector<std::string> snapshots;  // label and time of each
    DieRunResult result;
};

struct Taken {
    DieRunCheckpoint checkpoint;
    std::size_t rows = 0, snapshots = 0;  // emitted before it
};

DieObservers recording(Recorded& r) {
    DieObservers obs;
    obs.on_sample = [&r](const CurveRow& row) { r.rows.push_back(row); };
    obs.on_snapshot = [&r](const std::string& label, const Simulation& sim, const ReferenceBed&) {
        r.snapshots.push_back(label + " " + std::to_string(std::bit_cast<std::uint64_t>(sim.time())));
    };
    return obs;
}

}  // namespace

TEST_CASE("a die run resumed from a checkpoint in any phase continues bitwise", "[dem][checkpoint]") {
    const DieRunInput in = tiny_run();
    // The reference run, checkpointed every 97 steps: the checkpoints are copies of its state and
    // must not change it; of each phase the first and the last are kept.
    Recorded reference;
    DieObservers obs = recording(reference);
    long calls = 0;
    obs.checkpoint_due = [&] { return ++calls % 97 == 0; };
    std::map<std::pair<RunPhase, bool>, Taken> taken;  // (phase, last?)
    obs.on_checkpoint = [&](const DieRunCheckpoint& c) {
        const Taken t{c, reference.rows.size(), reference.snapshots.size()};
        taken.try_emplace({c.progress.phase, false}, t);
        taken.insert_or_assign({c.progress.phase, true}, t);
    };
    reference.result = run_die_compaction(in, obs);
    {
        Recorded plain;  // and the same run with no checkpoints at all
        plain.result = run_die_compaction(in, recording(plain));
        REQUIRE(plain.rows.size() == reference.rows.size());
        for (std::size_t k = 0; k < plain.rows.size(); ++k) REQUIRE(same_row(plain.rows[k], reference.rows[k]));
    }
    REQUIRE(taken.size() == 2 * run_phase_count);  // every phase was checkpointed at least once

    for (const auto& [key, t] : taken) {
        const auto& [phase, last] = key;
        INFO("resumed from the " << (last ? "last" : "first") << " checkpoint of " << run_phase_name(phase) << " at step "
                                 << t.checkpoint.simulation.steps);
        Recorded resumed;
        resumed.result = resume_die_compaction(in, recording(resumed), t.checkpoint);
        REQUIRE(t.rows + resumed.rows.size() == reference.rows.size());
        for (std::size_t k = 0; k < resumed.rows.size(); ++k) REQUIRE(same_row(resumed.rows[k], reference.rows[t.rows + k]));
        REQUIRE(t.snapshots + resumed.snapshots.size() == reference.snapshots.size());
        for (std::size_t k = 0; k < resumed.snapshots.size(); ++k)
            CHECK(resumed.snapshots[k] == reference.snapshots[t.snapshots + k]);
        const DieRunResult &a = resumed.result, &b = reference.result;
        for (auto [u, v] : {std::pair{a.peak_pressure, b.peak_pressure}, {a.peak_density, b.peak_density},
                            {a.final_density, b.final_density}, {a.elastic_recovery, b.elastic_recovery},
                            {a.dissipated, b.dissipated}, {a.min_stable_time_step, b.min_stable_time_step},
                            {a.max_inertial_number, b.max_inertial_number},
                            {a.max_kinetic_to_elastic, b.max_kinetic_to_elastic}, {a.fill.settle_time, b.fill.settle_time},
                            {a.initial.relative_density, b.initial.relative_density}})
            CHECK(same_bits(u, v));
        CHECK(a.compaction_steps == b.compaction_steps);
        CHECK(a.rebuilds == b.rebuilds);
        CHECK(a.contact_evaluations == b.contact_evaluations);
        CHECK(a.fill.steps == b.fill.steps);
        CHECK(a.filled_bed.size() == b.filled_bed.size());
    }
}

TEST_CASE("a Simulation made from a state neither rebuilds nor recomputes, and steps as the original", "[dem][checkpoint]") {
    const DieRunInput in = tiny_run();
    DieObservers obs;
    long calls = 0;
    std::optional<DieRunCheckpoint> loading;
    obs.checkpoint_due = [&] { return !loading && ++calls % 97 == 0; };
    obs.on_checkpoint = [&](const DieRunCheckpoint& c) {
        if (c.progress.phase == RunPhase::loading && c.progress.phase_steps > 3000) loading = c;
    };
    run_die_compaction(in, obs);
    REQUIRE(loading);
    const SimulationState& s = loading->simulation;
    const auto same = [](const auto& u, const auto& v) {
        return u.size() == v.size() && std::memcmp(u.data(), v.data(), u.size() * sizeof(u[0])) == 0;
    };
    Simulation a(in.material, s), b(in.material, s);
    CHECK(a.rebuild_count() == s.rebuilds);
    CHECK(same(a.particles().force, s.particles.force));
    CHECK(same(a.pairs().history, s.pairs.history));
    CHECK(a.pairs().size() > 0);
    for (int k = 0; k < 1000; ++k) a.step();
    for (int k = 0; k < 1000; ++k) b.step();
    CHECK(same(a.particles().position, b.particles().position));
    CHECK(same(a.particles().angular_velocity, b.particles().angular_velocity));
    CHECK(same(a.pairs().history, b.pairs().history));
    CHECK(same(a.state().position_at_rebuild, b.state().position_at_rebuild));
    CHECK(a.rebuild_count() == b.rebuild_count());
    CHECK(a.rebuild_count() > s.rebuilds);  // the steps crossed a rebuild
}
