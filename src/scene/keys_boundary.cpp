// The [boundary] and [correlations] keys: the hot and cold sets, k_eff's geometry, the correlations' parameters.
// Rows of the options schema (scene/key_rows.hpp); scene_keys.cpp joins them in reading order.
#include "scene/key_rows.hpp"

namespace tpdnet::detail::keys {

std::vector<SceneKey> boundary_keys() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
      // [boundary]
      {{"boundary", "kind", K::string, "", "slab", "slab | coaxial | periodic",
        "the hot and cold sets' geometry (periodic: a sc/bcc/fcc lattice's cells, or a dump whose box is pp pp pp, "
        "under a mean gradient along axis)"},
       [](T t, N k, Scene& s) { s.boundary.kind = enum_key(t, k, boundary_kind_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.boundary.kind); }},
      {{"boundary", "axis", K::string, "", "z", "x | y | z", "heat flows along +axis (hot at the low end)"},
       [](T t, N k, Scene& s) { s.boundary.axis = enum_key(t, k, axis_from_string); },
       [](const Scene& s) -> SceneValue { return std::string(1, "xyz"[s.boundary.axis]); }},
      {{"boundary", "hot_K", K::number, "K", "310", "> 0, above cold_K", "temperature of the hot set", true},
       [](T t, N k, Scene& s) { s.boundary.hot_K = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.boundary.hot_K; }},
      {{"boundary", "cold_K", K::number, "K", "300", "> 0", "temperature of the cold set", true},
       [](T t, N k, Scene& s) { s.boundary.cold_K = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.boundary.cold_K; }},
      {{"boundary", "R1_m", K::number, "m", "required for coaxial", "> 0", "coaxial: hot for r < R1_m"},
       [](T t, N k, Scene& s) { s.boundary.R1_m = *t.positive_number(k); },
       [](const Scene& s) { return given(s.boundary.R1_m); },
       [](Scene& s) { s.boundary.R1_m = 0.0; }},
      {{"boundary", "R2_m", K::number, "m", "required for coaxial", "> R1_m", "coaxial: cold for r > R2_m"},
       [](T t, N k, Scene& s) { s.boundary.R2_m = *t.positive_number(k); },
       [](const Scene& s) { return given(s.boundary.R2_m); },
       [](Scene& s) { s.boundary.R2_m = 0.0; }},
      {{"boundary", "layer_tolerance_m", K::number, "m", "half the mean radius (surface rule: one mean diameter)",
        "> 0", "slab: centres this close to the end centre are hot/cold"},
       [](T t, N k, Scene& s) { s.boundary.layer_tolerance_m = *t.positive_number(k); },
       [](const Scene& s) { return given(s.boundary.layer_tolerance_m); },
       [](Scene& s) { s.boundary.layer_tolerance_m = 0.0; }},
      {{"boundary", "hot_layer_m", K::number, "m", "layer_tolerance_m", "> 0", "slab: the hot side's layer"},
       [](T t, N k, Scene& s) { s.boundary.hot_layer_m = *t.positive_number(k); },
       [](const Scene& s) { return given(s.boundary.hot_layer_m); },
       [](Scene& s) { s.boundary.hot_layer_m = 0.0; }},
      {{"boundary", "cold_layer_m", K::number, "m", "layer_tolerance_m", "> 0", "slab: the cold side's layer"},
       [](T t, N k, Scene& s) { s.boundary.cold_layer_m = *t.positive_number(k); },
       [](const Scene& s) { return given(s.boundary.cold_layer_m); },
       [](Scene& s) { s.boundary.cold_layer_m = 0.0; }},
      {{"boundary", "layer_rule", K::string, "", "auto", "auto | plane | surface",
        "slab: layers from the bed's end centre or each column's"},
       [](T t, N k, Scene& s) { s.boundary.layer_rule = enum_key(t, k, layer_rule_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.boundary.layer_rule); }},
      {{"boundary", "normalize", K::boolean, "", "false", "true | false",
        "also k_eff divided by what a uniform medium gives between the same sets (3-D beds)"},
       [](T t, N k, Scene& s) { s.boundary.normalize = t.required_boolean(k); },
       [](const Scene& s) -> SceneValue { return s.boundary.normalize; }},
  };
}

std::vector<SceneKey> correlations_keys() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
      // [correlations]
      {{"correlations", "zbs_shape_factor", K::number, "", "1.25", "> 0", "ZBS C_f (spheres)"},
       [](T t, N k, Scene& s) { s.correlations.zbs_shape_factor = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.correlations.zbs_shape_factor; }},
      {{"correlations", "zbs_flattening", K::number, "", "0.0077", ">= 0", "ZBS flattening coefficient"},
       [](T t, N k, Scene& s) { s.correlations.zbs_flattening = *t.non_negative_number(k); },
       [](const Scene& s) -> SceneValue { return s.correlations.zbs_flattening; }},
      {{"correlations", "masamune_alpha", K::number, "", "none", ">= 0", "Masamune-Smith (with masamune_film_ratio)"},
       [](T t, N k, Scene& s) { s.correlations.masamune_alpha = t.non_negative_number(k); },
       [](const Scene& s) { return optional_number(s.correlations.masamune_alpha); },
       [](Scene& s) { s.correlations.masamune_alpha.reset(); }},
      {{"correlations", "masamune_film_ratio", K::number, "", "none", ">= 0", "Masamune-Smith (with masamune_alpha)"},
       [](T t, N k, Scene& s) { s.correlations.masamune_film_ratio = t.non_negative_number(k); },
       [](const Scene& s) { return optional_number(s.correlations.masamune_film_ratio); },
       [](Scene& s) { s.correlations.masamune_film_ratio.reset(); }},
  };
}

}  // namespace tpdnet::detail::keys
