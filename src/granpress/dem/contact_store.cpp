#include "granpress/dem/contact_store.hpp"

#include <algorithm>
#include <limits>

#include <omp.h>

namespace granpress::dem {
namespace {
constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

// Sized to n without the geometric growth of resize (which could double the capacity: the heap per
// particle, issue 4); the old elements are not kept.
template <class T> void make_size(std::vector<T>& v, std::size_t n) {
    if (v.capacity() < n) {
        v.clear();
        v.reserve(n);
    }
    v.resize(n);
}
}  // namespace

void PairContacts::rebuild(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
                           std::size_t particle_count, bool threaded) {
    // A sorted merge of the old store with the new candidate list. The store and the list are both
    // sorted by first particle, so each thread merges the pairs of one block of first particles, in
    // two passes: it counts what its block keeps, then writes it at its offset (counted first, so
    // that the store holds exactly what it uses: issue 4, heap per particle). A thread so writes about
    // the pairs it evaluates next, which start in its cache; the store is the same whatever the
    // thread count.
    std::vector<std::uint32_t> new_first, new_second;
    std::vector<ContactHistory> new_history;
    std::vector<std::size_t> output_begin;
#pragma omp parallel if (threaded)
    {
        const auto threads = static_cast<std::size_t>(omp_get_num_threads());
        const auto t = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
        output_begin.assign(threads + 1, 0);
        // Both sorted by (first, second): the block is where its first particles start and end.
        const auto from = static_cast<std::uint32_t>(particle_count * t / threads);
        const auto to = static_cast<std::uint32_t>(particle_count * (t + 1) / threads);
        const auto candidates_begin = std::lower_bound(pairs.begin(), pairs.end(), std::pair{from, 0u});
        const auto candidates_end = std::lower_bound(pairs.begin(), pairs.end(), std::pair{to, 0u});
        const auto old_begin = static_cast<std::size_t>(std::lower_bound(first.begin(), first.end(), from) - first.begin());
        const auto old_end = static_cast<std::size_t>(std::lower_bound(first.begin(), first.end(), to) - first.begin());
        // Visits the block's store in order: keep(i, j, old) for each candidate (old: its entry in
        // the old store, or none) and for each old pair outside the list whose history is alive.
        auto merge = [&](auto&& keep) {
            std::size_t o = old_begin;
            for (auto c = candidates_begin; c != candidates_end; ++c) {
                const auto [i, j] = *c;
                for (; o < old_end && std::pair{first[o], second[o]} < std::pair{i, j}; ++o)
                    if (!history[o].empty()) keep(first[o], second[o], o);  // alive outside the skin: kept
                if (o < old_end && first[o] == i && second[o] == j) keep(i, j, o++);
                else keep(i, j, none);
            }
            for (; o < old_end; ++o)
                if (!history[o].empty()) keep(first[o], second[o], o);
        };
        std::size_t count = 0;
        merge([&](std::uint32_t, std::uint32_t, std::size_t) { ++count; });
        output_begin[t + 1] = count;
#pragma omp barrier
#pragma omp single
        {
            for (std::size_t k = 0; k < threads; ++k) output_begin[k + 1] += output_begin[k];
            const std::size_t n = output_begin[threads];
            new_first.resize(n);
            new_second.resize(n);
            new_history.resize(n);
            // The last evaluation's outcome is not read here: only sized, and cleared below.
            make_size(forces, n);
            make_size(normal_force, n);
            make_size(regime, n);
        }
        std::size_t out = output_begin[t];
        merge([&](std::uint32_t i, std::uint32_t j, std::size_t old) {
            new_first[out] = i;
            new_second[out] = j;
            new_history[out] = old == none ? ContactHistory{} : history[old];
            forces[out] = {};
            normal_force[out] = 0.0;
            regime[out++] = contact::Regime::separated;
        });
    }
    first = std::move(new_first);
    second = std::move(new_second);
    history = std::move(new_history);
    index_particles(particle_count);
}

void PairContacts::index_particles(std::size_t particle_count) {
    const std::size_t n = first.size();
    particle_offset.assign(particle_count + 1, 0);
    for (std::size_t c = 0; c < n; ++c) {
        ++particle_offset[first[c] + 1];
        ++particle_offset[second[c] + 1];
    }
    for (std::size_t p = 0; p < particle_count; ++p) particle_offset[p + 1] += particle_offset[p];
    particle_entry.assign(2 * n, 0);
    std::vector<std::uint32_t> fill(particle_offset.begin(), particle_offset.end() - 1);
    for (std::size_t c = 0; c < n; ++c) {
        const auto index = static_cast<std::uint32_t>(c);
        particle_entry[fill[first[c]]++] = index << 1 | 1u;
        particle_entry[fill[second[c]]++] = index << 1;
    }
}

}  // namespace granpress::dem
