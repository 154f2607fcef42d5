// tpdnet._tpdnet, the compiled half of `import tpdnet`: scenes read and set by key through the options
// schema, runs, models (bed, network and factorization built once), sweeps, DEM packing, transient and
// explicit runs; arrays come back as numpy arrays in input row order. src/python/tpdnet/ wraps it.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "scene/scene_bed.hpp"
#include "scene/scene_key_table.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/output/resolve_output.hpp"
#include "tpdnet/output/results.hpp"
#include "tpdnet/resolve/resolve.hpp"
#include "tpdnet/run/keff_tensor.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/run/sweep.hpp"
#include "tpdnet/scene/scene.hpp"
#include "tpdnet/scene/scene_keys.hpp"

namespace py = pybind11;

namespace tpdnet::python {

namespace {

// A run that solved but failed numerically (the CLI's exit code 3).
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const MaterialLibrary& library() {
  static const MaterialLibrary builtin = MaterialLibrary::builtin();  // read once; never changed
  return builtin;
}

py::object to_python(const SceneValue& value) {
  return std::visit(
      [](const auto& x) -> py::object {
        if constexpr (std::is_same_v<std::decay_t<decltype(x)>, std::monostate>)
          return py::none();
        else
          return py::cast(x);
      },
      value);
}

// A Python value for a key of `type`; what the key's reader refuses it names itself.
SceneValue from_python(const py::handle& h, KeyType type, const std::string& place) {
  if (h.is_none()) return std::monostate{};
  if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
  if (py::isinstance<py::int_>(h)) {
    if (type == KeyType::number) return h.cast<double>();
    return h.cast<long long>();
  }
  if (py::isinstance<py::float_>(h)) return h.cast<double>();
  if (py::isinstance<py::str>(h)) return h.cast<std::string>();
  if (py::isinstance<py::dict>(h)) {
    std::map<std::string, std::string> out;
    for (const auto& [k, v] : h.cast<py::dict>()) out[py::str(k).cast<std::string>()] = py::str(v).cast<std::string>();
    return out;
  }
  if (py::isinstance<py::sequence>(h) || py::isinstance<py::array>(h)) {
    const py::list items = py::module_::import("builtins").attr("list")(h);
    if (type == KeyType::integers) {
      std::vector<long long> out;
      for (const auto& e : items) {
        if (!py::isinstance<py::int_>(e) && !py::isinstance(e, py::module_::import("numpy").attr("integer")))
          throw Error(place, "expected a list of integers, found " + py::str(py::type::of(e)).cast<std::string>());
        out.push_back(e.cast<long long>());
      }
      return out;
    }
    std::vector<double> out;
    for (const auto& e : items) out.push_back(e.cast<double>());
    return out;
  }
  throw Error(place, "expected a " + to_string(type) + ", got " + py::str(py::type::of(h)).cast<std::string>());
}

// A Python dict (sections of keys, like the TOML file) as a TOML value.
toml::value to_toml(const py::handle& h) {
  if (py::isinstance<py::dict>(h)) {
    toml::table t;
    for (const auto& [k, v] : h.cast<py::dict>()) t.emplace(py::str(k).cast<std::string>(), to_toml(v));
    return t;
  }
  if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
  if (py::isinstance<py::int_>(h)) return static_cast<toml::integer>(h.cast<long long>());
  if (py::isinstance<py::float_>(h)) return h.cast<double>();
  if (py::isinstance<py::str>(h)) return h.cast<std::string>();
  if (py::isinstance<py::sequence>(h) || py::isinstance<py::array>(h)) {
    toml::array a;
    for (const auto& e : py::module_::import("builtins").attr("list")(h)) a.push_back(to_toml(e));
    return a;
  }
  throw Error("Scene(dict)", "cannot read a value of type " + py::str(py::type::of(h)).cast<std::string>());
}

std::string place_of(const SceneKeyInfo& key) {
  return "python: " +
         (key.section.empty() ? std::string(key.name) : "[" + std::string(key.section) + "] " + std::string(key.name));
}

// A bed given from Python: positions, radii, optional materials and contact forces.
struct GivenPacking {
  Packing packing;
  std::optional<std::vector<ContactForce>> contacts;
  bool materials_given = false;
};

GivenPacking make_packing(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& positions_m,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& radii_m,
    const std::optional<std::vector<std::string>>& materials,
    const std::optional<py::array_t<long long, py::array::c_style | py::array::forcecast>>& pairs,
    const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>& force_N) {
  if (positions_m.ndim() != 2 || positions_m.shape(1) != 3)
    throw Error("Packing positions_m", "expected an array of shape (N, 3), in m");
  const auto n = static_cast<std::size_t>(positions_m.shape(0));
  if (radii_m.ndim() != 1 || static_cast<std::size_t>(radii_m.shape(0)) != n)
    throw Error("Packing radii_m", "expected " + std::to_string(n) + " radii (one per position), in m");
  if (materials && materials->size() != n)
    throw Error("Packing materials", "expected " + std::to_string(n) + " names (one per position)");
  GivenPacking g;
  g.materials_given = materials.has_value();
  g.packing.material_names = {""};  // filled with the scene's [solid] material when none are given
  if (materials) g.packing.material_names.clear();
  auto x = positions_m.unchecked<2>();
  auto r = radii_m.unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) {
    Particle p;
    p.position_m = {x(i, 0), x(i, 1), x(i, 2)};
    p.radius_m = r(i);
    p.material = materials ? g.packing.material_index((*materials)[i]) : 0;
    g.packing.particles.push_back(p);
  }
  validate_packing(g.packing, "Packing");
  if (pairs.has_value() != force_N.has_value())
    throw Error("Packing contacts", "give both the pairs (M, 2) and their normal forces (M), in N");
  if (pairs) {
    if (pairs->ndim() != 2 || pairs->shape(1) != 2) throw Error("Packing contacts", "expected pairs of shape (M, 2)");
    if (force_N->ndim() != 1 || force_N->shape(0) != pairs->shape(0))
      throw Error("Packing contacts", "expected one force per pair");
    auto ij = pairs->unchecked<2>();
    auto f = force_N->unchecked<1>();
    // Rows outside int's range become -1, which validate_contact_forces refuses with the others.
    auto row = [](long long v) { return v < 0 || v > std::numeric_limits<int>::max() ? -1 : static_cast<int>(v); };
    std::vector<ContactForce> c;
    for (py::ssize_t k = 0; k < pairs->shape(0); ++k) c.push_back({row(ij(k, 0)), row(ij(k, 1)), f(k), 0});
    validate_contact_forces(c, n, "Packing contacts");
    g.contacts = std::move(c);
  }
  return g;
}

py::array_t<double> array_of(const std::vector<double>& v) {
  return py::array_t<double>(py::ssize_t(v.size()), v.data());
}
py::array_t<long long> array_of(const std::vector<int>& v) {
  std::vector<long long> w(v.begin(), v.end());
  return py::array_t<long long>(py::ssize_t(w.size()), w.data());
}

// The given bed as the runner takes it: without materials of its own, every particle is the scene's
// [solid] material.
Packing packing_for(const GivenPacking& given, const Scene& scene) {
  Packing p = given.packing;
  if (!given.materials_given) p.material_names = {scene.material};
  return p;
}

// A finished run with the scene it ran.
struct PyResult {
  Scene scene;
  RunResult result;
};

// Per network node -> per input row (NaN for particles not in the network).
py::array_t<double> by_input_row(const RunResult& r, const std::vector<double>& rise_K) {
  const std::size_t n = r.packing->size();
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) o(static_cast<py::ssize_t>(i)) = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t v = 0; v < r.network.node_count() && v < rise_K.size(); ++v)
    o(r.input_row(r.network.particle[v])) = r.network.cold_K + rise_K[v];
  return out;
}

py::dict particles_dict(const RunResult& r) {
  const ParticleTable t = particle_table(r);
  py::array_t<double> x({static_cast<py::ssize_t>(t.position_m.size()), py::ssize_t(3)});
  auto xm = x.mutable_unchecked<2>();
  for (std::size_t k = 0; k < t.position_m.size(); ++k)
    for (py::ssize_t d = 0; d < 3; ++d)
      xm(static_cast<py::ssize_t>(k), d) = t.position_m[k][static_cast<std::size_t>(d)];
  py::dict d;
  d["particle"] = array_of(t.particle);
  d["position_m"] = x;
  d["radius_m"] = array_of(t.radius_m);
  d["role"] = py::cast(t.role);
  d["temperature_K"] = array_of(t.temperature_K);
  return d;
}

py::dict contacts_dict(const RunResult& r) {
  const PairTable t = pair_table(r);
  py::dict d;
  d["i"] = array_of(t.i);
  d["j"] = array_of(t.j);
  d["force_N"] = array_of(t.force_N);
  d["contact_radius_m"] = array_of(t.contact_radius_m);
  d["H_c_W_per_K"] = array_of(t.H_contact_W_per_K);
  d["H_g_W_per_K"] = array_of(t.H_gas_W_per_K);
  d["H_l_W_per_K"] = array_of(t.H_liquid_W_per_K);
  d["gap_m"] = array_of(t.gap_m);
  return d;
}

py::object series_dict(const RunResult& r) {
  if (!r.transient) return py::none();
  const TransientResult& s = r.transient->series;
  std::vector<double> t, hot, cold;
  for (const TimeSample& x : s.history) t.push_back(x.t_s), hot.push_back(x.hot_W), cold.push_back(x.cold_W);
  py::dict d;
  d["t_s"] = array_of(t);
  d["hot_W"] = array_of(hot);
  d["cold_W"] = array_of(cold);
  d["snapshot_times_s"] = array_of(s.snapshot_times_s);
  py::list snaps;
  for (const auto& snap : s.snapshots) snaps.append(by_input_row(r, snap));
  d["snapshots_K"] = snaps;
  d["method"] = s.method;
  d["steps"] = s.steps;
  return d;
}

PyResult checked(Scene scene, RunResult r) {
  if (!r.ok()) throw SolverError(scene.source + ": " + r.failure());
  return {std::move(scene), std::move(r)};
}

// A DEM settle's progress hook that stops it on Ctrl-C (or on an exception raised by `callback`).
// It holds the callback as a borrowed handle (the caller's object outlives the call), so that copies of
// the hook made while the GIL is released touch no reference count.
dem::SettleProgressFn interruptible(const py::handle& callback = py::none()) {
  return [callback](const dem::SettleProgress& s) {
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!callback.is_none())
      callback(py::dict(py::arg("step") = s.step, py::arg("time_s") = s.time_s,
                        py::arg("kinetic_ratio") = s.kinetic_ratio, py::arg("force_ratio") = s.force_ratio,
                        py::arg("piston_force_N") = s.piston_force_N, py::arg("load_N") = s.load_N));
  };
}

// A transient or explicit run's progress hook that stops it on Ctrl-C.
TimeProgressFn interruptible_time() {
  return [](double) {
    py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
}

// Runs under a released GIL; input errors and numerical failures raise.
PyResult run_scene_py(const Scene& scene, const GivenPacking* given) {
  validate_scene(scene);
  RunResult r;
  const dem::SettleProgressFn progress = interruptible();
  {
    py::gil_scoped_release release;
    if (!given) {
      r = run_scene(scene, library(), progress, interruptible_time());
    } else {
      SceneRunner runner(scene, library(), packing_for(*given, scene), given->contacts);
      r = runner.run(scene, interruptible_time());
    }
  }
  return checked(scene, std::move(r));
}

// A model is built to be solved many times: the solver rule then picks as for a long sweep (pcg-ic, each
// CG started from the earlier solutions; CHOLMOD, its factor re-used as CG's preconditioner, for 2-D beds
// beyond 10 000 free nodes).
constexpr std::size_t model_expected_solves = 1000;

// A bed, its network and the factorization's analysis built once; k_eff for changed sweepable keys.
class Model {
 public:
  Model(const Scene& scene, const GivenPacking* given) : base_(scene) {
    validate_scene(base_);
    const dem::SettleProgressFn progress = interruptible();
    py::gil_scoped_release release;
    if (!given) {
      runner_ = std::make_unique<SceneRunner>(base_, library(), progress, model_expected_solves);
    } else {
      runner_ = std::make_unique<SceneRunner>(base_, library(), packing_for(*given, base_), given->contacts,
                                              model_expected_solves);
    }
  }
  PyResult run(const py::kwargs& changes) {
    Scene scene = base_;
    for (const auto& [k, v] : changes) {
      const std::string key = k.cast<std::string>();
      const std::string dotted = key.find('.') == std::string::npos ? dotted_of(key) : key;
      set_scene_number(scene, dotted, v.cast<double>());
    }
    RunResult r;
    {
      py::gil_scoped_release release;
      r = runner_->run(scene, interruptible_time());
    }
    return checked(scene, std::move(r));
  }
  double k_eff(const py::kwargs& changes) {
    const PyResult r = run(changes);
    if (!r.result.has_keff()) throw SolverError(base_.source + ": no k_eff (the run is not steady)");
    return r.result.keff.k_eff_W_per_mK;
  }
  int analyses() const { return runner_->analyses(); }

 private:
  // pressure_Pa -> fluid.pressure_Pa: a sweepable key's name alone, when it is unique.
  static std::string dotted_of(const std::string& name) { return sweepable_key_named(name); }
  Scene base_;
  std::unique_ptr<SceneRunner> runner_;
};

}  // namespace
}  // namespace tpdnet::python

PYBIND11_MODULE(_tpdnet, m) {
  using namespace tpdnet;
  using namespace tpdnet::python;
  m.doc() = "tpdnet: effective thermal conductivity of granular beds by contact-conductance networks";
  static py::exception<Error> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<SolverError> solver_error(m, "SolverError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SolverFailure& e) {
      PyErr_SetString(solver_error.ptr(), e.what());
    } catch (const Error& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const SolverError& e) {
      PyErr_SetString(solver_error.ptr(), e.what());
    }
  });

  m.def("keys", [] {
    py::list out;
    for (const SceneKeyInfo& k : scene_keys()) {
      py::dict d;
      d["key"] = k.dotted();
      d["section"] = std::string(k.section);
      d["name"] = std::string(k.name);
      d["type"] = to_string(k.type);
      d["unit"] = std::string(k.unit);
      d["default"] = std::string(k.default_value);
      d["allowed"] = std::string(k.allowed);
      d["doc"] = std::string(k.doc);
      d["sweepable"] = k.sweepable;
      out.append(d);
    }
    return out;
  });

  py::class_<Scene>(m, "_Scene")
      .def_static("default", &default_scene)
      .def_static("from_file", [](const std::string& path) { return load_scene(path); })
      .def_static("from_text", [](const std::string& text,
                                  const std::string& base_dir) { return parse_scene(text, "<string>", base_dir); })
      .def_static("from_dict",
                  [](const py::dict& sections, const std::string& base_dir) {
                    return detail::parse_scene_table(to_toml(sections), "Scene(dict)", base_dir, false);
                  })
      .def("get", [](const Scene& s, const std::string& key) { return to_python(scene_value(s, key)); })
      .def("set",
           [](Scene& s, const std::string& key, const py::handle& value) {
             const SceneKeyInfo& k = scene_key(key);
             set_scene_value(s, key, from_python(value, k.type, place_of(k)), "python");
           })
      .def("validate", [](const Scene& s) { validate_scene(s); })
      .def("to_json", [](const Scene& s) { return scene_to_json(s).dump(); })
      .def("copy", [](const Scene& s) { return Scene(s); })
      .def_property_readonly("source", [](const Scene& s) { return s.source; });

  py::class_<GivenPacking>(m, "_Packing")
      .def(py::init(&make_packing), py::arg("positions_m"), py::arg("radii_m"), py::arg("materials") = py::none(),
           py::arg("pairs") = py::none(), py::arg("force_N") = py::none())
      .def_property_readonly("size", [](const GivenPacking& g) { return g.packing.size(); })
      .def_property_readonly("positions_m",
                             [](const GivenPacking& g) {
                               py::array_t<double> x({static_cast<py::ssize_t>(g.packing.size()), py::ssize_t(3)});
                               auto xm = x.mutable_unchecked<2>();
                               for (std::size_t i = 0; i < g.packing.size(); ++i)
                                 for (py::ssize_t d = 0; d < 3; ++d)
                                   xm(static_cast<py::ssize_t>(i), d) =
                                       g.packing.particles[i].position_m[static_cast<std::size_t>(d)];
                               return x;
                             })
      .def_property_readonly("radii_m",
                             [](const GivenPacking& g) {
                               std::vector<double> r;
                               for (const auto& p : g.packing.particles) r.push_back(p.radius_m);
                               return array_of(r);
                             })
      .def_property_readonly("materials",
                             [](const GivenPacking& g) -> py::object {
                               if (!g.materials_given) return py::none();
                               std::vector<std::string> names;
                               for (const auto& p : g.packing.particles)
                                 names.push_back(g.packing.material_names[static_cast<std::size_t>(p.material)]);
                               return py::cast(names);
                             })
      .def_property_readonly("contacts", [](const GivenPacking& g) -> py::object {
        if (!g.contacts) return py::none();
        py::array_t<long long> ij({static_cast<py::ssize_t>(g.contacts->size()), py::ssize_t(2)});
        auto w = ij.mutable_unchecked<2>();
        std::vector<double> f;
        for (std::size_t k = 0; k < g.contacts->size(); ++k) {
          w(static_cast<py::ssize_t>(k), 0) = (*g.contacts)[k].i;
          w(static_cast<py::ssize_t>(k), 1) = (*g.contacts)[k].j;
          f.push_back((*g.contacts)[k].force_N);
        }
        return py::make_tuple(ij, array_of(f));
      });

  py::class_<PyResult>(m, "_Result")
      .def("to_json", [](const PyResult& r) { return result_to_json(r.scene, r.result).dump(); })
      .def_property_readonly("k_eff_W_per_mK",
                             [](const PyResult& r) -> py::object {
                               if (!r.result.has_keff()) return py::none();
                               return py::float_(r.result.keff.k_eff_W_per_mK);
                             })
      .def_property_readonly("k_eff_interior_W_per_mK",
                             [](const PyResult& r) -> py::object {
                               if (!r.result.has_keff() || !r.result.interior_fit.available) return py::none();
                               return py::float_(r.result.interior_fit.k_eff_W_per_mK);
                             })
      .def_property_readonly("k_eff_normalized_W_per_mK",
                             [](const PyResult& r) -> py::object {
                               if (!r.result.has_keff() || !r.result.uniform_medium_ratio) return py::none();
                               return py::float_(r.result.k_eff_normalized_W_per_mK());
                             })
      .def_property_readonly("temperatures_K",
                             [](const PyResult& r) { return by_input_row(r.result, r.result.final_rise_K()); })
      .def_property_readonly("particles", [](const PyResult& r) { return particles_dict(r.result); })
      .def_property_readonly("contacts", [](const PyResult& r) { return contacts_dict(r.result); })
      .def_property_readonly("series", [](const PyResult& r) { return series_dict(r.result); })
      .def_property_readonly("warnings", [](const PyResult& r) { return r.result.warnings; });

  m.def(
      "run", [](const Scene& s, const GivenPacking* p) { return run_scene_py(s, p); }, py::arg("scene"),
      py::arg("packing") = nullptr);

  // A periodic cell's k_eff tensor (run --tensor): the JSON's k_eff_tensor as a dict.
  m.def("keff_tensor", [](const Scene& scene) {
    const PyResult along = run_scene_py(scene, nullptr);
    KeffTensor t;
    {
      py::gil_scoped_release release;
      t = periodic_keff_tensor(scene, library(), along.result);
    }
    return py::module_::import("json").attr("loads")(tensor_to_json(t).dump());
  });

  py::class_<Model>(m, "_Model")
      .def(py::init<const Scene&, const GivenPacking*>(), py::arg("scene"), py::arg("packing") = nullptr)
      .def("run", &Model::run)
      .def("k_eff", &Model::k_eff)
      .def_property_readonly("analyses", &Model::analyses);

  m.def("sweep", [](const Scene& scene, const std::string& key, const std::vector<double>& values) {
    validate_scene(scene);
    SweepSpec spec{key, SweepSpacing::values, values};
    SweepResult r;
    {
      py::gil_scoped_release release;
      r = run_sweep(scene, library(), spec);
    }
    std::vector<double> k, interior, contact, gas, liquid;
    py::list ok, messages;
    for (const SweepRow& row : r.rows) {
      k.push_back(row.ok ? row.keff.k_eff_W_per_mK : std::numeric_limits<double>::quiet_NaN());
      interior.push_back(row.ok && row.interior_fit.available ? row.interior_fit.k_eff_W_per_mK
                                                              : std::numeric_limits<double>::quiet_NaN());
      contact.push_back(row.keff.breakdown.contact), gas.push_back(row.keff.breakdown.gas);
      liquid.push_back(row.keff.breakdown.liquid);
      ok.append(row.ok), messages.append(row.message);
    }
    py::dict d;
    d["key"] = key;
    d["values"] = array_of(values);
    d["k_eff_W_per_mK"] = array_of(k);
    d["k_eff_interior_W_per_mK"] = array_of(interior);  // NaN where the bed has no interior to fit
    if (r.uniform_medium_ratio) {
      std::vector<double> normalized = k;  // a failed point's NaN stays NaN
      for (double& x : normalized) x /= *r.uniform_medium_ratio;
      d["k_eff_normalized_W_per_mK"] = array_of(normalized);
    }
    d["contact_fraction"] = array_of(contact);
    d["gas_fraction"] = array_of(gas);
    d["liquid_fraction"] = array_of(liquid);
    d["ok"] = ok;
    d["message"] = messages;
    d["analyses"] = r.analyses;
    d["factorizations"] = r.factorizations;
    return d;
  });

  // The resolved solve: options by name (ResolveOptions' fields); returns the CLI's JSON.
  m.def(
      "resolve",
      [](const Scene& scene, const py::dict& kwargs) {
        validate_scene(scene);
        resolve::ResolveOptions o;
        for (const auto& [key, value] : kwargs) {
          const std::string k = py::str(key);
          if (k == "cells_per_diameter")
            o.cells_per_diameter = value.cast<double>();
          else if (k == "levels")
            o.levels = value.cast<int>();
          else if (k == "refinement")
            o.refinement = value.cast<double>();
          else if (k == "samples")
            o.samples = value.cast<int>();
          else if (k == "neck_min_cells")
            o.neck_min_cells = value.cast<double>();
          else if (k == "link_below_cells")
            o.link_below_cells = value.cast<double>();
          else if (k == "grading")
            o.grading = value.cast<double>();
          else if (k == "omit_necks")
            o.omit_necks = value.cast<bool>();
          else if (k == "temperature_jump")
            o.temperature_jump = value.cast<bool>();
          else if (k == "overlap_contacts")
            o.overlap_contacts = value.cast<bool>();
          else if (k == "face_films")
            o.face_films = value.cast<bool>();
          else if (k == "film_core_links")
            o.film_core_links = value.cast<bool>();
          else if (k == "smg")
            o.smg = value.cast<bool>();
          else if (k == "tolerance")
            o.tolerance = value.cast<double>();
          else if (k == "max_memory_GB")
            o.max_memory_GB = value.cast<double>();
          else
            throw Error(
                "resolve: " + k,
                "unknown option (cells_per_diameter, levels, refinement, samples, neck_min_cells, link_below_cells, "
                "grading, "
                "omit_necks, temperature_jump, overlap_contacts, face_films, film_core_links, smg, tolerance, "
                "max_memory_GB)");
        }
        resolve::ResolveResult r;
        {
          py::gil_scoped_release release;
          r = resolve::resolve_scene(scene, library(), o);
        }
        return resolve_to_json(scene, r, o).dump();
      },
      py::arg("scene"), py::arg("options"));

  // Settles a DEM scene. `progress(dict)` is called every check interval with the GIL held; Ctrl-C (or an
  // exception in progress) stops the settling there.
  m.def(
      "pack",
      [](const Scene& scene, const py::object& progress) {
        validate_scene(scene);
        if (scene.packing.source != PackingSource::dem)
          throw Error(scene.source + ": [packing] source", "pack needs source = \"dem\"");
        const dem::SettleProgressFn fn = interruptible(progress);
        dem::GeneratedBed bed;
        {
          py::gil_scoped_release release;
          bed = settle_scene_bed(scene, with_scene_materials(library(), scene), fn);
        }
        GivenPacking g;
        g.packing = std::move(bed.packing);
        g.materials_given = true;
        g.contacts = std::move(bed.contacts);
        return g;
      },
      py::arg("scene"), py::arg("progress") = py::none());
}
