#pragma once
// Granule size distributions from a card: one diameter, or sieve limits with a shape.
// Both solvers see it through the same two views: discrete classes (the effective medium)
// and random draws (DEM filling).
#include <random>
#include <vector>

namespace granpress {

enum class SizeShape {
    monodisperse,       // every granule has `diameter`
    uniform_by_volume,  // volume (mass) fraction uniform in d between the sieve limits
    log_normal,         // number density log-normal in d, truncated to the sieve limits
    discrete            // explicit classes
};

struct SizeClass {
    double diameter = 0.0;         // m
    double volume_fraction = 0.0;  // share of the solid volume, sums to 1
};

struct SizeDistribution {
    SizeShape shape = SizeShape::monodisperse;
    double diameter = 0.0;         // monodisperse only
    double min_diameter = 0.0;     // sieve limits (uniform, log-normal)
    double max_diameter = 0.0;
    double median_diameter = 0.0;  // log-normal: median of the number distribution
    double geometric_std = 0.0;    // log-normal: geometric standard deviation (> 1)
    std::vector<SizeClass> classes;  // discrete

    double smallest() const;
    double largest() const;

    // `count` classes (1 to 64) for the effective medium: the nodes of the Gauss rule for the
    // surface measure n(d) d² on the sieve range, each carrying the volume its surface weight
    // stands for. Sums over pairs of contacting classes are then Gauss quadratures of the bed's
    // double integral over both ends' sizes, which equal-width bins approximate only at low order.
    // Monodisperse and discrete distributions return themselves whatever `count`.
    std::vector<SizeClass> to_classes(int count) const;

    // Mean granule volume by number, m³ (exact, not from the classes).
    double mean_particle_volume() const;

    // Sieve limits with a shape (uniform by volume, log-normal): a density in d, not classes.
    bool continuous() const { return shape == SizeShape::uniform_by_volume || shape == SizeShape::log_normal; }
    // The number density in d of a continuous distribution, unnormalised (0 otherwise).
    double number_density(double d) const;
    // Its surface density n(d) d², unnormalised: the measure contacts land by (the surface rule).
    double surface_density(double d) const { return number_density(d) * d * d; }

    // One granule diameter drawn by number (not by volume), for filling a die.
    double sample_diameter(std::mt19937_64& rng) const;

    // Sauter mean d32 = <d^3>/<d^2> by number: the diameter of the monodisperse bed with the
    // same surface per volume.
    double sauter_diameter() const;
};

}  // namespace granpress
