#include "granpress/dem/renumbering.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace granpress::dem {
namespace {

double component(const Vec3& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

// A position that is not finite has no cell and no side of a plane (and would break the sorts' ordering).
bool all_finite(const std::vector<Vec3>& x) {
    return std::all_of(x.begin(), x.end(), [](const Vec3& at) {
        return std::isfinite(at.x) && std::isfinite(at.y) && std::isfinite(at.z);
    });
}

}  // namespace

int slab_axis(const Particles& particles) {
    const auto& x = particles.position;
    const auto& radius = particles.radius;
    if (x.empty() || !all_finite(x)) return 2;
    std::vector<double> along(x.size());
    long fewest = -1;
    int best = 2;
    for (const int axis : {2, 0, 1}) {
        for (std::size_t i = 0; i < x.size(); ++i) along[i] = component(x[i], axis);
        auto middle = along.begin() + static_cast<std::ptrdiff_t>(along.size() / 2);
        std::nth_element(along.begin(), middle, along.end());
        const double median = *middle;
        long straddling = 0;
        for (std::size_t i = 0; i < x.size(); ++i) straddling += std::abs(component(x[i], axis) - median) < radius[i];
        if (fewest < 0 || straddling < fewest) {
            fewest = straddling;
            best = axis;
        }
    }
    return best;
}

std::vector<std::uint32_t> spatial_order(const Particles& particles, double cell, int axis) {
    if (axis < 0 || axis > 2) throw std::invalid_argument("spatial_order: the slab axis is 0, 1 or 2");
    const int row = axis == 1 ? 0 : 1, last = 3 - axis - row;
    const auto& x = particles.position;
    std::vector<std::uint32_t> order(x.size());
    std::iota(order.begin(), order.end(), 0u);
    if (!all_finite(x)) return order;  // left as it is
    std::vector<std::array<double, 3>> key;
    key.reserve(x.size());
    for (const Vec3& at : x)
        key.push_back({std::floor(component(at, axis) / cell), std::floor(component(at, row) / cell),
                       std::floor(component(at, last) / cell)});
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
    return order;
}

namespace {

template <class T> std::vector<T> permuted(const std::vector<T>& v, const std::vector<std::uint32_t>& order) {
    std::vector<T> out;
    out.reserve(v.size());
    for (const std::uint32_t old : order) out.push_back(v[old]);
    return out;
}

// 0 − v rather than −v: a zero stays +0.0, as the engine's invariants for apart contacts want.
Vec3 reversed(const Vec3& v) { return Vec3{} - v; }

}  // namespace

SimulationState renumbered(const SimulationState& state, const std::vector<std::uint32_t>& order) {
    const std::size_t n = state.particles.size();
    std::vector<std::uint32_t> new_of(n, static_cast<std::uint32_t>(n));
    if (order.size() != n) throw std::invalid_argument("renumbered: the order does not list every particle");
    for (std::uint32_t k = 0; k < n; ++k) {
        if (order[k] >= n || new_of[order[k]] != n) throw std::invalid_argument("renumbered: the order is no permutation");
        new_of[order[k]] = k;
    }
    SimulationState s;
    s.settings = state.settings;
    s.walls = state.walls;
    const Particles& p = state.particles;
    s.particles = {permuted(p.position, order), permuted(p.velocity, order), permuted(p.angular_velocity, order),
                   permuted(p.force, order),    permuted(p.torque, order),   permuted(p.radius, order),
                   permuted(p.mass, order),     permuted(p.inertia, order)};
    s.position_at_rebuild = permuted(state.position_at_rebuild, order);
    s.stability_ratio = permuted(state.stability_ratio, order);

    // Pairs: renamed, turned round where the ends swap, and sorted by (first, second) again.
    const PairContacts& c = state.pairs;
    std::vector<std::uint32_t> by_pair(c.size());
    std::iota(by_pair.begin(), by_pair.end(), 0u);
    auto ends = [&](std::uint32_t k) {
        const std::uint32_t a = new_of[c.first[k]], b = new_of[c.second[k]];
        return std::pair{std::min(a, b), std::max(a, b)};
    };
    std::sort(by_pair.begin(), by_pair.end(), [&](std::uint32_t a, std::uint32_t b) { return ends(a) < ends(b); });
    PairContacts& d = s.pairs;
    d.first.reserve(c.size());
    d.second.reserve(c.size());
    d.history.reserve(c.size());
    d.forces.reserve(c.size());
    d.normal_force.reserve(c.size());
    d.regime.reserve(c.size());
    for (const std::uint32_t k : by_pair) {
        const auto [first, second] = ends(k);
        ContactHistory h = c.history[k];
        PairForces f = c.forces[k];
        if (new_of[c.first[k]] > new_of[c.second[k]]) {
            h.tangential.force = reversed(h.tangential.force);
            h.rolling.torque = reversed(h.rolling.torque);
            f.on_first = reversed(f.on_first);
            std::swap(f.torque[0], f.torque[1]);
        }
        d.first.push_back(first);
        d.second.push_back(second);
        d.history.push_back(h);
        d.forces.push_back(f);
        d.normal_force.push_back(c.normal_force[k]);
        d.regime.push_back(c.regime[k]);
    }
    d.index_particles(n);

    // Wall contacts: renamed and in particle order again.
    for (int wi = 0; wi < wall_count; ++wi) {
        const WallContacts& w = state.wall[wi];
        std::vector<std::uint32_t> by_particle(w.size());
        std::iota(by_particle.begin(), by_particle.end(), 0u);
        std::sort(by_particle.begin(), by_particle.end(),
                  [&](std::uint32_t a, std::uint32_t b) { return new_of[w.particle[a]] < new_of[w.particle[b]]; });
        WallContacts& out = s.wall[wi];
        out.particle.reserve(w.size());
        out.history.reserve(w.size());
        out.normal_force.reserve(w.size());
        out.regime.reserve(w.size());
        for (const std::uint32_t k : by_particle) {
            out.particle.push_back(new_of[w.particle[k]]);
            out.history.push_back(w.history[k]);
            out.normal_force.push_back(w.normal_force[k]);
            out.regime.push_back(w.regime[k]);
        }
    }
    s.wall_force = state.wall_force;
    s.time = state.time;
    s.punch_work = state.punch_work;
    s.steps = state.steps;
    s.rebuilds = state.rebuilds;
    s.contact_evaluations = state.contact_evaluations;
    return s;
}

SimulationState renumbered_by_slabs(const SimulationState& state) {
    const auto& radius = state.particles.radius;
    if (radius.empty()) return state;
    const double smallest_diameter = 2.0 * *std::min_element(radius.begin(), radius.end());
    return renumbered(state, spatial_order(state.particles, smallest_diameter, slab_axis(state.particles)));
}

}  // namespace granpress::dem
