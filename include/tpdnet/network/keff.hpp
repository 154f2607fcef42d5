// Heat flows through the hot and cold sets, the effective conductivity of a slab or coaxial bed
// (seed eqs. 19 and 20), the energy balance and the contact/gas/liquid breakdown.
#pragma once

#include <functional>
#include <vector>

#include "tpdnet/bed/network.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/geometry/boundary.hpp"
#include "tpdnet/network/contacts.hpp"

namespace tpdnet {

struct Breakdown {
  double contact = 0.0;  // fractions of the heat leaving the hot set
  double gas = 0.0;
  double liquid = 0.0;
};

struct KeffResult {
  double k_eff_W_per_mK = 0.0;
  double heat_flow_W = 0.0;       // Q leaving the hot set
  double heat_flow_cold_W = 0.0;  // Q leaving the cold set (negative at steady state)
  double energy_balance = 0.0;    // |Q_hot + Q_cold| / |Q_hot|
  Breakdown breakdown;
  int dimension = 3;  // 2 for a bed one particle deep
  // slab: L between the mean centres of the hot and cold layers, cross-section A = W * depth from the
  //       bounding box of the spheres (centre extent + one diameter for equal spheres).
  double length_m = 0.0;
  double cross_section_m2 = 0.0;
  // coaxial: mean radial centre position of the hot (cold) particles that touch a free particle (the bed's
  //          contacts, mark_set_layers; else the network's edges), and the bed's length along the axis.
  double inner_radius_m = 0.0;
  double outer_radius_m = 0.0;
  double height_m = 0.0;
};

// Marks the hot and cold particles that touch a free one in the bed's `contacts` (assignment.touches_free):
// the coaxial k_eff's layers, a property of the bed and its sets. Without it the layers are the set particles
// with any edge to a free one, and a model's gas edges apart (near pairs, a face model's faces) reach deeper
// into the sets than its contacts: R1 and R2 would move between vacuum and the faintest gas.
void mark_set_layers(BoundaryAssignment& assignment, const std::vector<Contact>& contacts);

// Sums values in place over the processes that hold the parts of a network (MPI_Allreduce under mpirun).
using SumOverParts = std::function<void(double* values, int count)>;

// `rise_K` holds T - T_cold per network node (see SteadySolution); `dimension` is bed_dimension's. A network
// part needs `sum_over_parts`: each part sums its own edges and nodes, and the parts add up.
KeffResult compute_keff(const Packing& packing, const Network& network, const std::vector<double>& rise_K,
                        const BoundarySpec& spec, const BoundaryAssignment& boundary, int dimension,
                        const SumOverParts& sum_over_parts = {});

}  // namespace tpdnet
