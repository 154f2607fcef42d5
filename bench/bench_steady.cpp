// Steady k_eff cost by stage on 3-D simple cubic lattices of about 1e4 and 1e5 particles:
// neighbour search, network assembly (conductances, pruning, pattern, symbolic analysis), numeric
// factorization + solve (what a sweep point costs), and the whole run.
//   ./build/bench/bench_steady [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <filesystem>

#include "tpdnet/network/bed_network.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/run/sweep.hpp"

namespace {

using namespace tpdnet;

Scene lattice_scene(int n) {
  Scene s;
  s.name = "bench-sc";
  s.packing.lattice = LatticeKind::sc;
  s.packing.cells = {n, n, n};
  s.packing.radius_m = 3e-3;
  s.packing.contact_force_N = 3.0;
  s.material = "ss304";
  s.boundary.axis = 2;
  return s;
}

struct Prepared {
  Scene scene;
  MaterialLibrary materials = MaterialLibrary::builtin();
  Packing packing;
  std::vector<const Solid*> solids;
  std::vector<Contact> contacts;
  explicit Prepared(int n) : scene(lattice_scene(n)) {
    packing = make_scene_packing(scene, materials);
    solids = {&materials.solid("ss304")};
    ForceSource f;
    f.uniform_force_N = scene.packing.contact_force_N;
    contacts = make_contacts(packing, solids, f, scene.packing.contact_tolerance);
  }
  Network network() const {
    const auto model = make_conduction_model("vargas2002");
    ConductanceOptions options;
    options.model = model.get();
    const auto h = compute_conductances(packing, solids, contacts, options);
    return build_network(packing, solids, contacts, h, assign_boundary(packing, scene.boundary), 310.0, 300.0);
  }
};

// n = 22 -> 10 648 particles, n = 46 -> 97 336.
void Contacts(benchmark::State& state) {
  const Prepared p(static_cast<int>(state.range(0)));
  ForceSource f;
  f.uniform_force_N = 3.0;
  for (auto _ : state) benchmark::DoNotOptimize(make_contacts(p.packing, p.solids, f, 1e-6));
  state.counters["particles"] = static_cast<double>(p.packing.size());
}

void Assemble(benchmark::State& state) {
  const Prepared p(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const Network net = p.network();
    SteadyProblem problem(net, "cholmod");
    benchmark::DoNotOptimize(problem.free_count());
  }
  state.counters["particles"] = static_cast<double>(p.packing.size());
}

void FactorizeSolve(benchmark::State& state) {
  const Prepared p(static_cast<int>(state.range(0)));
  const Network net = p.network();
  SteadyProblem problem(net, "cholmod");
  double residual = 0.0;
  for (auto _ : state) {
    const SteadySolution s = problem.solve(net);
    residual = s.relative_residual;
    benchmark::DoNotOptimize(s.rise_K.data());
  }
  state.counters["particles"] = static_cast<double>(p.packing.size());
  state.counters["residual"] = residual;
}

// One steady solve by DIC-preconditioned CG (factorize + solve), the 3-D single-run back end.
void PcgIcSolve(benchmark::State& state) {
  const Prepared p(static_cast<int>(state.range(0)));
  const Network net = p.network();
  SteadyProblem problem(net, "pcg-ic", {}, {}, FreeOrdering::rcm);
  int iterations = 0;
  for (auto _ : state) {
    const SteadySolution s = problem.solve(net);
    iterations = s.cg_iterations;
    benchmark::DoNotOptimize(s.rise_K.data());
  }
  state.counters["iterations"] = iterations;
}

void EndToEnd(benchmark::State& state) {
  const Scene scene = lattice_scene(static_cast<int>(state.range(0)));
  const MaterialLibrary materials = MaterialLibrary::builtin();
  double k = 0.0;
  for (auto _ : state) k = run_scene(scene, materials).keff.k_eff_W_per_mK;
  state.counters["k_eff_W_per_mK"] = k;
}

// A 25-point air-pressure sweep (1 Pa .. 1 atm) against one independent run of the same scene; the issue
// asks that the sweep cost well under 25 runs (the ratio is SweepAir25 / SingleRunAir).
Scene air_scene(int n) {
  Scene s = lattice_scene(n);
  s.fluid.gas = "air";
  s.fluid.pressure_Pa = 101325.0;
  return s;
}

void SingleRunAir(benchmark::State& state) {
  const Scene scene = air_scene(static_cast<int>(state.range(0)));
  const MaterialLibrary materials = MaterialLibrary::builtin();
  for (auto _ : state) benchmark::DoNotOptimize(run_scene(scene, materials).keff.k_eff_W_per_mK);
}

void SweepAir25(benchmark::State& state) {
  const Scene scene = air_scene(static_cast<int>(state.range(0)));
  const MaterialLibrary materials = MaterialLibrary::builtin();
  const SweepSpec spec{"fluid.pressure_Pa", SweepSpacing::log, parse_sweep_range("1:101325:25", SweepSpacing::log)};
  int analyses = 0;
  for (auto _ : state) analyses = run_sweep(scene, materials, spec).analyses;
  state.counters["analyses"] = analyses;
}

// The same on the shipped DEM bed (1e4 spheres, steel, air) with the 3-D default model, radical_face: a
// sweep keeps each face's quadrature points (conduction::face_tube_nodes), a single run does not (issue
// 38's target: SweepShippedBed25 <= 3x SingleRunShippedBed).
Scene shipped_bed_scene() {
  Scene s = load_scene(std::filesystem::path(TPDNET_SOURCE_DIR) / "data/scenes/coaxial3d_ss304_10kg_air.toml");
  s.models.conduction = "auto";
  return s;
}

void SingleRunShippedBed(benchmark::State& state) {
  const Scene scene = shipped_bed_scene();
  const MaterialLibrary materials = MaterialLibrary::builtin();
  for (auto _ : state) benchmark::DoNotOptimize(run_scene(scene, materials).keff.k_eff_W_per_mK);
}

void SweepShippedBed25(benchmark::State& state) {
  const Scene scene = shipped_bed_scene();
  const MaterialLibrary materials = MaterialLibrary::builtin();
  const SweepSpec spec{"fluid.pressure_Pa", SweepSpacing::log, parse_sweep_range("1:101325:25", SweepSpacing::log)};
  for (auto _ : state) benchmark::DoNotOptimize(run_sweep(scene, materials, spec).rows.size());
}

BENCHMARK(SingleRunAir)->Arg(22)->Unit(benchmark::kMillisecond);
BENCHMARK(SingleRunShippedBed)->Unit(benchmark::kMillisecond);
BENCHMARK(SweepShippedBed25)->Unit(benchmark::kMillisecond);
BENCHMARK(SweepAir25)->Arg(22)->Unit(benchmark::kMillisecond);
BENCHMARK(Contacts)->Arg(22)->Arg(46)->Unit(benchmark::kMillisecond);
BENCHMARK(Assemble)->Arg(22)->Arg(46)->Unit(benchmark::kMillisecond);
BENCHMARK(FactorizeSolve)->Arg(22)->Arg(46)->Unit(benchmark::kMillisecond);
BENCHMARK(PcgIcSolve)->Arg(22)->Arg(46)->Unit(benchmark::kMillisecond);
BENCHMARK(EndToEnd)->Arg(22)->Arg(46)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
