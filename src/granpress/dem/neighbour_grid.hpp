#pragma once
// Cell-grid neighbour search (DESIGN 1.7): all pairs i < j with centre distance below
// R_i + R_j + skin, sorted by (i, j) so that the contact store and every sum over contacts
// have one order whatever the thread count. `threaded`: split the search between the OpenMP
// threads (the same list either way).
#include <cstdint>
#include <utility>
#include <vector>

#include "granpress/core/vec3.hpp"

namespace granpress::dem {

std::vector<std::pair<std::uint32_t, std::uint32_t>> find_neighbour_pairs(const std::vector<Vec3>& position,
                                                                          const std::vector<double>& radius,
                                                                          double skin, bool threaded = false);

}  // namespace granpress::dem
