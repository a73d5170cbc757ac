#pragma once
// The binary encoding of the DEM engine's state (dem::SimulationState) for checkpoints: every
// field, doubles by their exact bits, in a fixed order, so that a Simulation made from the decoded
// state takes the same steps as the one it was taken from. Decoding checks that sizes and indices
// agree (a store index past the particles would crash a step) and throws InputError otherwise.
// A field added to one of these structs must be added here and the checkpoint format version
// raised: static_asserts on the structs' sizes in the .cpp are the reminder.
#include "granpress/dem/simulation_state.hpp"
#include "granpress/io/byte_codec.hpp"

namespace granpress::io {

void put(ByteWriter& w, const dem::SimulationState& s);
void get(ByteReader& r, dem::SimulationState& s);

void put(ByteWriter& w, const dem::DieWalls& walls);
void get(ByteReader& r, dem::DieWalls& walls);

}  // namespace granpress::io
