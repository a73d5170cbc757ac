#pragma once
// A test material with round numbers (MCC-like), monodisperse unless a test changes it.
#include "granpress/material/material.hpp"
#include "granpress/medium/medium_model.hpp"

namespace granpress::medium::testing {

inline Material test_material(double friction = 0.0) {
    Material m;
    m.name = "test granules";
    m.young_modulus = 7.5e9;
    m.poisson_ratio = 0.3;
    m.yield_pressure = 100e6;
    m.true_density = 1560.0;
    m.max_plastic_indentation_ratio = 0.22;
    m.sliding_friction = friction;
    m.rolling_friction = 0.0;
    m.wall_friction = 0.0;
    m.size.shape = SizeShape::monodisperse;
    m.size.diameter = 400e-6;
    return m;
}

inline MediumSettings test_settings(NormalModel model, double slope = 0.0) {
    MediumSettings s;
    s.model = model;
    s.initial_density = 0.64;
    s.closure.kind = ClosureKind::linear;
    s.closure.initial_coordination = 6.0;
    s.closure.coordination_slope = slope;
    s.orientation_nodes = 32;
    s.gap_nodes = 16;
    s.size_classes = 1;
    return s;
}

inline double effective_modulus(const Material& m) {
    return m.young_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
}

}  // namespace granpress::medium::testing
