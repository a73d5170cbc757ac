#pragma once
// The binary encoding of a die run's loop state (dem::DieRunProgress: phase, counters, results so
// far, reference bed), of curve rows and of sphere lists, for checkpoints; the same rules as
// dem_state_codec.hpp (every field, exact bits, checked on the way in, a format version per change).
#include <vector>

#include "granpress/dem/die_run_state.hpp"
#include "granpress/io/byte_codec.hpp"

namespace granpress::io {

void put(ByteWriter& w, const dem::DieRunProgress& p);
void get(ByteReader& r, dem::DieRunProgress& p);

void put(ByteWriter& w, const std::vector<dem::CurveRow>& rows);
void get(ByteReader& r, std::vector<dem::CurveRow>& rows);

void put(ByteWriter& w, const std::vector<dem::SphereSpec>& bed);
void get(ByteReader& r, std::vector<dem::SphereSpec>& bed);

}  // namespace granpress::io
