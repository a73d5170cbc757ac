#pragma once
// ParaView output of DEM snapshots: one VTK unstructured grid of vertices per snapshot
// (ASCII .vtu) and a .pvd index with their times.
#include <string>
#include <vector>

#include "granpress/dem/snapshot.hpp"

namespace granpress::io {

void write_particles_vtu(const std::string& path, const dem::ParticleSnapshot& s);

struct PvdEntry {
    double time = 0.0;
    std::string file;  // relative to the .pvd
};
void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries);

}  // namespace granpress::io
