// Per-pair conductances H_t = H_c + H_g + H_l from the scene's conduction model, for the contacts and the
// near neighbours apart. Only the terms a scene needs are computed: vacuum computes no gas term, a dry
// bed no liquid term.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/bed/network.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/network/contacts.hpp"
#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/physics/hertz.hpp"

namespace tpdnet {

// How much better a held particle's solid conducts than its material in the face models' tubes (isothermal,
// as tpdnet resolve holds its sets).
inline constexpr double held_solid_factor = 1e6;

struct ConductanceOptions {
  const ConductionModel* model = nullptr;            // the scene's [conduction] model (required)
  InteriorModel interior = InteriorModel::none;      // particle interior in series on the gas/liquid path
  HertzRadius hertz_radius = HertzRadius::textbook;  // radius in a = (3 F R / 4 E*)^(1/3)
  std::optional<GasPath> gas;                        // none: vacuum
  std::optional<LiquidPath> liquid;                  // none: dry
  BedContext bed;                                    // porosity of the bed's region
  // Pairs from this index on are near neighbours apart (gas only, no bridge); before it, contacts.
  std::size_t touching_pairs = static_cast<std::size_t>(-1);
  const std::vector<int>* input_row = nullptr;  // names particles in messages by input row
  // The Hertz contact radius of each pair from an earlier call with the same pairs (forces), particles,
  // solids and hertz_radius: re-used instead of computed (a re-solve at a new pressure skips its cube
  // roots). Ignored unless it has one entry per pair.
  const std::vector<double>* contact_radius_m = nullptr;
  // Per pair its radical face (tessellation/face_pairs.hpp), for the models that use faces; required for
  // them when a gas is on.
  const std::vector<FaceShape>* faces = nullptr;
  // Per pair the model's pair_quadrature of its face, from an earlier call with the same pairs and faces
  // (the same conductances, less the faces' geometry work). Ignored unless it has one entry per pair.
  const std::vector<conduction::FaceTubeNodes>* face_nodes = nullptr;
  // With them, per pair the columns the last call left (FaceTubeColumns), re-used and rewritten by this one.
  std::vector<conduction::FaceTubeColumns>* face_columns = nullptr;
  // Per particle whether it is held at a set temperature (hot or cold): for the models on faces, whose tubes
  // run through the solid, such a particle is isothermal throughout (its solid conducts 1e6 times better in
  // them), as tpdnet resolve holds it. Null: none.
  const std::vector<unsigned char>* held = nullptr;
};

struct ContactConductances {
  std::vector<EdgeConductance> per_contact;  // same order as the contacts
  std::vector<double> contact_radius_m;      // Hertz contact radius a of each contact
  // Max over contacts of H_t / (pi k_s r_min); equals the seed's Bi = 2a / (pi r) in vacuum. Contacts with a
  // held particle (`held`) are left out: that sphere is isothermal by construction.
  double max_biot = 0.0;
};

// `solids[m]` is the material of packing.material_names[m]. `pairs` are the contacts, then (from
// options.touching_pairs on) the near pairs apart. Throws tpdnet::Error (naming the contact) when a
// liquid bridge falls outside the model's validity or a contact radius reaches the particle's.
ContactConductances compute_conductances(const Packing& packing, const std::vector<const Solid*>& solids,
                                         const std::vector<Contact>& pairs, const ConductanceOptions& options);

// The model's pair_quadrature for every pair (`pairs`: the contacts then the near pairs, one face each), in
// parallel: for ConductanceOptions::face_nodes. Null when the model keeps none or when together they would
// exceed `budget_bytes` (then each query integrates its faces, as a single run does).
inline constexpr std::size_t face_quadrature_budget_bytes = std::size_t{1} << 30;
std::shared_ptr<const std::vector<conduction::FaceTubeNodes>> face_quadrature(
    const ConductionModel& model, const Packing& packing, const std::vector<Contact>& contacts,
    const std::vector<Contact>& near, const std::vector<FaceShape>& faces,
    std::size_t budget_bytes = face_quadrature_budget_bytes);

}  // namespace tpdnet
