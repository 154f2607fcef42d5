// The [dem] keys: the settling's numerics (source = "dem" only).
// Rows of the options schema (scene/key_rows.hpp); scene_keys.cpp joins them in reading order.
#include "scene/key_rows.hpp"

namespace tpdnet::detail::keys {

std::vector<SceneKey> dem_keys() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
      // [dem]: the settling's numerics (source = "dem" only)
      {{"dem", "restitution", K::number, "", "0.5", "> 0", "coefficient of restitution"},
       [](T t, N k, Scene& s) { s.packing.dem.restitution = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return is_dem(s) ? SceneValue(s.packing.dem.restitution) : SceneValue(); }},
      {{"dem", "modulus_scale", K::number, "", "from target_overlap_ratio", "(0, 1]",
        "softening of the modulus for the dynamics"},
       [](T t, N k, Scene& s) {
         const double x = *t.positive_number(k);
         if (x > 1.0) throw Error(t.place(k), "must lie in (0, 1] (a softening), got " + TableView::format(x));
         s.packing.dem.modulus_scale = x;
       },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) && s.packing.dem.modulus_scale > 0.0 ? SceneValue(s.packing.dem.modulus_scale) : SceneValue();
       },
       [](Scene& s) { s.packing.dem.modulus_scale = 0.0; }},
      {{"dem", "target_overlap_ratio", K::number, "", "2e-3", "> 0", "overlap / radius at the typical force"},
       [](T t, N k, Scene& s) { s.packing.dem.target_overlap_ratio = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.target_overlap_ratio) : SceneValue();
       }},
      {{"dem", "local_damping", K::number, "", "0.3", "[0, 1)", "local (Cundall) damping while settling"},
       [](T t, N k, Scene& s) {
         const double x = *t.non_negative_number(k);
         if (x >= 1.0) throw Error(t.place(k), "must lie in [0, 1)");
         s.packing.dem.local_damping = x;
       },
       [](const Scene& s) -> SceneValue { return is_dem(s) ? SceneValue(s.packing.dem.local_damping) : SceneValue(); }},
      {{"dem", "relax_local_damping", K::number, "", "0.7", "[0, 1)", "local damping once compacted"},
       [](T t, N k, Scene& s) {
         const double x = *t.non_negative_number(k);
         if (x >= 1.0) throw Error(t.place(k), "must lie in [0, 1)");
         s.packing.dem.relax_local_damping = x;
       },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.relax_local_damping) : SceneValue();
       }},
      {{"dem", "viscous_decay_steps", K::number, "", "10000", ">= 0", "steps over which viscous damping decays"},
       [](T t, N k, Scene& s) { s.packing.dem.viscous_decay_steps = *t.non_negative_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.viscous_decay_steps) : SceneValue();
       }},
      {{"dem", "rattler_decay_steps", K::number, "", "2000", ">= 0", "steps over which rattlers are damped"},
       [](T t, N k, Scene& s) { s.packing.dem.rattler_decay_steps = *t.non_negative_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.rattler_decay_steps) : SceneValue();
       }},
      {{"dem", "time_step_s", K::number, "s", "automatic", "> 0", "DEM time step"},
       [](T t, N k, Scene& s) { s.packing.dem.time_step_s = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) && s.packing.dem.time_step_s > 0.0 ? SceneValue(s.packing.dem.time_step_s) : SceneValue();
       },
       [](Scene& s) { s.packing.dem.time_step_s = 0.0; }},
      {{"dem", "kinetic_ratio", K::number, "", "1e-7", "> 0", "stop: kinetic energy ratio"},
       [](T t, N k, Scene& s) { s.packing.dem.stop.kinetic_ratio = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.stop.kinetic_ratio) : SceneValue();
       }},
      {{"dem", "force_ratio", K::number, "", "1e-3", "> 0", "stop: unbalanced force ratio"},
       [](T t, N k, Scene& s) { s.packing.dem.stop.force_ratio = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.stop.force_ratio) : SceneValue();
       }},
      {{"dem", "load_ratio", K::number, "", "0.01", "> 0", "stop: load balance ratio"},
       [](T t, N k, Scene& s) { s.packing.dem.stop.load_ratio = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.stop.load_ratio) : SceneValue();
       }},
      {{"dem", "max_steps", K::integer, "", "the settler's limit", "[1, 1e12]", "stop: step limit"},
       [](T t, N k, Scene& s) { s.packing.dem.stop.max_steps = *t.integer(k, 1, 1'000'000'000'000LL); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(static_cast<long long>(s.packing.dem.stop.max_steps)) : SceneValue();
       }},
      {{"dem", "gravity_m_per_s2", K::numbers, "m/s2", "[0, 0, 0]", "three numbers",
        "gravity (off: the seed's beds are horizontal)"},
       [](T t, N k, Scene& s) {
         const auto g = number_array(t, k);
         if (g.size() != 3) throw Error(t.place(k), "expected three numbers [gx, gy, gz] in m/s2");
         for (std::size_t d = 0; d < 3; ++d) s.packing.dem.gravity_m_per_s2[d] = g[d];
       },
       [](const Scene& s) -> SceneValue {
         if (!is_dem(s)) return {};
         const auto& g = s.packing.dem.gravity_m_per_s2;
         return std::vector<double>{g[0], g[1], g[2]};
       }},
      {{"dem", "target_porosity", K::number, "", "none (the solid's friction)", "(0, 1)",
        "coaxial3d: settle to this core porosity by the friction"},
       [](T t, N k, Scene& s) {
         const double x = *t.positive_number(k);
         if (!(x < 1.0)) throw Error(t.place(k), "must lie in (0, 1)");
         s.packing.dem.target_porosity = x;
       },
       [](const Scene& s) { return is_dem(s) ? optional_number(s.packing.dem.target_porosity) : SceneValue(); },
       [](Scene& s) { s.packing.dem.target_porosity.reset(); }},
      {{"dem", "target_porosity_tolerance", K::number, "", "0.01", "[0.001, 0.05]", "of target_porosity"},
       [](T t, N k, Scene& s) {
         const double x = *t.positive_number(k);
         if (!(x >= 1e-3 && x <= 0.05)) throw Error(t.place(k), "must lie in [0.001, 0.05]");
         s.packing.dem.target_porosity_tolerance = x;
       },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.target_porosity_tolerance) : SceneValue();
       }},
  };
}

}  // namespace tpdnet::detail::keys
