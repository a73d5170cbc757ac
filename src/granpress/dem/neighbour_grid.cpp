#include "granpress/dem/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <omp.h>

#include "granpress/core/lanes.hpp"

namespace granpress::dem {

std::vector<std::pair<std::uint32_t, std::uint32_t>> find_neighbour_pairs(const std::vector<Vec3>& position,
                                                                          const std::vector<double>& radius,
                                                                          double skin, bool threaded) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    const std::size_t n = position.size();
    if (n < 2) return pairs;
    Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    Vec3 hi{-lo.x, -lo.y, -lo.z};
    double r_max = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        lo = {std::min(lo.x, position[i].x), std::min(lo.y, position[i].y), std::min(lo.z, position[i].z)};
        hi = {std::max(hi.x, position[i].x), std::max(hi.y, position[i].y), std::max(hi.z, position[i].z)};
        r_max = std::max(r_max, radius[i]);
    }
    // Cells half as wide as the largest cut-off 2 r_max + skin, and each sphere searches only the
    // cells its own reach R_i + r_max + skin overlaps: a small granule of a wide sieve cut looks
    // at a few times less volume than in the 27 cells of the largest cut-off (the list is the same).
    // Never more than 1024 cells along an axis: a cloud spread out wide gets wider cells.
    const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    const double cell = std::max(r_max + 0.5 * skin, extent / 1000.0), per_cell = 1.0 / cell;
    auto cells_along = [&](double a, double b) { return static_cast<long>(std::floor((b - a) / cell)) + 1; };
    const long nx = cells_along(lo.x, hi.x), ny = cells_along(lo.y, hi.y), nz = cells_along(lo.z, hi.z);
    // Monotone in the coordinate (a product with a positive constant is, under rounding), which is
    // all the search needs: the cells of a sphere's reach hold every sphere within it.
    auto index_along = [&](double v, double a, long count) {
        return std::clamp(static_cast<long>((v - a) * per_cell), 0L, count - 1);
    };
    std::vector<long> cell_of(n);
    std::vector<std::uint32_t> count(static_cast<std::size_t>(nx * ny * nz) + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const long c = (index_along(position[i].z, lo.z, nz) * ny + index_along(position[i].y, lo.y, ny)) * nx +
                       index_along(position[i].x, lo.x, nx);
        cell_of[i] = c;
        ++count[static_cast<std::size_t>(c) + 1];
    }
    for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
    // The spheres in cell order, field by field: a row of cells along x is one contiguous run, read
    // a lane pack at a time (core/lanes.hpp). The fields run a pack past the last sphere, so that the
    // last row's last pack stays inside them; lanes past a row's end are masked off.
    const std::size_t padded = n + lane_count;
    std::vector<double> member_x(padded, 0.0), member_y(padded, 0.0), member_z(padded, 0.0), member_radius(padded, 0.0);
    std::vector<double> member_index(padded, 0.0);  // exact in a double, so that lanes compare it
    {
        std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t m = fill[static_cast<std::size_t>(cell_of[i])]++;
            member_x[m] = position[i].x;
            member_y[m] = position[i].y;
            member_z[m] = position[i].z;
            member_radius[m] = radius[i];
            member_index[m] = static_cast<double>(i);
        }
    }
    const Lanes lane_number([](auto l) { return static_cast<double>(l); });
    auto load = [](const std::vector<double>& field, std::size_t m) {
        Lanes v;
        v.copy_from(field.data() + m, stdx::element_aligned);
        return v;
    };
    // Each thread searches one contiguous block of first particles and the blocks are joined in
    // order: the same sorted list as one thread would make, for any thread count.
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> blocks;
#pragma omp parallel if (threaded)
    {
        const auto threads = static_cast<std::size_t>(omp_get_num_threads());
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
        blocks.resize(threads);
        // Filled here and moved into `blocks` at the end: the vectors' own fields sit side by side in
        // `blocks`, and every emplace_back into them there made the threads' cores pass that cache line
        // to and fro (reference bed on two threads: 500 and 497 us per thread's half against 763 for
        // one thread's whole; 382 and 355 us with the block kept here).
        std::vector<std::pair<std::uint32_t, std::uint32_t>> block;
        std::vector<std::uint32_t> partners;
        for (std::size_t i = n * t / threads; i < n * (t + 1) / threads; ++i) {
            // Every partner j is closer than R_i + R_j + skin ≤ reach along each axis; the margin
            // covers the rounding of x ± reach.
            const double reach = (radius[i] + r_max + skin) * (1.0 + 1e-9);
            const Vec3& xi = position[i];
            const long x0 = index_along(xi.x - reach, lo.x, nx), x1 = index_along(xi.x + reach, lo.x, nx);
            const long y0 = index_along(xi.y - reach, lo.y, ny), y1 = index_along(xi.y + reach, lo.y, ny);
            const long z0 = index_along(xi.z - reach, lo.z, nz), z1 = index_along(xi.z + reach, lo.z, nz);
            // A pack's partners (the norm2 and cut of one pair, lane by lane) are written in lane order
            // and kept by advancing the count, or overwritten: whether a member is one is a coin toss
            // (about half have a lower index).
            const auto self = static_cast<double>(i);
            const BasicVec3<Lanes> centre{xi.x, xi.y, xi.z};
            std::size_t found = 0;
            for (long z = z0; z <= z1; ++z)
                for (long y = y0; y <= y1; ++y) {
                    const auto row = static_cast<std::size_t>((z * ny + y) * nx);
                    const std::uint32_t first = count[row + x0], last = count[row + x1 + 1];
                    if (partners.size() < found + (last - first) + lane_count)
                        partners.resize(found + (last - first) + lane_count);
                    for (std::uint32_t m = first; m < last; m += lane_count) {
                        const BasicVec3<Lanes> other{load(member_x, m), load(member_y, m), load(member_z, m)};
                        const Lanes cut = radius[i] + load(member_radius, m) + skin;
                        const LaneMask partner = lane_number < static_cast<double>(last - m) &&
                                                 load(member_index, m) > self && norm2(other - centre) < cut * cut;
                        if (!any(partner)) continue;
                        for (std::size_t l = 0; l < lane_count; ++l) {
                            partners[found] = static_cast<std::uint32_t>(member_index[m + l]);
                            found += lane(partner, l);
                        }
                    }
                }
            const auto end = partners.begin() + static_cast<std::ptrdiff_t>(found);
            std::sort(partners.begin(), end);
            for (auto j = partners.begin(); j != end; ++j) block.emplace_back(static_cast<std::uint32_t>(i), *j);
        }
        blocks[t] = std::move(block);
    }
    std::size_t total = 0;
    for (const auto& b : blocks) total += b.size();
    pairs.reserve(total);
    for (const auto& b : blocks) pairs.insert(pairs.end(), b.begin(), b.end());
    return pairs;
}

}  // namespace granpress::dem
