// What a uniform medium conducts on a bed between the bed's own hot and cold sets: the factor the sets'
// geometry puts into k_eff's formula, which [boundary] normalize divides out of a bed's k_eff.
#pragma once

#include <vector>

#include "tpdnet/bed/packing.hpp"
#include "tpdnet/geometry/boundary.hpp"
#include "tpdnet/network/contacts.hpp"
#include "tpdnet/physics/face_shape.hpp"

namespace tpdnet {

// The bed's pairs with their radical faces (tessellation::face_pairs), when a run has them already.
struct KnownFaces {
  const std::vector<Contact>* apart = nullptr;    // the neighbours apart, after the contacts
  const std::vector<FaceShape>* faces = nullptr;  // per pair: the contacts', then apart's
};

// k_eff / k of a uniform medium of conductivity k filling the bed's region, the set particles isothermal
// (as in the bed's own runs and in tpdnet resolve), from the same k_eff formula: 1 for a periodic cell, above
// 1 where isothermal spheres reach past the coaxial radii or the slab layers' centres. Solved on the bed's
// radical tessellation, each face the flux tubes from centre to centre (k A / d, exact for a uniform medium
// between free particles; through a held sphere the tube starts at its surface). Throws tpdnet::Error for a
// bed one particle deep (the tessellation is 3-D) or when no face joins the sets.
double uniform_medium_ratio(const Packing& packing, const std::vector<Contact>& contacts, const BoundarySpec& spec,
                            const BoundaryAssignment& boundary, KnownFaces known = {});

}  // namespace tpdnet
