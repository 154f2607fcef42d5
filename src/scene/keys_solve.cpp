// The [solve] keys: the mode, the steady solver and the time integration.
// Rows of the options schema (scene/key_rows.hpp); scene_keys.cpp joins them in reading order.
#include "scene/key_rows.hpp"

namespace tpdnet::detail::keys {

std::vector<SceneKey> solve_keys() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
      // [solve]
      {{"solve", "mode", K::string, "", "steady", "steady | transient | explicit",
        "steady solve, CVODE BDF, or the seed's explicit update"},
       [](T t, N k, Scene& s) { s.solve.mode = enum_key(t, k, solve_mode_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.solve.mode); }},
      {{"solve", "solver", K::string, "", "auto", "auto | cholmod | amg | pcg-ic", "steady back end (auto: by rule)"},
       [](T t, N k, Scene& s) {
         const std::string name = t.required_string(k);
         if (const std::string why = unknown_steady_solver(name); !why.empty()) throw Error(t.place(k), why);
         s.solve.solver = name;
       },
       [](const Scene& s) -> SceneValue { return s.solve.solver; }},
      {{"solve", "amg_tolerance", K::number, "", "1e-12", "[1e-15, 1e-8]", "amg and pcg-ic relative residual"},
       [](T t, N k, Scene& s) {
         const double tol = *t.positive_number(k);
         if (tol < 1e-15)
           throw Error(t.place(k),
                       "must be at least 1e-15 (double precision cannot reach a smaller relative "
                       "residual), got " +
                           TableView::format(tol));
         if (tol > 1e-8)
           throw Error(t.place(k),
                       "must not exceed 1e-8 (a relative residual; looser ones leave the energy balance above "
                       "1e-6, which is a failed solve), got " +
                           TableView::format(tol));
         s.solve.amg_tolerance = tol;
       },
       [](const Scene& s) -> SceneValue { return s.solve.amg_tolerance; }},
      {{"solve", "amg_max_iterations", K::integer, "", "1000", "[1, 1000000]", "amg and pcg-ic iteration limit"},
       [](T t, N k, Scene& s) { s.solve.amg_max_iterations = static_cast<int>(*t.integer(k, 1, 1000000)); },
       [](const Scene& s) -> SceneValue { return static_cast<long long>(s.solve.amg_max_iterations); }},
      {{"solve", "ordering", K::string, "", "rcm", "rcm | natural", "free-node numbering"},
       [](T t, N k, Scene& s) { s.solve.ordering = enum_key(t, k, free_ordering_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.solve.ordering); }},
      {{"solve", "rtol", K::number, "", "1e-6", "[1e-15, 1e-2]", "transient: CVODE relative tolerance"},
       [](T t, N k, Scene& s) {
         const double x = *t.positive_number(k);
         if (!(x >= 1e-15 && x <= 1e-2))
           throw Error(t.place(k),
                       "must lie in [1e-15, 1e-2] (a relative tolerance; looser ones let BDF leave the boundary "
                       "temperatures' range), got " +
                           TableView::format(x));
         s.solve.rtol = x;
       },
       [](const Scene& s) -> SceneValue { return s.solve.rtol; }},
      {{"solve", "atol", K::number, "K", "1e-6", "[1e-12, 0.01] (hot_K - cold_K)",
        "transient: CVODE absolute tolerance"},
       [](T t, N k, Scene& s) { s.solve.atol_K = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.solve.atol_K; }},
      {{"solve", "t_end_s", K::number, "s", "required unless until_steady (then 2 ln(1/steady_tol) E/Q)",
        "[1e-9, 1e12]",
        "transient and explicit: stop time (with until_steady: the limit; left out, both modes take 2 ln(1/steady_tol) "
        "times the bed's filling time E/Q and report it as t_limit_s)"},
       [](T t, N k, Scene& s) {
         const double x = *t.positive_number(k);
         if (!(x <= max_t_end_s))
           throw Error(t.place(k), "must not exceed 1e12 s (about 32 000 years), got " + TableView::format(x));
         if (!(x >= min_t_end_s))
           throw Error(t.place(k), "must be at least 1e-9 s (CVODE's first step cannot be resolved below it), got " +
                                       TableView::format(x));
         s.solve.t_end_s = x;
       },
       [](const Scene& s) { return given(s.solve.t_end_s); },
       [](Scene& s) { s.solve.t_end_s = 0.0; }},
      {{"solve", "until_steady", K::boolean, "", "false", "true | false",
        "stop when the hot and cold heat flows agree and stop changing"},
       [](T t, N k, Scene& s) { s.solve.until_steady = t.required_boolean(k); },
       [](const Scene& s) -> SceneValue { return s.solve.until_steady; }},
      {{"solve", "steady_tol", K::number, "", "1e-4", "> 0", "of until_steady"},
       [](T t, N k, Scene& s) { s.solve.steady_tol = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.solve.steady_tol; }},
      {{"solve", "output_times_s", K::numbers, "s", "[]", "each >= 0", "temperature snapshots"},
       [](T t, N k, Scene& s) {
         auto times = number_array(t, k);
         for (double x : times)
           if (!(x >= 0.0)) throw Error(t.place(k), "times must be finite and >= 0");
         std::sort(times.begin(), times.end());
         s.solve.output_times_s = times;
       },
       [](const Scene& s) -> SceneValue { return s.solve.output_times_s; }},
      {{"solve", "initial_K", K::number, "K", "cold_K", "> 0", "uniform initial temperature"},
       [](T t, N k, Scene& s) { s.solve.initial_K = t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.solve.initial_K.value_or(s.boundary.cold_K); },
       [](Scene& s) { s.solve.initial_K.reset(); }},
      {{"solve", "dt_s", K::number, "s", "0.9 of the stability bound", "> 0 (above the bound: refused)",
        "explicit: the time step"},
       [](T t, N k, Scene& s) { s.solve.dt_s = t.positive_number(k); },
       [](const Scene& s) { return optional_number(s.solve.dt_s); },
       [](Scene& s) { s.solve.dt_s.reset(); }},
      {{"solve", "explicit_form", K::string, "", "exponential", "exponential | linear",
        "explicit: the seed's eq. 5, or forward Euler"},
       [](T t, N k, Scene& s) { s.solve.explicit_form = enum_key(t, k, explicit_form_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.solve.explicit_form); }},
      {{"solve", "linear_solver", K::string, "", "auto", "auto | klu | gmres-cholmod | gmres-amg",
        "transient: CVODE's linear solver"},
       [](T t, N k, Scene& s) { s.solve.linear_solver = enum_key(t, k, transient_linear_solver_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.solve.linear_solver); }},
      {{"solve", "max_steps", K::integer, "", "20000000", "[1, 1e12]", "transient and explicit: step limit"},
       [](T t, N k, Scene& s) { s.solve.max_steps = static_cast<long>(*t.integer(k, 1, 1'000'000'000'000LL)); },
       [](const Scene& s) -> SceneValue { return static_cast<long long>(s.solve.max_steps); }},
      {{"solve", "probes", K::integers, "", "[]", "particle rows >= 0", "particles whose temperature is recorded"},
       [](T t, N k, Scene& s) {
         std::vector<int> probes;
         const std::vector<long long> rows = *t.integer_array(k);
         for (long long i : rows) {
           if (i < 0 || i > 2147483647LL) throw Error(t.place(k), "particle indices must be >= 0");
           probes.push_back(static_cast<int>(i));
         }
         s.solve.probes = probes;
       },
       [](const Scene& s) -> SceneValue {
         return std::vector<long long>(s.solve.probes.begin(), s.solve.probes.end());
       }},
  };
}

}  // namespace tpdnet::detail::keys
