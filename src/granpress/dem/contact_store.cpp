#include "granpress/dem/contact_store.hpp"

namespace granpress::dem {

void PairContacts::rebuild(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
                           std::size_t particle_count) {
    // Sorted merge of the old store with the new candidate list, counted first so that the
    // store holds exactly what it uses (issue 4: heap per particle).
    std::size_t kept = 0;
    {
        std::size_t o = 0;
        for (const auto& [i, j] : pairs) {
            for (; o < first.size() && std::pair{first[o], second[o]} < std::pair{i, j}; ++o) kept += !history[o].empty();
            if (o < first.size() && first[o] == i && second[o] == j) ++o;
        }
        for (; o < first.size(); ++o) kept += !history[o].empty();
    }
    std::vector<std::uint32_t> new_first, new_second;
    std::vector<ContactHistory> new_history;
    new_first.reserve(pairs.size() + kept);
    new_second.reserve(pairs.size() + kept);
    new_history.reserve(pairs.size() + kept);
    std::size_t o = 0;
    auto keep_old = [&](std::size_t k) {
        new_first.push_back(first[k]);
        new_second.push_back(second[k]);
        new_history.push_back(history[k]);
    };
    for (const auto& [i, j] : pairs) {
        while (o < first.size() && std::pair{first[o], second[o]} < std::pair{i, j}) {
            if (!history[o].empty()) keep_old(o);  // alive history outside the skin: keep it
            ++o;
        }
        new_first.push_back(i);
        new_second.push_back(j);
        if (o < first.size() && first[o] == i && second[o] == j) {
            new_history.push_back(history[o]);
            ++o;
        } else {
            new_history.push_back({});
        }
    }
    for (; o < first.size(); ++o)
        if (!history[o].empty()) keep_old(o);
    first = std::move(new_first);
    second = std::move(new_second);
    history = std::move(new_history);
    const std::size_t n = first.size();
    forces.assign(n, {});
    normal_force.assign(n, 0.0);
    regime.assign(n, contact::Regime::separated);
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
