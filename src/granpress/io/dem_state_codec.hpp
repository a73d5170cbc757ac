#pragma once
// The binary encoding of a die run's state (dem/die_run_state.hpp) for checkpoints: every field,
// doubles by their exact bits, in a fixed order, so that a run continued from the decoded state
// takes the same steps as the one it was taken from. Decoding checks that the sizes and indices
// agree (a store index past the particles would crash a step) and throws InputError otherwise.
// A field added to one of these structs must be added here and the checkpoint format version raised:
// static_asserts on the structs' sizes in the .cpp are the reminder.
#include <vector>

#include "granpress/dem/die_run_state.hpp"
#include "granpress/io/byte_codec.hpp"

namespace granpress::io {

void put(ByteWriter& w, const dem::SimulationState& s);
void get(ByteReader& r, dem::SimulationState& s);

void put(ByteWriter& w, const dem::DieRunProgress& p);
void get(ByteReader& r, dem::DieRunProgress& p);

void put(ByteWriter& w, const std::vector<dem::CurveRow>& rows);
void get(ByteReader& r, std::vector<dem::CurveRow>& rows);

void put(ByteWriter& w, const std::vector<dem::SphereSpec>& bed);
void get(ByteReader& r, std::vector<dem::SphereSpec>& bed);

}  // namespace granpress::io
