#pragma once
// Size classes of the medium and how often each pair of classes is in contact.
#include <vector>

#include "granpress/material/formulation.hpp"
#include "granpress/material/material.hpp"
#include "granpress/medium/medium_model.hpp"

namespace granpress::medium {

// Pair-contact-frequency rule ("surface rule"): a contact end lands on a granule in proportion to
// its share of the particle surface, s_i = n_i R_i² / Σ n_j R_j² (n by number). The share of all
// contacts between classes i ≤ j is then (2 − δij) s_i s_j, which sums to 1 and gives class i the
// coordination Z R_i²/⟨R²⟩ (big granules have more neighbours, as in a real bed). Monodisperse: one
// pair type with share 1. Mixtures: the same rule over all components (random mixing), each
// component's surface share from its volume fraction and d32; one component of fraction 1 gives
// exactly the single material. For distributions with sieve limits the sums over classes become
// Gauss quadratures of the integral over both ends' sizes (make_pair_types with size nodes).
struct ClassSet {
    std::vector<SizeClass> classes;
    std::vector<int> component;  // index into the formulation's components, per class (0: one material)
    std::vector<double> number_fraction;
    std::vector<double> surface_share;
    double mean_particle_volume = 0.0;  // by number, m³: Σ n_i (4/3)π R_i³
};

ClassSet make_class_set(const std::vector<SizeClass>& classes);

// Pair types over the class set, each with the contact law of its two materials and sizes
// (DESIGN 1.1, 1.3).
std::vector<PairType> make_pair_types(const Formulation& formulation, NormalModel model, const ClassSet& set);

// The medium's pair types: the same surface rule as a quadrature of the double integral over both
// contact ends' sizes. Components with sieve limits (a size density) pair by iterated Gauss rules of
// `size_nodes` nodes in each size (from 3 nodes on, the outer one Gauss–Radau with the largest size as
// a node), on the two sides of the line where the per-particle cap δe = 2 min(κa Ra, κb Rb) has its
// kink (within one component: the triangle d_b ≤ d_a, counted twice): size_nodes² pair types per
// component pair. A discrete or monodisperse component pairs by the tensor rule over its classes
// (Gauss classes for the other end if that one has a density).
std::vector<PairType> make_pair_types(const Formulation& formulation, NormalModel model, int size_nodes);

// Mean granule volume by number over the formulation, m³, exact from its size distributions.
double mean_particle_volume(const Formulation& formulation);

}  // namespace granpress::medium
