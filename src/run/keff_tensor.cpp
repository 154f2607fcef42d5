// The k_eff tensor of a periodic cell (see keff_tensor.hpp): three runs, one per gradient axis, and the flows
// across every face of the period for each.
#include "tpdnet/run/keff_tensor.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "tpdnet/base/error.hpp"

namespace tpdnet {

std::array<double, 3> periodic_heat_flows_W(const RunResult& run) {
  const Packing& packing = *run.packing;
  const Network& network = run.network;
  const std::vector<double>& rise = run.steady.rise_K;
  std::array<double, 3> q{0.0, 0.0, 0.0};
  for (const NetworkEdge& e : network.edges) {
    const Vec3& xi =
        packing.particles[static_cast<std::size_t>(network.particle[static_cast<std::size_t>(e.i)])].position_m;
    const Vec3& xj =
        packing.particles[static_cast<std::size_t>(network.particle[static_cast<std::size_t>(e.j)])].position_m;
    const Vec3 d = packing.box.displacement(xi, xj);
    // The drop from i to the image of j it meets, with the jump along the run's own axis (edge.crossing).
    const double drop =
        rise[static_cast<std::size_t>(e.i)] - rise[static_cast<std::size_t>(e.j)] + e.crossing * network.period_jump_K;
    for (std::size_t b = 0; b < 3; ++b) {
      if (!packing.box.periodic[b]) continue;
      const auto shift = static_cast<int>(std::lround((d[b] - (xj[b] - xi[b])) / packing.box.length_m[b]));
      q[b] += shift * e.H.total_W_per_K() * drop;
    }
  }
  return q;
}

KeffTensor periodic_keff_tensor(const Scene& scene, const MaterialLibrary& materials, const RunResult& along_axis) {
  if (scene.boundary.kind != BoundaryKind::periodic)
    throw Error("--tensor", "the k_eff tensor is a periodic cell's ([boundary] kind = \"periodic\")");
  KeffTensor out;
  const double dT = scene.boundary.hot_K - scene.boundary.cold_K;
  // A DEM cell is settled once: the other two runs take the first one's packing and contact forces (a file or
  // a lattice is read or built again, at little cost).
  std::optional<std::vector<ContactForce>> forces;
  if (scene.packing.source == PackingSource::dem && along_axis.packing && along_axis.contacts) {
    forces.emplace();
    for (const Contact& c : *along_axis.contacts) forces->push_back({c.i, c.j, c.force_N});
  }
  for (int a = 0; a < 3; ++a) {
    Scene s = scene;
    s.boundary.axis = a;
    RunResult r;
    if (a != scene.boundary.axis)
      r = forces ? SceneRunner(s, materials, *along_axis.packing, forces).run(s) : run_scene(s, materials);
    const RunResult& run = a == scene.boundary.axis ? along_axis : r;
    if (!run.ok())
      throw SolverFailure("--tensor",
                          std::string("the run with the gradient along ") + "xyz"[a] + " failed: " + run.failure());
    const std::array<double, 3> q = periodic_heat_flows_W(run);
    const auto& L = run.packing->box.length_m;
    for (std::size_t b = 0; b < 3; ++b) {
      const double area = L[(b + 1) % 3] * L[(b + 2) % 3];
      out.k_W_per_mK[b][static_cast<std::size_t>(a)] = q[b] * L[static_cast<std::size_t>(a)] / (area * dT);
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
