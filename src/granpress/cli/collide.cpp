// granpress collide: a head-on two-body impact integrated by the DEM engine, beside the exact
// results of DESIGN 1.5 (DESIGN 3, 3.1).
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "granpress/cli/common.hpp"
#include "granpress/contact/pair.hpp"
#include "granpress/core/error.hpp"
#include "granpress/dem/collision.hpp"
#include "granpress/dem/impact_theory.hpp"

namespace granpress::cli::commands {
namespace {

struct CollideOptions {
    std::string material, speed, radius, against = "particle", model = "thornton-ning-capped";
    int steps = 4000;
    bool json = false;
};

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

void run(const CollideOptions& o) {
    const io::MaterialCard card = io::load_material_card(o.material);
    const Material& m = card.material;
    const double radius = o.radius.empty() ? representative_radius(m) : quantity_flag("--radius", o.radius, dim::length);
    if (!(radius > 0.0)) throw InputError("option --radius: must be positive");
    const double speed = quantity_flag("--speed", o.speed, dim::speed);
    if (!(speed > 0.0)) throw InputError("option --speed: must be positive");
    Material single = m;
    single.size = SizeDistribution{};
    single.size.diameter = 2.0 * radius;
    io::check_cap_against_yield(single, o.material);
    dem::CollisionSpec spec;
    spec.radius = radius;
    spec.speed = speed;
    spec.against_wall = o.against == "wall";
    spec.model = normal_model_flag(o.model);
    spec.steps_per_contact = o.steps;
    const dem::CollisionResult r = dem::simulate_collision(m, spec);
    const auto pair = spec.against_wall ? contact::particle_flat_wall(m, radius) : contact::particle_pair(m, radius, m, radius);
    const dem::ImpactTheory t = dem::impact_theory(pair, spec.model, speed);
    if (o.json) {
        nlohmann::json j;
        j["restitution"] = r.restitution;
        j["contact_duration_s"] = r.contact_duration;
        j["max_overlap_m"] = r.max_overlap;
        j["analytic"] = {{"restitution", t.restitution},
                         {"contact_duration_s", number_or_null(t.contact_duration)},
                         {"max_overlap_m", t.max_overlap},
                         {"yield_velocity_m_per_s", number_or_null(t.yield_velocity)},
                         {"capped", t.capped}};
        j["inputs"] = {{"material", o.material}, {"radius_m", radius}, {"speed_m_per_s", speed},
                       {"against", o.against}, {"model", o.model}, {"damping", "none"}};
        j["solver"] = {{"name", "velocity Verlet (DEM engine)"}, {"time_step_s", r.time_step}, {"steps", r.steps}};
        fmt::print("{}\n", j.dump(2));
        return;
    }
    auto rel = [](double a, double b) { return std::isfinite(b) && b != 0.0 ? fmt::format("{:+.3e}", a / b - 1.0) : std::string("-"); };
    fmt::print("granpress collide: {} ({}), {} impact, R = {:.1f} um, v = {:.4g} m/s, law {}, no damping\n", m.name,
               o.material, o.against, radius * 1e6, speed, o.model);
    fmt::print("  yield velocity vy = {:.5g} m/s (v/vy = {:.4g}){}\n", t.yield_velocity, speed / t.yield_velocity,
               t.capped ? ", impact passes the maximal plastic overlap (capped branch)" : "");
    fmt::print("  {:<22} {:>14} {:>14} {:>11}\n", "", "simulated", "analytic", "rel. diff");
    fmt::print("  {:<22} {:>14.7g} {:>14.7g} {:>11}\n", "restitution", r.restitution, t.restitution, rel(r.restitution, t.restitution));
    fmt::print("  {:<22} {:>14.7g} {:>14.7g} {:>11}\n", "contact duration (s)", r.contact_duration, t.contact_duration,
               rel(r.contact_duration, t.contact_duration));
    fmt::print("  {:<22} {:>14.7g} {:>14.7g} {:>11}\n", "max overlap (m)", r.max_overlap, t.max_overlap, rel(r.max_overlap, t.max_overlap));
    fmt::print("  {} steps of {:.4g} s\n", r.steps, r.time_step);
}

}  // namespace

void add_collide(CLI::App& app) {
    auto options = std::make_shared<CollideOptions>();
    CLI::App* sub = app.add_subcommand("collide", "head-on two-body impact: restitution, contact duration and maximum "
                                                  "overlap, beside the analytical values (DESIGN 1.5)");
    sub->add_option("--material", options->material, "material card (TOML)")->required();
    sub->add_option("--speed", options->speed, "relative normal impact speed, e.g. \"0.5 m/s\"")->required();
    sub->add_option("--radius", options->radius, "granule radius, e.g. \"200 um\" (default: half the Sauter diameter)");
    sub->add_option("--against", options->against, "second body")->check(CLI::IsMember({"particle", "wall"}));
    sub->add_option("--model", options->model, "normal law")->check(CLI::IsMember(normal_model_choices()));
    sub->add_option("--steps", options->steps, "time steps per Hertz contact duration")->check(CLI::Range(50, 10000000));
    sub->add_flag("--json", options->json, "print JSON (keys restitution, contact_duration_s, max_overlap_m, analytic)");
    sub->callback([options] { run(*options); });
}

}  // namespace granpress::cli::commands
