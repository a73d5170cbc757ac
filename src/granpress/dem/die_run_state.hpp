#pragma once
// A die run between two steps (issue 7, long runs): the engine's state and everything the run
// loop carries from one step to the next, so that run_die_compaction can stop anywhere (a
// checkpoint) and resume_die_compaction continue with the same arithmetic. Plain structs, no
// I/O: io/checkpoint writes and reads them.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "granpress/dem/die_compaction.hpp"
#include "granpress/dem/filling.hpp"
#include "granpress/dem/simulation_state.hpp"
#include "granpress/dem/snapshot.hpp"

namespace granpress::dem {

enum class RunPhase : std::uint8_t { filling = 0, loading = 1, dwell = 2, unloading = 3 };
inline constexpr int run_phase_count = 4;

inline constexpr std::string_view run_phase_name(RunPhase p) {
    switch (p) {
    case RunPhase::filling: return "filling";
    case RunPhase::loading: return "loading";
    case RunPhase::dwell: return "dwell";
    case RunPhase::unloading: return "unloading";
    }
    return "?";
}

struct DieRunProgress {
    RunPhase phase = RunPhase::filling;
    long phase_steps = 0;  // steps of the current compaction phase so far (the loops' k)
    DieRunResult result;   // what is known so far; timings are the sums over the pieces of the run
    Settling settling;     // while filling
    // Compaction, fixed when it starts.
    ReferenceBed reference;
    long sample_interval = 1;  // steps between curve rows
    long dwell_steps = 0;
    long steps_at_start = 0, rebuilds_at_start = 0, evaluations_at_start = 0;
    double work_at_start = 0.0, energy_at_start = 0.0, gravity_energy_at_start = 0.0;
    double initial_height = 0.0;  // h0: the bed height when loading starts, m
    double solid_height = 0.0;    // solid volume / punch area, m
    std::size_t next_snapshot = 0;       // into the sorted snapshot densities
    std::vector<CurveRow> loading_rows;  // for the quasi-static diagnostics at the peak
};

struct DieRunCheckpoint {
    SimulationState simulation;
    DieRunProgress progress;
};

}  // namespace granpress::dem
