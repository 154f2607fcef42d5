// Per-contact conductances H_t = H_c + H_g + H_l from the chosen models. Only the terms a scene needs
// are computed: vacuum computes no gas term, a dry bed no liquid term.
#pragma once

#include <optional>
#include <vector>

#include "tpdnet/contacts.hpp"
#include "tpdnet/materials.hpp"
#include "tpdnet/packing.hpp"
#include "tpdnet/physics/contact_models.hpp"
#include "tpdnet/physics/gas_models.hpp"
#include "tpdnet/physics/hertz.hpp"
#include "tpdnet/physics/liquid_models.hpp"

namespace tpdnet {

// The parts of one contact's conductance, in W/K.
struct EdgeConductance {
  double contact_W_per_K = 0.0;
  double gas_W_per_K = 0.0;
  double liquid_W_per_K = 0.0;
  double total_W_per_K() const { return contact_W_per_K + gas_W_per_K + liquid_W_per_K; }
};

// The interstitial gas as the conductance models need it, evaluated at the scene's mean temperature.
struct GasState {
  GasModel model = GasModel::vargas2002;
  double conductivity_W_per_mK = 0.0;  // continuum k_g(T)
  double jump_distance_m = 0.0;        // M (Kennard), from the mean free path at (T, P)
};

struct LiquidState {
  LiquidModel model = LiquidModel::vargas2002;
  double conductivity_W_per_mK = 0.0;  // k_l(T)
  double filling_angle_rad = 0.0;      // the same on every contact
};

struct ConductanceOptions {
  ContactModel contact_model = ContactModel::vargas2002;  // solid-solid term
  HertzRadius hertz_radius = HertzRadius::textbook;       // radius in a = (3 F R / 4 E*)^(1/3)
  std::optional<GasState> gas;                            // none: vacuum
  std::optional<LiquidState> liquid;                      // none: dry
  const std::vector<int>* input_row = nullptr;            // names particles in messages by input row
};

struct ContactConductances {
  std::vector<EdgeConductance> per_contact;   // same order as the contacts
  std::vector<double> contact_radius_m;       // Hertz contact radius a of each contact
  // Max over contacts of H_t / (pi k_s r_min); equals the seed's Bi = 2a / (pi r) in vacuum.
  double max_biot = 0.0;
};

// `solids[m]` is the material of packing.material_names[m]. The gas and liquid terms use the smaller
// radius of the pair as r in the seed's geometry. Throws tpdnet::Error (naming the contact) when a
// liquid bridge falls outside the model's validity.
ContactConductances compute_conductances(const Packing& packing, const std::vector<const Solid*>& solids,
                                         const std::vector<Contact>& contacts, const ConductanceOptions& options);

}  // namespace tpdnet
