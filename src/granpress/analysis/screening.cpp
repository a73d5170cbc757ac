#include "granpress/analysis/screening.hpp"

#include <chrono>
#include <cmath>

#include "granpress/analysis/compaction_summary.hpp"
#include "granpress/core/error.hpp"
#include "granpress/medium/die_wall.hpp"
#include "granpress/medium/medium_model.hpp"

namespace granpress::analysis {

ScreenOutcome screen_formulation(const Formulation& formulation, const ScreenSetup& setup) {
    ScreenOutcome out;
    try {
        const auto start = std::chrono::steady_clock::now();
        const medium::MediumModel model = medium::build_medium_model(formulation, setup.settings);
        medium::CurveRequest request = setup.request;
        request.die = medium::die_column(setup.die, setup.fill, formulation.components.front().material.wall_friction,
                                         setup.settings.initial_density, model.mean_particle_volume);
        const medium::Curve curve = medium::run_curve(model, request, setup.integrator);
        out.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        std::vector<double> pressure, density;
        const medium::CurvePoint* peak = nullptr;
        for (const auto& p : curve.points) {
            out.max_density = std::max(out.max_density, p.relative_density);
            if (p.phase != medium::Phase::load) continue;
            pressure.push_back(p.upper_punch_pressure);
            density.push_back(p.relative_density);
            peak = &p;
        }
        if (!peak) throw NumericalError("the curve has no loading points");
        out.peak_pressure = peak->upper_punch_pressure;
        out.radial_to_axial_ratio = peak->axial_pressure > 0.0 ? peak->radial_pressure / peak->axial_pressure : 0.0;
        out.lower_to_upper_ratio =
            peak->upper_punch_pressure > 0.0 ? peak->lower_punch_pressure / peak->upper_punch_pressure : 0.0;
        for (double target : setup.target_pressures) out.density_at_pressure.push_back(density_at_pressure(pressure, density, target));
        for (double target : setup.target_densities) out.pressure_at_density.push_back(pressure_at_density(density, pressure, target));
        if (const auto h = heckel_fit(pressure, density)) out.heckel_yield_pressure = h->yield_pressure;
        if (const auto k = kawakita_fit(pressure, density, setup.settings.initial_density)) {
            out.kawakita_a = k->a;
            out.kawakita_b = k->b;
        }
        if (setup.request.unload) out.elastic_recovery = elastic_recovery(curve.peak_stretch, curve.unload_end_stretch);
    } catch (const InputError& e) {
        out = ScreenOutcome{};
        out.status = std::string("bad input: ") + e.what();
    } catch (const NumericalError& e) {
        out = ScreenOutcome{};
        out.status = std::string("numerical failure: ") + e.what();
    } catch (const std::exception& e) {  // runs on a worker thread: nothing may escape it
        out = ScreenOutcome{};
        out.status = std::string("internal error: ") + e.what();
    }
    return out;
}

}  // namespace granpress::analysis
