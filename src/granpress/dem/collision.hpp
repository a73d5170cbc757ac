#pragma once
// A head-on two-body impact integrated by the DEM engine itself (same contact code, same
// velocity Verlet): sphere on sphere, or sphere on a rigid flat wall. No damping (DESIGN 1.4).
#include "granpress/material/material.hpp"

namespace granpress::dem {

struct CollisionSpec {
    double radius = 0.0;  // of each sphere, m
    double speed = 0.0;   // relative normal speed of approach, m/s
    bool against_wall = false;
    NormalModel model = NormalModel::thornton_ning_capped;
    int steps_per_contact = 4000;  // time step = Hertz duration at this speed / steps_per_contact
};

struct CollisionResult {
    double restitution = 0.0;       // separation speed / approach speed
    double contact_duration = 0.0;  // s, from touching to the force vanishing (interpolated)
    double max_overlap = 0.0;       // m
    double time_step = 0.0;         // s
    long steps = 0;
    double momentum_before = 0.0, momentum_after = 0.0;  // along the line of centres, kg m/s
};

CollisionResult simulate_collision(const Material& material, const CollisionSpec& spec);

}  // namespace granpress::dem
