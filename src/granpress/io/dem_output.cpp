#include "granpress/io/dem_output.hpp"

#include <cmath>

#include <fmt/format.h>

#include "granpress/contact/contact_law.hpp"

namespace granpress::io {

std::string snapshot_vtu_name(long index) { return fmt::format("particles_{:04d}.vtu", index); }
std::string snapshot_contacts_name(long index) { return fmt::format("contacts_{:04d}.csv", index); }

CsvTable make_curve_table() {
    return {{"time_s", "punch_position_m", "relative_density", "upper_punch_pressure_Pa", "lower_punch_pressure_Pa",
             "die_wall_pressure_Pa", "coordination_number", "mechanical_coordination_number", "fraction_plastic",
             "fraction_capped", "kinetic_energy_J", "phase", "fraction_elastic", "fraction_unloading",
             "elastic_energy_J", "punch_work_J", "inertial_number", "contacts"},
            {}};
}

void add_curve_row(CsvTable& table, const dem::CurveRow& row) {
    const dem::BedState& b = row.bed;
    // I is infinite while the punch carries no pressure: say so rather than print a number.
    const CsvCell inertial = std::isfinite(row.inertial_number) ? CsvCell{row.inertial_number} : CsvCell{std::string("inf")};
    table.add_row({b.time, b.punch_position, b.relative_density, b.upper_punch_pressure, b.lower_punch_pressure,
                   b.die_wall_pressure, b.coordination_number, b.mechanical_coordination_number, b.fraction_plastic,
                   b.fraction_capped, b.kinetic_energy, row.phase, b.fraction_elastic, b.fraction_unloading,
                   b.elastic_energy, row.punch_work, inertial, b.contacts});
}

void write_contacts_csv(const std::string& path, const std::vector<dem::ContactRecord>& records) {
    CsvTable t{{"first_id", "second_id", "wall", "initial_cos_theta", "current_cos_theta", "initial_distance_m",
                "overlap_m", "max_overlap_m", "normal_force_N", "tangential_force_N", "regime"},
               {}};
    for (const auto& r : records)
        t.add_row({r.first, r.second, r.wall.empty() ? std::string("none") : r.wall, r.initial_cos, r.current_cos,
                   r.initial_distance, r.overlap, r.max_overlap, r.normal_force, r.tangential_force,
                   std::string(contact::regime_name(r.regime))});
    write_csv(path, t);
}

nlohmann::json dem_summary(const dem::DieRunInput& in, const dem::DieRunResult& r, const nlohmann::json& inputs,
                           int threads, double total_seconds) {
    using nlohmann::json;
    json j;
    j["version"] = GRANPRESS_VERSION;
    j["inputs"] = inputs;
    const auto& s = in.settings;
    j["settings"] = {{"seed", s.seed},
                     {"normal_model", std::string(contact::model_name(s.normal_model))},
                     {"rolling", in.material.rolling == RollingModel::spring_limited ? "spring-limited" : "constant-torque"},
                     {"time_step_factor", s.time_step_factor},
                     {"time_step_s", r.time_step},
                     {"rayleigh_time_s", r.rayleigh_time},
                     {"density_scaling", s.density_scaling},
                     {"gravity_m_per_s2", s.gravity},
                     {"gravity_note", "gravity is not scaled with the density: the weight grows by density_scaling"},
                     {"skin_ratio", s.skin_ratio},
                     {"threads", threads}};
    j["damping"] = {{"bed_normal_damping_ratio", s.damping_ratio},
                    {"fill_normal_damping_ratio", s.fill.damping_ratio},
                    {"note", s.damping_ratio > 0.0
                                 ? "viscous normal damping c = 2 zeta sqrt(m* kn,el) on every contact during compaction"
                                 : "no viscous damping during compaction"}};
    j["particle_count"] = r.particle_count;
    j["from_packing"] = r.from_packing;
    j["mean_diameter_m"] = r.mean_diameter;
    j["initial_density"] = r.initial.relative_density;
    j["initial_coordination"] = r.initial.coordination_number;
    j["initial_mechanical_coordination"] = r.initial.mechanical_coordination_number;
    j["initial_height_m"] = r.initial.bed_height;
    json table = json::array();
    for (std::size_t k = 0; k < r.neighbours.distance_ratio.size(); ++k)
        table.push_back({{"r_over_2R", r.neighbours.distance_ratio[k]},
                         {"all", r.neighbours.all[k]},
                         {"interior", r.neighbours.interior[k]}});
    j["neighbour_count"] = {{"definition", "mean neighbours per sphere with centre distance <= (r/2R)(R_i + R_j), "
                                           "filled bed; interior: spheres at least one largest diameter from every wall"},
                            {"interior_particles", r.neighbours.interior_particles},
                            {"table", table}};
    j["fill"] = {{"settle_time_s", r.fill.settle_time},
                 {"steps", r.fill.steps},
                 {"kinetic_ratio", r.fill.kinetic_ratio},
                 {"kinetic_ratio_threshold", s.fill.kinetic_ratio},
                 {"time_step_factor", s.fill.time_step_factor},
                 {"column_height_m", r.fill.column_height}};
    j["peak_pressure_Pa"] = r.peak_pressure;
    j["max_relative_density"] = r.peak_density;
    j["final_relative_density"] = r.final_density;
    j["height_at_peak_m"] = r.height_at_peak;
    j["final_height_m"] = r.final_height;
    j["elastic_recovery"] = r.unloaded ? json(r.elastic_recovery) : json(nullptr);
    j["quasi_static"] = {{"inertial_number_max", r.max_inertial_number},
                         {"inertial_number_at_peak", r.inertial_number_at_peak},
                         {"kinetic_to_elastic_max", r.max_kinetic_to_elastic},
                         {"kinetic_to_elastic_at_peak", r.kinetic_to_elastic_at_peak},
                         {"note", "loading rows with upper-punch pressure >= 1% of the peak; I = (v/H) d sqrt(S rho/P)"}};
    j["stability"] = {{"time_step_s", r.time_step}, {"min_stable_time_step_s", r.min_stable_time_step},
                      {"rule", "dt <= 0.35 min_i sqrt(m_i / sum_c (kn,el + 3.5 kt)) (DESIGN 1.7)"}};
    j["energy"] = {{"punch_work_J", r.punch_work},
                   {"gravity_work_J", r.gravity_work},
                   {"elastic_energy_at_peak_J", r.elastic_energy_at_peak},
                   {"final_elastic_energy_J", r.final_elastic_energy},
                   {"final_kinetic_energy_J", r.final_kinetic_energy},
                   {"dissipated_J", r.dissipated},
                   {"note", "dissipated = punch work + gravity work - change of (kinetic + elastic): plastic loops, "
                            "friction and damping together"}};
    const double particle_steps = static_cast<double>(r.particle_count) * static_cast<double>(r.compaction_steps);
    j["timing"] = {{"fill_seconds", r.fill_seconds},
                   {"compaction_seconds", r.compaction_seconds},
                   {"total_seconds", total_seconds},
                   {"compaction_steps", r.compaction_steps},
                   {"neighbour_rebuilds", r.rebuilds},
                   {"particle_steps_per_second", r.compaction_seconds > 0 ? particle_steps / r.compaction_seconds : 0.0},
                   {"contact_evaluations_per_second",
                    r.compaction_seconds > 0 ? static_cast<double>(r.contact_evaluations) / r.compaction_seconds : 0.0}};
    j["warnings"] = r.warnings;
    j["sign_convention"] = "pressures are the normal forces of the spheres on the punches and the die wall over their "
                           "areas (die wall: 2 pi Rd H), compression positive";
    return j;
}

}  // namespace granpress::io
