// Renumbering of particles along a space-filling (Morton, Z-order) curve, so that neighbours in space are
// neighbours in memory during contact search, assembly and solve; with the map back to input order.
#pragma once

#include <vector>

#include "tpdnet/bed/packing.hpp"
#include "tpdnet/network/contacts.hpp"

namespace tpdnet {

// order[k] = the input index of the particle placed at position k (centres sorted by their Morton code on
// a 2^21 grid per axis over the bed's bounding box; ties by input index, so the order is deterministic).
std::vector<int> morton_order(const Packing& packing);

// The packing with its particles in `order` (order[k] = input index of new particle k).
Packing reorder_packing(const Packing& packing, const std::vector<int>& order);

// Contact forces re-indexed to the new numbering (i < j kept, sorted by (i, j)).
std::vector<ContactForce> reorder_contact_forces(const std::vector<ContactForce>& forces,
                                                 const std::vector<int>& order);

// Contacts re-indexed the same way (i < j kept, sorted by (i, j)).
std::vector<Contact> reorder_contacts(const std::vector<Contact>& contacts, const std::vector<int>& order);

}  // namespace tpdnet
