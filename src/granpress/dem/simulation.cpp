#include "granpress/dem/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <omp.h>

#include "granpress/core/error.hpp"
#include "granpress/dem/neighbour_grid.hpp"

namespace granpress::dem {

Simulation::Simulation(const Material& material, const EngineSettings& settings, const DieWalls& walls,
                       Particles particles)
    : material_(material), same_material_(material), wall_pairs_(material) {
    s_.settings = settings;
    s_.walls = walls;
    s_.particles = std::move(particles);
    if (!(s_.settings.time_step > 0.0)) throw NumericalError("DEM time step must be positive");
    s_.stability_ratio.assign(s_.particles.size(), std::numeric_limits<double>::infinity());
    rebuild_neighbours();
    compute_forces();
}

// The wall lists are made again from the state: which particles they hold is no result.
Simulation::Simulation(const Material& material, SimulationState state)
    : material_(material), same_material_(material), wall_pairs_(material), s_(std::move(state)) {
    if (!(s_.settings.time_step > 0.0)) throw NumericalError("DEM time step must be positive");
    rebuild_wall_lists();
}

void Simulation::rebuild_neighbours() {
    s_.pairs.rebuild(find_neighbour_pairs(s_.particles.position, s_.particles.radius, s_.settings.skin, threaded()),
                     s_.particles.size(), threaded());
    s_.position_at_rebuild = s_.particles.position;
    ++s_.rebuilds;
    rebuild_wall_lists();
}

// A wall's list holds the particles whose surface is within two skins of it, and those that remember
// a contact with it. Until the lists are made again, a particle moves at most one skin from where it
// is now (half a skin from its position at the last neighbour rebuild, from which it may already be
// half a skin away), and each wall at most half a skin (walls_moved). So no particle off a list can
// touch its wall: the lists change which particles are looked at, never a result.
void Simulation::rebuild_wall_lists() {
    const auto& p = s_.particles;
    const auto n = static_cast<std::uint32_t>(p.size());
    const double reach = 2.0 * s_.settings.skin;
    for (int wi = 0; wi < wall_count; ++wi) {
        const Wall wall = static_cast<Wall>(wi);
        WallContacts& old = s_.wall[wi];
        auto keep = [&](std::uint32_t i, std::size_t o) {
            if (o < old.size() && old.particle[o] == i &&
                (!old.history[o].empty() || old.regime[o] != contact::Regime::separated))
                return true;
            return s_.walls.is_on(wall) && !clearly_apart(s_.walls, wall, p.position[i], p.radius[i], reach);
        };
        std::size_t count = 0;  // first counted, so that the lists hold exactly what they use
        for (std::uint32_t i = 0, o = 0; i < n; ++i) {
            count += keep(i, o);
            o += o < old.size() && old.particle[o] == i;
        }
        WallContacts fresh;
        fresh.particle.reserve(count);
        fresh.history.reserve(count);
        fresh.normal_force.reserve(count);
        fresh.regime.reserve(count);
        for (std::uint32_t i = 0, o = 0; i < n; ++i) {
            const bool listed = o < old.size() && old.particle[o] == i;
            if (keep(i, o)) {
                fresh.particle.push_back(i);
                fresh.history.push_back(listed ? old.history[o] : ContactHistory{});
                fresh.normal_force.push_back(listed ? old.normal_force[o] : 0.0);
                fresh.regime.push_back(listed ? old.regime[o] : contact::Regime::separated);
            }
            o += listed;
        }
        old = std::move(fresh);
        wall_loads_[wi].assign(old.size(), {});
    }
    walls_at_lists_ = s_.walls;
}

bool Simulation::walls_moved() const {
    const DieWalls &now = s_.walls, &then = walls_at_lists_;
    return now.enabled != then.enabled || now.die_radius != then.die_radius || now.lower_z != then.lower_z ||
           !(std::abs(now.upper_z - then.upper_z) <= 0.5 * s_.settings.skin);
}

bool Simulation::threaded() const {
    return static_cast<long>(s_.particles.size()) >= s_.settings.parallel_threshold;
}

HistoryFields Simulation::history_fields() const {
    return {s_.settings.normal_model != NormalModel::hertz, material_.rolling_friction > 0.0};
}

// The pairs k, k + 1, … of one `Real` (one pair, or one per lane), written back pair by pair.
// Returns how many of them were evaluated (touching, or remembering a contact).
template <class Real>
[[gnu::always_inline]] inline long Simulation::evaluate_pair_block(std::size_t k) {
    using std::sqrt;
    using Mask = MaskOf<Real>;
    PairContacts& c = s_.pairs;
    const double dt = s_.settings.time_step;
    const Particles& p = s_.particles;
    const std::uint32_t* const first = &c.first[k];
    const std::uint32_t* const second = &c.second[k];
    auto of_first = [&](const auto& field) { return gather<Real>([&](std::size_t l) { return field[first[l]]; }); };
    auto of_second = [&](const auto& field) { return gather<Real>([&](std::size_t l) { return field[second[l]]; }); };
    auto clear = [&](std::size_t q) {
        if (c.regime[q] == contact::Regime::separated) return;  // zero already (invariant)
        c.forces[q] = {};
        c.normal_force[q] = 0.0;
        c.regime[q] = contact::Regime::separated;
    };
    auto history_of = [&](std::size_t l) -> const ContactHistory& { return c.history[k + l]; };
    BasicContactHistory<Real> history;
    history.normal.max_overlap = gather_max_overlap<Real>(history_of);
    const BasicVec3<Real> d = gather_vec3<Real>([&](std::size_t l) { return p.position[second[l]]; }) -
                              gather_vec3<Real>([&](std::size_t l) { return p.position[first[l]]; });
    const Real radius_i = of_first(p.radius), radius_j = of_second(p.radius);
    const Real reach = radius_i + radius_j;
    const Real dist2 = norm2(d);
    const Mask remembers = !history.empty();
    const Mask candidate = remembers || !(dist2 >= reach * reach);  // the common miss: a candidate not touching
    if (!any(candidate)) {
        for (std::size_t l = 0; l < width_of<Real>; ++l) clear(k + l);
        return 0;
    }
    const HistoryFields fields = history_fields();
    gather_rest_of_history(history, history_of, fields);
    const Real dist = sqrt(dist2);
    const BasicVec3<Real> normal = d * (1.0 / dist);
    const Real overlap = reach - dist;  // as pair_overlap()
    const contact::BasicContactLaw<Real> law =
        contact::make_contact_law(same_material_(radius_i, radius_j), s_.settings.normal_model, material_.rolling);
    // DESIGN 1.2: apart by more than g_hist
    const Mask expired = remembers && contact::history_expired(law.normal, history.normal, overlap, law.history_gap);
    // Contact point halfway through the overlap: lever arms R − δ/2 from each centre.
    const Real lever_i = radius_i - 0.5 * overlap, lever_j = radius_j - 0.5 * overlap;
    BasicContactKinematics<Real> kin;
    kin.normal = normal;
    kin.overlap = overlap;
    const BasicVec3<Real> w_i = gather_vec3<Real>([&](std::size_t l) { return p.angular_velocity[first[l]]; });
    const BasicVec3<Real> w_j = gather_vec3<Real>([&](std::size_t l) { return p.angular_velocity[second[l]]; });
    const BasicVec3<Real> dv = gather_vec3<Real>([&](std::size_t l) { return p.velocity[first[l]]; }) -
                               gather_vec3<Real>([&](std::size_t l) { return p.velocity[second[l]]; });
    kin.approach_speed = dot(dv, normal);
    kin.slip_increment = (dv + lever_i * cross(w_i, normal) + lever_j * cross(w_j, normal)) * dt;
    kin.relative_angular_velocity = w_i - w_j;
    Real effective_mass(0.0);  // for the damping only (a division per lane)
    if (s_.settings.damping_ratio > 0.0) {
        const Real mass_i = of_first(p.mass), mass_j = of_second(p.mass);
        effective_mass = mass_i * mass_j / (mass_i + mass_j);
    }
    const BasicContactOutcome<Real> out = evaluate_contact(law, history, kin, effective_mass, s_.settings.damping_ratio, dt);
    const BasicVec3<Real> spin = cross(normal, out.tangential_force);
    const BasicVec3<Real> on_first = out.force_on_first(normal);
    const BasicVec3<Real> torque_i = lever_i * spin + out.rolling_torque, torque_j = lever_j * spin - out.rolling_torque;
    for (std::size_t l = 0; l < width_of<Real>; ++l) {
        const std::size_t q = k + l;
        const contact::Regime regime = settle_lane(c.history[q], history, out.regime, candidate, expired, l, fields);
        if (regime == contact::Regime::separated) {
            clear(q);
            continue;
        }
        c.forces[q] = {lane(on_first, l), {lane(torque_i, l), lane(torque_j, l)}, lane(out.bound_stiffness, l)};
        c.normal_force[q] = lane(out.normal_force, l);
        c.regime[q] = regime;
    }
    return count(candidate);
}

namespace {
// block(real, k) for the blocks of [begin, end): of Lanes while whole blocks of lanes fit, then of one
// double each (width 1 throughout in the sanitizer build, GRANPRESS_PAIR_LANES=0). Each contact's
// doubles are the same either way (core/lanes.hpp), so no result depends on the lane width or on
// where the threads' parts begin. Returns the sum of what the blocks return.
template <class Block>
[[gnu::always_inline]] inline long in_lanes(std::size_t begin, std::size_t end, Block&& block) {
    long sum = 0;
    std::size_t k = begin;
#if !defined(GRANPRESS_PAIR_LANES) || GRANPRESS_PAIR_LANES
    for (; k + lane_count <= end; k += lane_count) sum += block(Lanes{}, k);
#endif
    for (; k < end; ++k) sum += block(0.0, k);
    return sum;
}
}  // namespace

// Called by every thread of a team (or outside one): each pair is evaluated by one thread and
// writes only its own slots. No barrier at the end. Invariant kept for every pair: a separated
// regime comes with zero forces, stiffness and energy, so a pair that stays apart writes nothing
// but its overlap.
void Simulation::evaluate_pairs(long& evaluations) {
    long local = 0;
    const int thread = omp_get_thread_num(), team = omp_get_num_threads();
    const double start = omp_get_wtime();
    const ThreadBalance::Range part = pair_balance_.range(thread, team, s_.pairs.size());
    local += in_lanes(part.begin, part.end,
                      [&](auto real, std::size_t k) { return evaluate_pair_block<decltype(real)>(k); });
    pair_balance_.record(thread, team, omp_get_wtime() - start);
#pragma omp atomic
    evaluations += local;
}

// The entries k, k + 1, … of `wall`'s list of one `Real`, as evaluate_pair_block does the pairs:
// each contact's history, normal force and regime updated and what it adds to its particle put in
// wall_loads_ (zero when apart). Returns how many were evaluated (touching, or remembering a contact).
template <class Real>
[[gnu::always_inline]] inline long Simulation::evaluate_wall_block(Wall wall, std::size_t k) {
    using Mask = MaskOf<Real>;
    WallContacts& wc = s_.wall[static_cast<int>(wall)];
    WallLoad* const load = &wall_loads_[static_cast<int>(wall)][k];
    const std::uint32_t* const particle = &wc.particle[k];
    const Particles& p = s_.particles;
    const double dt = s_.settings.time_step;
    auto of_particle = [&](const auto& field) {
        return gather<Real>([&](std::size_t l) { return field[particle[l]]; });
    };
    auto vec3_of_particle = [&](const std::vector<Vec3>& field) {
        return gather_vec3<Real>([&](std::size_t l) { return field[particle[l]]; });
    };
    auto clear = [&](std::size_t l) {
        load[l] = {};
        if (wc.regime[k + l] == contact::Regime::separated) return;  // zero already (invariant)
        wc.normal_force[k + l] = 0.0;
        wc.regime[k + l] = contact::Regime::separated;
    };
    auto history_of = [&](std::size_t l) -> const ContactHistory& { return wc.history[k + l]; };
    BasicContactHistory<Real> history;
    history.normal.max_overlap = gather_max_overlap<Real>(history_of);
    const Real radius = of_particle(p.radius);
    const BasicWallGeometry<Real> g = wall_geometry(s_.walls, wall, vec3_of_particle(p.position), radius);
    const Mask remembers = !history.empty();
    const Mask candidate = remembers || !(g.overlap <= 0.0);
    if (!any(candidate)) {
        for (std::size_t l = 0; l < width_of<Real>; ++l) clear(l);
        return 0;
    }
    const HistoryFields fields = history_fields();
    gather_rest_of_history(history, history_of, fields);
    const contact::BasicContactLaw<Real> law =
        contact::make_contact_law(wall_pair(wall, radius), s_.settings.normal_model, material_.rolling);
    const Mask expired = remembers && contact::history_expired(law.normal, history.normal, g.overlap, law.history_gap);
    // A rigid wall: the contact point is on its surface, R − δ from the centre.
    const Real lever = radius - g.overlap;
    const BasicVec3<Real> spin = vec3_of_particle(p.angular_velocity);
    const BasicVec3<Real> dv = vec3_of_particle(p.velocity) - g.wall_velocity;
    BasicContactKinematics<Real> kin;
    kin.normal = g.normal;
    kin.overlap = g.overlap;
    kin.approach_speed = dot(dv, g.normal);
    kin.slip_increment = (dv + lever * cross(spin, g.normal)) * dt;
    kin.relative_angular_velocity = spin;
    const Real mass = s_.settings.damping_ratio > 0.0 ? of_particle(p.mass) : Real(0.0);  // for the damping only
    const BasicContactOutcome<Real> out = evaluate_contact(law, history, kin, mass, s_.settings.damping_ratio, dt);
    const BasicVec3<Real> force = out.force_on_first(g.normal);  // as wall_contact_force()
    const BasicVec3<Real> torque = lever * cross(g.normal, out.tangential_force) + out.rolling_torque;
    for (std::size_t l = 0; l < width_of<Real>; ++l) {
        const contact::Regime regime =
            settle_lane(wc.history[k + l], history, out.regime, candidate, expired, l, fields);
        if (regime == contact::Regime::separated) {
            clear(l);
            continue;
        }
        load[l] = {lane(force, l), lane(torque, l), lane(out.bound_stiffness, l)};
        wc.normal_force[k + l] = lane(out.normal_force, l);
        wc.regime[k + l] = regime;
    }
    return count(candidate);
}

// A wall switched off keeps its histories.
long Simulation::evaluate_wall_entries(Wall wall, std::size_t begin, std::size_t end) {
    const int wi = static_cast<int>(wall);
    if (!s_.walls.is_on(wall)) {
        WallContacts& wc = s_.wall[wi];
        for (std::size_t k = begin; k < end; ++k) {
            wall_loads_[wi][k] = {};
            wc.normal_force[k] = 0.0;
            wc.regime[k] = contact::Regime::separated;
        }
        return 0;
    }
    return in_lanes(begin, end, [&](auto real, std::size_t k) { return evaluate_wall_block<decltype(real)>(wall, k); });
}

// Called by every thread of a team (or outside one), after all pairs are evaluated: evaluates the
// wall contacts of its particles, sums each particle's contacts in its fixed order (pairs, then the
// walls in order) and, with `kick`, gives it the second half kick of velocity Verlet. `unstable`
// becomes the lowest particle index that violates the stability bound (DESIGN 1.7), if `kick` and
// the check is on. No barrier at the end. A wall contact keeps the same invariant as the pairs:
// separated ⇒ zero force and energy.
void Simulation::sum_particle_forces(bool kick, long& evaluations, long& unstable) {
    const auto n = static_cast<long>(s_.particles.size());
    const double dt = s_.settings.time_step, half = 0.5 * dt;
    const double limit = dt * dt / (0.35 * 0.35);
    const bool check = kick && s_.settings.check_stability;
    auto& p = s_.particles;
    const PairContacts& c = s_.pairs;
    long local = 0, local_unstable = n;
    const int thread = omp_get_thread_num(), team = omp_get_num_threads();
    const double start = omp_get_wtime();
    const ThreadBalance::Range part = particle_balance_.range(thread, team, p.size());
    // Each wall's entries for this thread's particles (the lists are in particle order).
    std::array<std::size_t, wall_count> next{}, end{};
    for (int wi = 0; wi < wall_count; ++wi) {
        next[wi] = s_.wall[wi].entry_at_or_after(part.begin);
        end[wi] = s_.wall[wi].entry_at_or_after(part.end);
        local += evaluate_wall_entries(static_cast<Wall>(wi), next[wi], end[wi]);
    }
    for (long i = static_cast<long>(part.begin); i < static_cast<long>(part.end); ++i) {
        Vec3 force = p.mass[i] * s_.settings.gravity;
        Vec3 torque{};
        double stiffness = 0.0;
        // Without branches: about half the candidates are apart, unpredictably, and a contact apart
        // holds +0.0 forces (the invariant of evaluate_pairs and evaluate_wall_block), which change no
        // sum that starts at +0.0 (round to nearest never makes −0.0 from it): the same bits as
        // skipping them. Which end of its pair a particle is, is as unpredictable: the end indexes the
        // sign and the torque (F·(−1) is −F exactly) instead of choosing between them.
        constexpr double sign_of_end[2] = {1.0, -1.0};
        for (std::uint32_t e = c.particle_offset[i]; e < c.particle_offset[i + 1]; ++e) {
            const std::uint32_t entry = c.particle_entry[e];
            const PairForces& f = c.forces[entry >> 1];
            const std::uint32_t end_of_pair = ~entry & 1u;  // 0: the first particle, 1: the second
            force += f.on_first * sign_of_end[end_of_pair];
            torque += f.torque[end_of_pair];
            stiffness += f.bound_stiffness;
        }
        for (int wi = 0; wi < wall_count; ++wi) {
            if (next[wi] == end[wi] || s_.wall[wi].particle[next[wi]] != i) continue;  // off the list: apart
            const WallLoad& w = wall_loads_[wi][next[wi]++];
            force += w.force;
            torque += w.torque;
            stiffness += w.bound_stiffness;
        }
        p.force[i] = force;
        p.torque[i] = torque;
        const double ratio = stiffness > 0.0 ? p.mass[i] / stiffness : std::numeric_limits<double>::infinity();
        s_.stability_ratio[i] = ratio;
        if (kick) {
            p.velocity[i] += (half / p.mass[i]) * force;
            p.angular_velocity[i] += (half / p.inertia[i]) * torque;
            if (check && !(ratio >= limit) && i < local_unstable) local_unstable = i;  // NaN too
        }
    }
    particle_balance_.record(thread, team, omp_get_wtime() - start);
#pragma omp atomic
    evaluations += local;
    if (local_unstable < n) {
#pragma omp critical(granpress_dem_unstable)
        unstable = std::min(unstable, local_unstable);
    }
}

// Serial sums in particle order: the same bits for every thread count. A particle apart adds +0.0,
// which changes no sum (every normal force is ≥ 0 and the sum starts at +0.0): added without a
// branch (apart or not is unpredictable), and a particle off the list, which would add +0.0, not at all.
void Simulation::sum_wall_forces() {
    for (int wi = 0; wi < wall_count; ++wi) {
        double sum = 0.0;
        for (double f : s_.wall[wi].normal_force) sum += f;
        s_.wall_force[wi] = sum;
    }
}

long Simulation::force_pass(bool kick) {
    long evaluations = 0, unstable = static_cast<long>(s_.particles.size());
    const int team = threaded() ? omp_get_max_threads() : 1;
    if (walls_moved()) rebuild_wall_lists();
    pair_balance_.prepare(team);
    particle_balance_.prepare(team);
#pragma omp parallel if (threaded())
    {
        evaluate_pairs(evaluations);
#pragma omp barrier
        sum_particle_forces(kick, evaluations, unstable);
    }
    pair_balance_.rebalance();
    particle_balance_.rebalance();
    s_.contact_evaluations += evaluations;
    sum_wall_forces();
    return unstable;
}

void Simulation::compute_forces() { force_pass(false); }

double Simulation::pair_overlap(std::size_t k) const {
    const std::uint32_t i = s_.pairs.first[k], j = s_.pairs.second[k];
    const auto& x = s_.particles.position;
    const auto& radius = s_.particles.radius;
    return (radius[i] + radius[j]) - std::sqrt(norm2(x[j] - x[i]));
}

double Simulation::wall_overlap(Wall w, std::size_t i) const {
    if (!s_.walls.is_on(w)) return 0.0;
    return wall_geometry(s_.walls, w, s_.particles.position[i], s_.particles.radius[i]).overlap;
}

// The contact's tangential force is its spring, kept in the history (ContactOutcome::history).
Vec3 Simulation::wall_contact_force(Wall w, std::size_t i) const {
    const WallContacts& wc = s_.wall[static_cast<int>(w)];
    const std::size_t k = wc.find(static_cast<std::uint32_t>(i));
    if (!s_.walls.is_on(w) || k == wc.size() || wc.regime[k] == contact::Regime::separated) return {};
    const WallGeometry g = wall_geometry(s_.walls, w, s_.particles.position[i], s_.particles.radius[i]);
    return wc.history[k].tangential.force - wc.normal_force[k] * g.normal;
}

ContactHistory Simulation::wall_history(Wall w, std::size_t i) const {
    const WallContacts& wc = s_.wall[static_cast<int>(w)];
    const std::size_t k = wc.find(static_cast<std::uint32_t>(i));
    return k == wc.size() ? ContactHistory{} : wc.history[k];
}

double Simulation::wall_normal_force(Wall w, std::size_t i) const {
    const WallContacts& wc = s_.wall[static_cast<int>(w)];
    const std::size_t k = wc.find(static_cast<std::uint32_t>(i));
    return k == wc.size() ? 0.0 : wc.normal_force[k];
}

double Simulation::stable_time_step() const {
    double ratio = std::numeric_limits<double>::infinity();
    for (double r : s_.stability_ratio) ratio = std::min(ratio, r);
    return 0.35 * std::sqrt(ratio);  // DESIGN 1.7
}

void Simulation::throw_unstable(std::size_t i) const {
    const double dt = s_.settings.time_step;
    const double safe = stable_time_step();
    throw NumericalError(fmt::format(
        "unstable: at step {} (t = {:.6g} s) particle {} (radius {:.4g} m, contact springs sum(kn + 3.5 kt) = "
        "{:.4g} N/m) allows at most 0.35*sqrt(m/sum) = {:.4g} s, but the time step is {:.4g} s (DESIGN 1.7); "
        "a safe time step for this bed is <= {:.4g} s: lower [dem] time_step_factor by a factor {:.2f} or more, "
        "or raise density_scaling",
        s_.steps, s_.time, i, s_.particles.radius[i], s_.particles.mass[i] / s_.stability_ratio[i],
        0.35 * std::sqrt(s_.stability_ratio[i]), dt, 0.9 * safe, dt / (0.9 * safe)));
}

// Two parallel regions per step: the first half kick and drift (whose largest drift decides the
// rebuild, itself threaded), then the forces and the second half kick. Every sum over contacts
// runs in one fixed order, so the result is bitwise the same for any thread count.
void Simulation::step() {
    const double dt = s_.settings.time_step, half = 0.5 * dt;
    auto& p = s_.particles;
    const auto n = static_cast<long>(p.size());
    double drift2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : drift2) if (threaded())
    for (long i = 0; i < n; ++i) {
        p.velocity[i] += (half / p.mass[i]) * p.force[i];
        p.angular_velocity[i] += (half / p.inertia[i]) * p.torque[i];
        p.position[i] += dt * p.velocity[i];
        drift2 = std::max(drift2, norm2(p.position[i] - s_.position_at_rebuild[i]));
    }
    const double upper_force_before = wall_force(Wall::upper_punch);
    const double punch_step = dt * s_.walls.upper_velocity;
    s_.walls.upper_z += punch_step;
    s_.time += dt;
    ++s_.steps;
    // Verlet skin: no pair can come into contact before some particle has moved half the skin.
    const double trigger = 0.5 * s_.settings.skin;
    if (drift2 > trigger * trigger || (s_.settings.rebuild_every > 0 && s_.steps % s_.settings.rebuild_every == 0))
        rebuild_neighbours();
    const long unstable = force_pass(true);
    s_.punch_work += 0.5 * (upper_force_before + wall_force(Wall::upper_punch)) * (-punch_step);
    if (unstable < n) throw_unstable(static_cast<std::size_t>(unstable));
}

namespace {
template <class T> std::size_t bytes(const std::vector<T>& v) { return v.capacity() * sizeof(T); }
}  // namespace

std::size_t Simulation::memory_bytes() const {
    const auto& p = s_.particles;
    std::size_t b = bytes(p.position) + bytes(p.velocity) + bytes(p.angular_velocity) + bytes(p.force) +
                    bytes(p.torque) + bytes(p.radius) + bytes(p.mass) + bytes(p.inertia);
    for (const auto& w : s_.wall) b += bytes(w.particle) + bytes(w.history) + bytes(w.normal_force) + bytes(w.regime);
    for (const auto& loads : wall_loads_) b += bytes(loads);
    const auto& c = s_.pairs;
    b += bytes(c.first) + bytes(c.second) + bytes(c.history) + bytes(c.forces) + bytes(c.normal_force) +
         bytes(c.regime) + bytes(c.particle_offset) + bytes(c.particle_entry);
    return b + bytes(s_.position_at_rebuild) + bytes(s_.stability_ratio);
}

double Simulation::kinetic_energy() const {
    double e = 0.0;
    const auto& p = s_.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
        e += 0.5 * (p.mass[i] * norm2(p.velocity[i]) + p.inertia[i] * norm2(p.angular_velocity[i]));
    return e;
}

double Simulation::elastic_energy() const {
    double e = 0.0;
    // The energies evaluate_contact gave, in the order of the stored arrays they replace: pairs,
    // then each wall's particles. A separated contact holds none (adding its +0.0 changes nothing).
    const auto& p = s_.particles;
    const PairContacts& c = s_.pairs;
    for (std::size_t k = 0; k < c.size(); ++k) {
        if (c.regime[k] == contact::Regime::separated) continue;
        const contact::NormalLaw law =
            contact::make_normal_law(same_material_(p.radius[c.first[k]], p.radius[c.second[k]]), s_.settings.normal_model);
        const double overlap = pair_overlap(k);
        e += contact_elastic_energy(law, contact::normal_force_of(law, overlap, c.history[k].normal, c.regime[k]), overlap,
                                    c.history[k]);
    }
    for (int wi = 0; wi < wall_count; ++wi) {
        const Wall wall = static_cast<Wall>(wi);
        const WallContacts& wc = s_.wall[wi];
        for (std::size_t k = 0; k < wc.size(); ++k) {
            if (wc.regime[k] == contact::Regime::separated) continue;
            const std::uint32_t i = wc.particle[k];
            const contact::NormalLaw law = contact::make_normal_law(wall_pair(wall, p.radius[i]), s_.settings.normal_model);
            const double overlap = wall_geometry(s_.walls, wall, p.position[i], p.radius[i]).overlap;
            e += contact_elastic_energy(law, contact::normal_force_of(law, overlap, wc.history[k].normal, wc.regime[k]),
                                        overlap, wc.history[k]);
        }
    }
    return e;
}

double Simulation::gravitational_energy() const {
    double e = 0.0;
    for (std::size_t i = 0; i < s_.particles.size(); ++i)
        e -= s_.particles.mass[i] * dot(s_.settings.gravity, s_.particles.position[i]);
    return e;
}

}  // namespace granpress::dem
