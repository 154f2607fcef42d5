// The bed's own conductivity from the network's temperatures: the heat flow over the mean gradient fitted in
// the bed's interior, away from the held sets and the walls, where the sets' geometry no longer shows.
#pragma once

#include <string>
#include <vector>

#include "tpdnet/bed/network.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/geometry/boundary.hpp"
#include "tpdnet/network/keff.hpp"

namespace tpdnet {

struct InteriorKeff {
  bool available = false;                // false: `note` says why (a periodic cell, too few interior particles)
  double k_eff_W_per_mK = 0.0;           // Q over A |dT/dz| (slab) or over 2 pi H |dT/d ln r| (coaxial)
  double standard_error_W_per_mK = 0.0;  // from the fitted slope's standard error
  std::size_t particles = 0;             // free particles in the fit
  double from_m = 0.0, to_m = 0.0;       // the fitted range of the axis coordinate (slab) or radius (coaxial)
  std::string note;
};

// Particles count as interior when their centres lie at least `margin_diameters` mean diameters from every
// hot or cold particle's centre along the gradient, and from the bed's ends along a coaxial bed's axis (its
// walls) or the lateral sides of a slab's box (the box of the sphere surfaces). The heat flow is the mean of the hot
// and cold sets' (keff's). `sum_over_parts` as for compute_keff.
InteriorKeff interior_keff(const Packing& packing, const Network& network, const std::vector<double>& rise_K,
                           const KeffResult& keff, const BoundarySpec& spec, const BoundaryAssignment& boundary,
                           double margin_diameters = 2.0, const SumOverParts& sum_over_parts = {});

}  // namespace tpdnet
