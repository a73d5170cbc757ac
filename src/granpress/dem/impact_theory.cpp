#include "granpress/dem/impact_theory.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "granpress/contact/normal.hpp"

namespace granpress::dem {
namespace {

// Hertz impact of DESIGN 1.5 on a branch of radius `radius`.
double hertz_duration(double mass, double radius, double modulus, double speed) {
    return 2.8683 * std::pow(mass * mass / (radius * modulus * modulus * speed), 0.2);
}
double hertz_max_overlap(double mass, double radius, double modulus, double speed) {
    return std::pow(15.0 * mass * speed * speed / (16.0 * modulus * std::sqrt(radius)), 0.4);
}

}  // namespace

ImpactTheory impact_theory(const contact::PairProperties& pair, NormalModel model, double speed) {
    const double m = pair.effective_mass, E = pair.effective_modulus, R = pair.effective_radius;
    const double Py = pair.yield_pressure;
    ImpactTheory out;
    const contact::NormalLaw law = contact::make_normal_law(pair, model);
    if (model == NormalModel::hertz) out.yield_velocity = std::numeric_limits<double>::infinity();
    else out.yield_velocity = std::sqrt(std::pow(std::numbers::pi, 5) / 30.0 * std::pow(Py, 5) * R * R * R / (std::pow(E, 4) * m));
    if (speed <= out.yield_velocity) {
        out.max_overlap = hertz_max_overlap(m, R, E, speed);
        out.contact_duration = hertz_duration(m, R, E, speed);
        return out;
    }
    const double kinetic = 0.5 * m * speed * speed;
    const double dy = law.yield_overlap, Fy = law.yield_force, kp = law.plastic_stiffness;
    // Plastic phase: m δ'' = −(Fy + kp(δ − δy)), harmonic in u = δ − δy + Fy/kp.
    const double omega = std::sqrt(kp / m);
    const double u0 = Fy / kp, w0 = std::sqrt(speed * speed - out.yield_velocity * out.yield_velocity);
    const double amplitude = std::hypot(u0, w0 / omega);
    const double dm_uncapped = dy - u0 + amplitude;
    if (dm_uncapped <= law.max_plastic_overlap) {
        const double r = out.yield_velocity / speed;
        // DESIGN 1.5 (Thornton's formula).
        out.restitution = std::sqrt(6.0 * std::sqrt(3.0) / 5.0) * std::sqrt(1.0 - r * r / 6.0) *
                          std::pow(r / (r + 2.0 * std::sqrt(6.0 / 5.0 - r * r / 5.0)), 0.25);
        out.max_overlap = dm_uncapped;
        // Duration: elastic loading to δy (quadrature of dt = dδ/v, smooth since v > vy there),
        // the harmonic plastic quarter, and half a Hertz impact on the unloading branch of radius Rp.
        // t1 = (δy/v) ∫0^1 du / √(1 − r² u^{5/2}); with u = 1 − s² the integrand stays finite even
        // as v → vy (where it has a 1/√ singularity at u = 1): Simpson on s.
        const int n = 4000;  // even
        const double r2 = (out.yield_velocity / speed) * (out.yield_velocity / speed);
        auto integrand = [&](double s) {
            const double u = 1.0 - s * s;
            const double d = 1.0 - r2 * std::pow(u, 2.5);
            return s > 0.0 ? 2.0 * s / std::sqrt(d) : 0.0;
        };
        double t1 = 0.0;
        for (int k = 0; k <= n; ++k) {
            const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
            t1 += w * integrand(static_cast<double>(k) / n);
        }
        t1 *= (dy / speed) / (3.0 * n);
        const double phase = std::atan2(u0, w0 / omega);
        const double t2 = (0.5 * std::numbers::pi - phase) / omega;
        const contact::UnloadingBranch b = contact::unloading_branch(law, out.max_overlap);
        const double t3 = 0.5 * hertz_duration(m, b.unloading_radius, E, out.restitution * speed);
        out.contact_duration = t1 + t2 + t3;
        return out;
    }
    // Past δe (DESIGN 1.5): loading ends on the capped branch F = (4/3)E*√Rp,e (δ − δp,e)^{3/2};
    // energy balance gives δm, and the rebound recovers (2/5) F(δm)(δm − δp,e).
    out.capped = true;
    const double de = law.max_plastic_overlap;
    const contact::UnloadingBranch cap = contact::cap_branch(law);
    const double work_to_cap = 0.4 * Fy * dy + Fy * (de - dy) + 0.5 * kp * (de - dy) * (de - dy);
    const double cc = (4.0 / 3.0) * E * std::sqrt(cap.unloading_radius);
    const double s_e = de - cap.plastic_overlap;
    const double s_m = std::pow(std::pow(s_e, 2.5) + 2.5 * (kinetic - work_to_cap) / cc, 0.4);
    out.max_overlap = cap.plastic_overlap + s_m;
    const double fm = cc * std::pow(s_m, 1.5);
    out.restitution = std::sqrt(0.4 * fm * s_m / kinetic);
    out.contact_duration = std::numeric_limits<double>::quiet_NaN();
    return out;
}

}  // namespace granpress::dem
