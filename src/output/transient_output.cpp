// CSV and VTK output of transient runs.
#include "tpdnet/output/transient_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/atomic_file.hpp"
#include "base/format.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/output/vtk_output.hpp"

namespace tpdnet {

namespace {

std::string num(double x) { return detail::format_number(x); }

// Layer (slab: along the axis from the lowest centre) or shell (coaxial: radial) index of each node,
// one mean diameter wide.
std::vector<int> layer_of(const Scene& scene, const RunResult& r, int& count) {
  const auto& ps = r.packing->particles;
  double d = 0.0, lo = INFINITY;
  Vec3 axis_point{};
  // The coaxial axis passes through the centre of the bed's bounding box (as in assign_boundary).
  if (scene.boundary.kind == BoundaryKind::coaxial) axis_point = sphere_bounding_box(*r.packing).centre();
  auto coordinate = [&](const Particle& p) {
    return scene.boundary.kind == BoundaryKind::slab ? p.position_m[scene.boundary.axis]
                                                     : radial_distance_m(p.position_m, axis_point, scene.boundary.axis);
  };
  for (int pi : r.network.particle) {
    d += 2.0 * ps[static_cast<std::size_t>(pi)].radius_m;
    lo = std::min(lo, coordinate(ps[static_cast<std::size_t>(pi)]));
  }
  d /= static_cast<double>(r.network.node_count());
  // Layers of a lattice are its distinct centre planes (gaps over a quarter diameter separate them); a
  // disordered bed, which has many more distinct positions, is binned one mean diameter wide.
  std::vector<double> x(r.network.node_count());
  for (std::size_t v = 0; v < x.size(); ++v) x[v] = coordinate(ps[static_cast<std::size_t>(r.network.particle[v])]);
  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> starts{sorted.front()};
  for (std::size_t k = 1; k < sorted.size(); ++k)
    if (sorted[k] - sorted[k - 1] > 0.25 * d) starts.push_back(sorted[k]);
  const bool lattice = static_cast<double>(starts.size()) <= 2.0 * (sorted.back() - sorted.front()) / d + 2.0;
  std::vector<int> layer(x.size());
  count = 0;
  for (std::size_t v = 0; v < layer.size(); ++v) {
    layer[v] =
        lattice
            ? static_cast<int>(std::upper_bound(starts.begin(), starts.end(), x[v] + 1e-12 * d) - starts.begin()) - 1
            : static_cast<int>(std::floor((x[v] - lo) / d));
    count = std::max(count, layer[v] + 1);
  }
  return layer;
}

}  // namespace

void write_transient_outputs(const Scene& scene, const RunResult& r, const std::filesystem::path& dir) {
  if (!r.transient) throw Error(dir.string(), "--out needs mode = \"transient\" or \"explicit\"");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir.string(), "cannot create the output folder: " + ec.message());
  const TransientResult& s = r.transient->series;

  write_file_atomically(dir / "heat_flow.csv", [&](std::ostream& os) {
    os << "t_s,hot_W,cold_W\n";
    for (const auto& h : s.history) os << num(h.t_s) << ',' << num(h.hot_W) << ',' << num(h.cold_W) << '\n';
  });

  if (!scene.solve.probes.empty())
    write_file_atomically(dir / "probes.csv", [&](std::ostream& os) {
      os << "t_s";
      for (int p : scene.solve.probes) os << ",particle_" << p << "_K";
      os << '\n';
      for (std::size_t k = 0; k < s.history.size(); ++k) {
        os << num(s.history[k].t_s);
        for (double th : s.probe_rise_K[k]) os << ',' << num(r.network.cold_K + th);
        os << '\n';
      }
    });

  int layers = 0;
  const std::vector<int> layer = layer_of(scene, r, layers);
  write_file_atomically(dir / "layers.csv", [&](std::ostream& os) {
    os << "t_s";
    for (int k = 0; k < layers; ++k)
      os << ',' << (scene.boundary.kind == BoundaryKind::slab ? "layer_" : "shell_") << k << "_K";
    os << '\n';
    for (std::size_t k = 0; k < s.snapshots.size(); ++k) {
      std::vector<double> sum(static_cast<std::size_t>(layers), 0.0), count(static_cast<std::size_t>(layers), 0.0);
      for (std::size_t v = 0; v < layer.size(); ++v) {
        sum[static_cast<std::size_t>(layer[v])] += s.snapshots[k][v];
        count[static_cast<std::size_t>(layer[v])] += 1.0;
      }
      os << num(s.snapshot_times_s[k]);
      for (int l = 0; l < layers; ++l) {
        os << ',';
        if (count[static_cast<std::size_t>(l)] > 0)
          os << num(r.network.cold_K + sum[static_cast<std::size_t>(l)] / count[static_cast<std::size_t>(l)]);
      }
      os << '\n';
    }
  });

  for (std::size_t k = 0; k < s.snapshots.size(); ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "temperature_%04zu.vtu", k);
    write_vtu(r, s.snapshots[k], dir / name);
  }
  write_file_atomically(dir / "temperature.pvd", [&](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
    for (std::size_t k = 0; k < s.snapshots.size(); ++k) {
      char name[64];
      std::snprintf(name, sizeof name, "temperature_%04zu.vtu", k);
      os << "    <DataSet timestep=\"" << num(s.snapshot_times_s[k]) << "\" file=\"" << name << "\"/>\n";
    }
    os << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace tpdnet
