#pragma once
// Exact results for a head-on impact under the normal laws of DESIGN 1.2–1.3 (DESIGN 1.5):
// what `granpress collide` and the tests compare the integrated collision with.
#include "granpress/contact/pair.hpp"
#include "granpress/material/material.hpp"

namespace granpress::dem {

struct ImpactTheory {
    double yield_velocity = 0.0;    // vy, m/s (∞ for Hertz)
    double restitution = 1.0;       // e
    double contact_duration = 0.0;  // s; NaN where no closed form is implemented (impacts past δe)
    double max_overlap = 0.0;       // δm, m
    bool capped = false;            // δm passed δe: the capped branch was used
};

// `speed` is the relative normal speed of approach.
ImpactTheory impact_theory(const contact::PairProperties& pair, NormalModel model, double speed);

}  // namespace granpress::dem
