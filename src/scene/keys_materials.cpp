// The [solid], [conduction] and [fluid] keys: the phases and the conduction model.
// Rows of the options schema (scene/key_rows.hpp); scene_keys.cpp joins them in reading order.
#include "scene/key_rows.hpp"

namespace tpdnet::detail::keys {

std::vector<SceneKey> solid_keys() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
      // [solid]
      {{"solid", "material", K::string, "", "ss304", "a solid of data/materials.toml or a [solid.NAME]",
        "particles without a material column"},
       [](T t, N k, Scene& s) { s.material = t.required_string(k); },
       [](const Scene& s) -> SceneValue { return s.material; }},
      {{"solid", "hertz_radius", K::string, "", "textbook", "textbook | geometric-mean",
        "R* = r_i r_j / (r_i + r_j), or sqrt(r_i r_j) (the seed's wording)"},
       [](T t, N k, Scene& s) { s.models.hertz_radius = enum_key(t, k, hertz_radius_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.models.hertz_radius); }},
      {{"solid", "density_kg_per_m3", K::number, "kg/m3", "the material's", "> 0", "override of the material"},
       [](T t, N k, Scene& s) { set_override(s, k, *t.positive_number(k)); },
       [](const Scene& s) { return get_override(s, "density_kg_per_m3"); },
       [](Scene& s) { clear_override(s, "density_kg_per_m3"); }},
      {{"solid", "poisson_ratio", K::number, "", "the material's", "(-1, 0.5)", "override of the material"},
       [](T t, N k, Scene& s) {
         const double x = *t.number(k);
         in_range(t, k, x, x > -1.0 && x < 0.5, "(-1, 0.5)");
         set_override(s, k, x);
       },
       [](const Scene& s) { return get_override(s, "poisson_ratio"); },
       [](Scene& s) { clear_override(s, "poisson_ratio"); }},
      {{"solid", "youngs_modulus_Pa", K::number, "Pa", "the material's", "> 0", "override of the material"},
       [](T t, N k, Scene& s) { set_override(s, k, *t.positive_number(k)); },
       [](const Scene& s) { return get_override(s, "youngs_modulus_Pa"); },
       [](Scene& s) { clear_override(s, "youngs_modulus_Pa"); }},
      {{"solid", "conductivity_W_per_mK", K::number, "W/(m K)", "the material's", "[1e-6, 1e10]",
        "override of the material"},
       [](T t, N k, Scene& s) {
         // Aerogels conduct 0.01 W/(m K), diamond 2000: beyond these limits the contact and Biot terms
         // leave double precision (k = 1e-300 made max_biot infinite).
         const double x = *t.positive_number(k);
         in_range(t, k, x, x >= 1e-6 && x <= 1e10, "[1e-6, 1e10] W/(m K)");
         set_override(s, k, x);
       },
       [](const Scene& s) { return get_override(s, "conductivity_W_per_mK"); },
       [](Scene& s) { clear_override(s, "conductivity_W_per_mK"); }},
      {{"solid", "heat_capacity_J_per_kgK", K::number, "J/(kg K)", "the material's", "> 0", "override of the material"},
       [](T t, N k, Scene& s) { set_override(s, k, *t.positive_number(k)); },
       [](const Scene& s) { return get_override(s, "heat_capacity_J_per_kgK"); },
       [](Scene& s) { clear_override(s, "heat_capacity_J_per_kgK"); }},
      {{"solid", "friction_coefficient", K::number, "", "the material's", ">= 0", "override of the material"},
       [](T t, N k, Scene& s) { set_override(s, k, *t.non_negative_number(k)); },
       [](const Scene& s) { return get_override(s, "friction_coefficient"); },
       [](Scene& s) { clear_override(s, "friction_coefficient"); }},
  };
}

std::vector<SceneKey> conduction_keys() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
      // [conduction]: the model first (it sets the interior's default)
      {{"conduction", "model", K::string, "", "auto", conduction_model_choices(),
        "the conduction model (tpdnet models lists them; auto: radical_face on 3-D beds, vargas2002 on beds one "
        "particle deep); sets interior to the model's default"},
       [](T t, N k, Scene& s) {
         const std::string name = t.required_string(k);
         if (name == auto_conduction_model) {  // both models it stands for have no interior of their own
           s.models.conduction = name;
           s.models.interior = InteriorModel::none;
           return;
         }
         try {
           const auto model = make_conduction_model(name);
           s.models.conduction = model->info().name;
           s.models.interior = model->info().default_interior;
         } catch (const Error& e) {
           throw Error(t.place(k), e.what());
         }
       },
       [](const Scene& s) -> SceneValue { return s.models.conduction; }},
      {{"conduction", "interior", K::string, "", "the model's", "none | cylinder",
        "the particle's own resistance in series"},
       [](T t, N k, Scene& s) { s.models.interior = enum_key(t, k, interior_model_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.models.interior); }},
      {{"conduction", "face_factor_base", K::number, "", "the calibrated table", "> 0",
        "radical_face: its spreading factor's C0 held at every k_s/k_f (with face_factor_outside)"},
       [](T t, N k, Scene& s) { s.models.face_factor_base = t.positive_number(k); },
       [](const Scene& s) { return optional_number(s.models.face_factor_base); },
       [](Scene& s) { s.models.face_factor_base.reset(); }},
      {{"conduction", "face_factor_outside", K::number, "", "the calibrated table", ">= 0",
        "radical_face: its C1 (per share of the face outside the shadows), with face_factor_base"},
       [](T t, N k, Scene& s) { s.models.face_factor_outside = t.non_negative_number(k); },
       [](const Scene& s) { return optional_number(s.models.face_factor_outside); },
       [](Scene& s) { s.models.face_factor_outside.reset(); }},
      {{"conduction", "face_factor_outside_squared", K::number, "", "the calibrated table (0 with held factors)", "",
        "radical_face: its C2 (per squared share of the face outside the shadows), with face_factor_base and "
        "face_factor_outside"},
       [](T t, N k, Scene& s) { s.models.face_factor_outside_squared = t.number(k); },
       [](const Scene& s) { return optional_number(s.models.face_factor_outside_squared); },
       [](Scene& s) { s.models.face_factor_outside_squared.reset(); }},
  };
}

std::vector<SceneKey> fluid_keys() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
      // [fluid]: the gas before its pressure
      {{"fluid", "gas", K::string, "", "vacuum", "vacuum | a gas of data/fluids.toml or a [gas.NAME]",
        "the stagnant gas (vacuum drops the pressure)"},
       [](T t, N k, Scene& s) {
         s.fluid.gas = t.required_string(k);
         if (s.fluid.gas == "vacuum") s.fluid.pressure_Pa = 0.0;
       },
       [](const Scene& s) -> SceneValue { return s.fluid.gas; }},
      {{"fluid", "pressure_Pa", K::number, "Pa", "required with a gas", ">= 0 (0: vacuum)", "gas pressure", true},
       [](T t, N k, Scene& s) {
         const double p = *t.non_negative_number(k);
         if (s.fluid.gas == "vacuum" && p > 0.0)
           throw Error(t.place(k), "gas = \"vacuum\" has no pressure; name a gas or drop pressure_Pa");
         s.fluid.pressure_Pa = p;
       },
       [](const Scene& s) -> SceneValue { return s.fluid.pressure_Pa; }},
      {{"fluid", "temperature_K", K::number, "K", "(hot_K + cold_K) / 2", "> 0", "fluid properties at this T", true},
       [](T t, N k, Scene& s) { s.fluid.temperature_K = t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.fluid_temperature_K(); },
       [](Scene& s) { s.fluid.temperature_K.reset(); }},
      {{"fluid", "accommodation", K::number, "", "the gas's", "(0, 1]", "thermal accommodation (both surfaces)", true},
       [](T t, N k, Scene& s) { s.fluid.accommodation = t.positive_number(k); },
       [](const Scene& s) { return optional_number(s.fluid.accommodation); },
       [](Scene& s) { s.fluid.accommodation.reset(); }},
      {{"fluid", "kennard", K::string, "", "kennard", "kennard | as-printed",
        "jump distance with 2 gamma/(gamma+1), or the seed's printed gamma/(gamma+1)"},
       [](T t, N k, Scene& s) { s.models.kennard = enum_key(t, k, kennard_form_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.models.kennard); }},
      {{"fluid", "liquid", K::string, "", "none (a dry bed)", "a liquid of data/fluids.toml or a [liquid.NAME]",
        "liquid bridges at the contacts"},
       [](T t, N k, Scene& s) { s.fluid.liquid = t.required_string(k); },
       [](const Scene& s) { return optional_string(s.fluid.liquid); },
       [](Scene& s) { s.fluid.liquid.reset(); }},
      {{"fluid", "saturation", K::number, "", "none", "(0, 1]", "liquid volume / pore volume", true},
       [](T t, N k, Scene& s) { s.fluid.saturation = t.number(k); },
       [](const Scene& s) { return optional_number(s.fluid.saturation); },
       [](Scene& s) { s.fluid.saturation.reset(); }},
      {{"fluid", "filling_angle_deg", K::number, "deg", "none", "(0, max_filling_angle_deg]",
        "the bridges' half-angle (instead of saturation)", true},
       [](T t, N k, Scene& s) { s.fluid.filling_angle_deg = t.number(k); },
       [](const Scene& s) { return optional_number(s.fluid.filling_angle_deg); },
       [](Scene& s) { s.fluid.filling_angle_deg.reset(); }},
      {{"fluid", "max_filling_angle_deg", K::number, "deg", "45", "(0, 90)",
        "pendular limit: larger angles are refused"},
       [](T t, N k, Scene& s) { s.fluid.max_filling_angle_deg = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.fluid.max_filling_angle_deg; }},
  };
}

}  // namespace tpdnet::detail::keys
