// The k_eff tensor of a periodic cell (see keff_tensor.hpp): the scene's own run, and the same network with its
// period crossings along the other two axes, solved by one more factorization; the flows across every face of
// the period for each.
#include "tpdnet/run/keff_tensor.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {

// How many periods along `axis` the image of j that edge e meets lies from j itself.
int period_shift(const Packing& packing, const Network& network, const NetworkEdge& e, std::size_t axis) {
  const Vec3& xi =
      packing.particles[static_cast<std::size_t>(network.particle[static_cast<std::size_t>(e.i)])].position_m;
  const Vec3& xj =
      packing.particles[static_cast<std::size_t>(network.particle[static_cast<std::size_t>(e.j)])].position_m;
  return static_cast<int>(
      std::lround((packing.box.displacement(xi, xj)[axis] - (xj[axis] - xi[axis])) / packing.box.length_m[axis]));
}

std::array<double, 3> heat_flows_W(const Packing& packing, const Network& network, const std::vector<double>& rise) {
  std::array<double, 3> q{0.0, 0.0, 0.0};
  for (const NetworkEdge& e : network.edges) {
    // The drop from i to the image of j it meets, with the jump along the run's own axis (edge.crossing).
    const double drop =
        rise[static_cast<std::size_t>(e.i)] - rise[static_cast<std::size_t>(e.j)] + e.crossing * network.period_jump_K;
    for (std::size_t b = 0; b < 3; ++b)
      if (packing.box.periodic[b]) q[b] += period_shift(packing, network, e, b) * e.H.total_W_per_K() * drop;
  }
  return q;
}

}  // namespace

std::array<double, 3> periodic_heat_flows_W(const RunResult& run) {
  return heat_flows_W(*run.packing, run.network, run.steady.rise_K);
}

KeffTensor periodic_keff_tensor(const Scene& scene, const MaterialLibrary& materials, const RunResult& along_axis) {
  if (scene.boundary.kind != BoundaryKind::periodic)
    throw Error("--tensor", "the k_eff tensor is a periodic cell's ([boundary] kind = \"periodic\")");
  auto failed = [](const std::string& what, int a, const std::string& why) {
    return SolverFailure("--tensor", "the " + what + " with the gradient along " + "xyz"[a] + " failed: " + why);
  };
  if (!along_axis.ok()) throw failed("run", scene.boundary.axis, along_axis.failure());
  KeffTensor out;
  const Packing& packing = *along_axis.packing;
  auto store = [&](int a, const std::array<double, 3>& q) {
    const auto& L = packing.box.length_m;
    const double dT = scene.boundary.hot_K - scene.boundary.cold_K;
    for (std::size_t b = 0; b < 3; ++b) {
      const double area = L[(b + 1) % 3] * L[(b + 2) % 3];
      out.k_W_per_mK[b][static_cast<std::size_t>(a)] = q[b] * L[static_cast<std::size_t>(a)] / (area * dT);
    }
  };
  store(scene.boundary.axis, periodic_heat_flows_W(along_axis));
  if (!along_axis.network.is_part()) {
    // The conductances and so the matrix do not depend on the axis; only the period crossings, and with them
    // the right-hand side, do. One problem (one more factorization) solves the other two axes.
    std::unique_ptr<SteadyProblem> problem;
    for (int a = 0; a < 3; ++a) {
      if (a == scene.boundary.axis) continue;
      Network network = along_axis.network;
      for (NetworkEdge& e : network.edges) e.crossing = period_shift(packing, network, e, static_cast<std::size_t>(a));
      if (!problem) problem = make_steady_problem(scene, network, along_axis.steady.solver, along_axis.keff.dimension);
      const SteadySolution solution = problem->solve(network);
      if (!solution.ok()) throw failed("solve", a, solution.message);
      store(a, heat_flows_W(packing, network, solution.rise_K));
    }
  } else {
    // A rank's part of the network (mpirun): each axis is its own run. A DEM cell is settled once: the other two
    // runs take the first one's packing and contact forces.
    std::optional<std::vector<ContactForce>> forces;
    if (scene.packing.source == PackingSource::dem && along_axis.contacts) {
      forces.emplace();
      for (const Contact& c : *along_axis.contacts) forces->push_back({c.i, c.j, c.force_N});
    }
    for (int a = 0; a < 3; ++a) {
      if (a == scene.boundary.axis) continue;
      Scene s = scene;
      s.boundary.axis = a;
      const RunResult run = forces ? SceneRunner(s, materials, packing, forces).run(s) : run_scene(s, materials);
      if (!run.ok()) throw failed("run", a, run.failure());
      store(a, periodic_heat_flows_W(run));
    }
  }
  Eigen::Matrix3d k;
  double largest = 0.0;
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a) {
      k(b, a) = out.k_W_per_mK[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)];
      largest = std::max(largest, std::abs(k(b, a)));
    }
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a) out.asymmetry = std::max(out.asymmetry, std::abs(k(b, a) - k(a, b)) / largest);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(0.5 * (k + k.transpose()));
  for (int i = 0; i < 3; ++i) out.eigenvalues_W_per_mK[static_cast<std::size_t>(i)] = eigen.eigenvalues()(i);
  out.anisotropy = out.eigenvalues_W_per_mK[0] > 0.0 ? out.eigenvalues_W_per_mK[2] / out.eigenvalues_W_per_mK[0]
                                                     : std::numeric_limits<double>::infinity();
  return out;
}

}  // namespace tpdnet
