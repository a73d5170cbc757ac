#pragma once
// The effective medium as cohorts of contacts (DESIGN 1.6): pair types from the size classes,
// orientation nodes in c = cos θ0, and gap (or birth) nodes from the closure. Built once; the
// solvers only read it.
#include <vector>

#include "granpress/contact/contact_law.hpp"
#include "granpress/material/formulation.hpp"
#include "granpress/material/material.hpp"
#include "granpress/medium/settings.hpp"

namespace granpress::medium {

// Contacts between size classes a and b. `share` is the fraction of all contacts of the bed that
// are of this type; the rule (size_classes.cpp) is that a contact end lands on a class in
// proportion to that class's share of the particle surface.
struct PairType {
    int class_a = 0, class_b = 0;  // the ends' components (their classes, for pair types over a ClassSet)
    double radius_a = 0.0, radius_b = 0.0;
    double contact_distance = 0.0;  // Ra + Rb: centre distance at first touch
    double share = 1.0;
    contact::ContactLaw law;
    contact::UnloadingBranch cap_branch;   // contact::cap_branch(law.normal), made once
    double elastic_stiffness_ratio = 0.0;  // kn/kt on any Hertz-type branch: 2E*a / ((16/3)G*a)
    double limit_per_stiffness = 0.0;      // (Fn/kt)/(δ − δp) on a Hertz-type branch: E*/(4G*)
};

// One cohort: the contacts of one pair type, one orientation node, one gap/birth node.
struct Cohort {
    int pair = 0;
    int orientation = 0;              // index into MediumModel::orientation_cosines
    double orientation_cosine = 0.0;  // c = cos θ0
    double initial_distance = 0.0;    // r, centre distance in the initial bed (affine reference)
    double weight = 0.0;              // contacts per particle that this cohort stands for
    double touch_stretch = 1.0;       // λ at first touch (1: touching at D0; NaN: never closes)
    bool born = false;                // a linear-closure birth (counted in Z only once born)
};

struct MediumModel {
    Formulation formulation;
    MediumSettings settings;
    std::vector<PairType> pairs;
    std::vector<Cohort> cohorts;
    std::vector<double> orientation_cosines;  // the orientation nodes c, shared by every pair type and gap node
    std::vector<double> orientation_sines;    // √(1 − c²) of each node: every sweep's kinematics start from it
    // Particles per unit volume = relative density × this (D is mass-based: solid volume / bed volume).
    double particles_per_solid_volume = 0.0;
    double mean_particle_volume = 0.0;
};

// The orientation nodes of `settings` for a model of `pair_types` size pair types (resolves 0, automatic).
inline int orientation_nodes_for(const MediumSettings& settings, std::size_t pair_types) {
    if (settings.orientation_nodes > 0) return settings.orientation_nodes;
    return pair_types == 1 ? 40 : 20;
}

// InputError for settings the model cannot represent (node counts, a table that is not monotone…).
// The model's own settings hold the resolved node counts.
MediumModel build_medium_model(const Formulation& formulation, const MediumSettings& settings);
inline MediumModel build_medium_model(const Material& material, const MediumSettings& settings) {
    return build_medium_model(Formulation::single(material), settings);
}

// Gauss–Legendre nodes and weights on [a, b] (GSL), weights summing to b − a.
void gauss_legendre(int count, double a, double b, std::vector<double>& nodes, std::vector<double>& weights);

}  // namespace granpress::medium
