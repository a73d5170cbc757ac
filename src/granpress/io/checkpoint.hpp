#pragma once
// Checkpoints of `granpress dem` (issue 7, long runs): everything a run needs to go on — its
// inputs, the engine's and the run loop's state, the curve rows and snapshots so far, the
// wall-clock time so far — in one binary file in the run directory. It is written under a
// temporary name, synced and renamed over the previous one, so a run killed at any moment leaves
// either the previous checkpoint or the new one, whole.
//
// Format version 1, little-endian, doubles as their IEEE-754 bits:
//   bytes 0-7    magic 89 47 50 43 4B 0D 0A 1A ("\x89GPCK\r\n\x1a", as PNG: binary, and a
//                line-ending translation shows)
//   bytes 8-11   format version (u32)
//   bytes 12-19  payload length in bytes (u64)
//   bytes 20-23  CRC-32 (IEEE) of the payload (u32)
//   payload      sections, each a 4-character tag, a u64 length and its bytes, in this order:
//                META granpress version; INPT the inputs (card texts, packing, flags);
//                SIMU dem::SimulationState; PROG dem::DieRunProgress; ROWS the curve rows so far;
//                SNAP the snapshots so far; TIME wall-clock seconds so far and resume count.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "granpress/dem/die_run_state.hpp"
#include "granpress/io/dem_output.hpp"
#include "granpress/io/dem_run_inputs.hpp"

namespace granpress::io {

inline constexpr std::uint32_t checkpoint_format_version = 3;
inline constexpr const char* checkpoint_file_name = "checkpoint.bin";

struct DemCheckpoint {
    std::string granpress_version;  // of the build that wrote it
    DemRunInputs inputs;
    dem::DieRunCheckpoint run;
    std::vector<dem::CurveRow> curve;       // every row sampled so far
    std::vector<SnapshotEntry> snapshots;   // every snapshot written so far
    double wall_seconds = 0.0;  // wall-clock time of the run up to this checkpoint, summed over its pieces
    long resumes = 0;           // how many times the run was taken up again before it
};

std::string encode_checkpoint(const DemCheckpoint& checkpoint);
// InputError "<name>: <reason>": not a checkpoint, another format version, truncated, checksum
// mismatch, or a state whose sizes do not agree.
DemCheckpoint decode_checkpoint(std::string_view bytes, const std::string& name);

void write_checkpoint(const std::string& path, const DemCheckpoint& checkpoint);
DemCheckpoint read_checkpoint(const std::string& path);

}  // namespace granpress::io
