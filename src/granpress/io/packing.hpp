#pragma once
// Packings in and out (issue 4): CSV `x_m, y_m, z_m, radius_m`, and a LAMMPS data file
// (atom_style sphere) of the same bed so that it can be run in another code.
#include <string>
#include <vector>

#include "granpress/dem/die_compaction.hpp"

namespace granpress::io {

std::vector<dem::SphereSpec> read_packing_csv(const std::string& path);
void write_packing_csv(const std::string& path, const std::vector<dem::SphereSpec>& bed);
// Box: the die's bounding box from z = 0 to `height`; `density` the true solid density.
void write_lammps_data(const std::string& path, const std::vector<dem::SphereSpec>& bed, double die_radius,
                       double height, double density, const std::string& title);

}  // namespace granpress::io
