// The pairs of a bed for the models on faces (ConductionModelInfo::uses_faces): the contacts, each with
// the radical face its spheres share, then the tessellation's neighbours apart with theirs.
#pragma once

#include <cstddef>
#include <vector>

#include "tpdnet/bed/packing.hpp"
#include "tpdnet/network/contacts.hpp"
#include "tpdnet/physics/face_shape.hpp"
#include "tpdnet/tessellation/laguerre.hpp"

namespace tpdnet::tessellation {

struct FacePairs {
  std::vector<Contact> apart;    // neighbours with a shared face that are not contacts (i < j, sorted)
  std::vector<FaceShape> faces;  // per pair: the contacts' first, then apart's (area 0: no shared face)
  std::size_t contacts_without_face = 0;
  std::size_t wall_faces = 0;
};

// The region the tessellation fills: the periodic cell of a periodic packing, else the box of the
// sphere surfaces (the domain of tpdnet resolve).
Region bed_region(const Packing& packing);

// Throws tpdnet::Error when two particles share two faces (a periodic cell too small for its particles).
FacePairs face_pairs(const Packing& packing, const std::vector<Contact>& contacts, const Region& region);

}  // namespace tpdnet::tessellation
