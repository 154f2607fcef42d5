// The resolved solve of a periodic cell (see periodic.hpp): images and necks across the cell's faces, and
// the level solve with the jump of the mean gradient on the faces that wrap along its axis.
#include "resolve/periodic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <map>

#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet::resolve {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

using Shift = std::array<int, 3>;

}  // namespace

Geometry periodize(const Geometry& cell, const Vec3& L) {
  Geometry g = cell;
  g.spheres.clear();
  g.necks.clear();
  g.fixed_by = FixedBy::periodic;
  g.domain.lo = {0.0, 0.0, 0.0};
  g.domain.hi = L;
  g.cylinder_radius_m = 0.0;
  const double margin = 0.5 * cell.mean_diameter_m;
  PeriodicBox box;  // the cell's, for the minimum image
  box.periodic = {true, true, true};
  box.length_m = L;
  std::map<std::pair<int, int>, int> copies;  // (sphere of `cell`, shift code) -> index in g.spheres
  std::vector<std::vector<std::pair<Shift, int>>> of_sphere(cell.spheres.size());
  auto code = [](const Shift& s) { return (s[0] + 1) + 3 * (s[1] + 1) + 9 * (s[2] + 1); };
  auto add_copy = [&](int s, const Shift& shift) {
    const auto key = std::pair{s, code(shift)};
    if (const auto it = copies.find(key); it != copies.end()) return it->second;
    SolidSphere copy = cell.spheres[static_cast<std::size_t>(s)];
    for (int d = 0; d < 3; ++d) copy.centre_m[d] += shift[d] * L[d];
    copy.fixed = 0;
    if (shift != Shift{0, 0, 0}) copy.particle = -1;  // an image: its cells are not the particle's
    const int index = static_cast<int>(g.spheres.size());
    g.spheres.push_back(copy);
    copies[key] = index;
    of_sphere[static_cast<std::size_t>(s)].emplace_back(shift, index);
    return index;
  };
  auto reaches = [&](const Vec3& c, double r) {
    for (int d = 0; d < 3; ++d)
      if (c[d] + r < -margin || c[d] - r > L[d] + margin) return false;
    return true;
  };
  for (std::size_t s = 0; s < cell.spheres.size(); ++s) {
    const SolidSphere& sp = cell.spheres[s];
    for (int sz = -1; sz <= 1; ++sz)
      for (int sy = -1; sy <= 1; ++sy)
        for (int sx = -1; sx <= 1; ++sx) {
          const Shift shift{sx, sy, sz};
          Vec3 c = sp.centre_m;
          for (int d = 0; d < 3; ++d) c[d] += shift[d] * L[d];
          if (shift == Shift{0, 0, 0} || reaches(c, sp.radius_m)) add_copy(static_cast<int>(s), shift);
        }
  }
  // Each neck from every copy of its first sphere to the copy of the second the minimum image puts beside it.
  for (const SolidNeck& nk : cell.necks) {
    const Vec3& ci = cell.spheres[static_cast<std::size_t>(nk.sphere_i)].centre_m;
    const Vec3& cj = cell.spheres[static_cast<std::size_t>(nk.sphere_j)].centre_m;
    const Vec3 between = box.displacement(ci, cj);
    const auto i_copies = of_sphere[static_cast<std::size_t>(nk.sphere_i)];  // a copy: add_copy may append
    for (const auto& [shift_i, index_i] : i_copies) {
      Shift shift_j{};
      Vec3 mid{};
      bool near = true;
      for (int d = 0; d < 3; ++d) {
        const double xj = ci[d] + shift_i[d] * L[d] + between[d];
        shift_j[d] = static_cast<int>(std::nearbyint((xj - cj[d]) / L[d]));
        mid[d] = ci[d] + shift_i[d] * L[d] + 0.5 * between[d];
        near = near && std::abs(shift_j[d]) <= 1;
      }
      if (!near || !reaches(mid, 0.0)) continue;
      g.necks.push_back({index_i, add_copy(nk.sphere_j, shift_j), nk.radius_m});
    }
  }
  return g;
}

std::vector<SolidNeck> touching_necks(const std::vector<SolidSphere>& spheres, double length_m, double nearest_m,
                                      double neck_radius_m) {
  PeriodicBox box;
  box.periodic = {true, true, true};
  box.length_m = {length_m, length_m, length_m};
  std::vector<SolidNeck> out;
  for (std::size_t s = 0; s < spheres.size(); ++s)
    for (std::size_t t = s + 1; t < spheres.size(); ++t) {
      const Vec3 d = box.displacement(spheres[s].centre_m, spheres[t].centre_m);
      if (std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) <= nearest_m * (1.0 + 1e-9))
        out.push_back({static_cast<int>(s), static_cast<int>(t), neck_radius_m});
    }
  return out;
}

LevelResult solve_periodic_level(const Geometry& g, const Grid& grid, double delta_T, double k_per_heat_flow,
                                 const ResolveOptions& options, LevelField* field) {
  if (g.fixed_by != FixedBy::periodic) throw InternalError("resolve", "solve_periodic_level needs a periodic cell");
  LevelResult level;
  const auto t0 = Clock::now();
  LevelCells cells = discretize_level(g, grid, options, level);
  Discretization& disc = cells.disc;
  const std::size_t n = cells.size();
  const auto& stride = cells.stride;
  std::vector<double>* faces[3] = {&disc.west, &disc.south, &disc.down};
  const int axis = g.axis;
  const LinkEnds link_ends(cells.links);
  auto coords = [&](std::size_t c) { return cells.coords(c); };
  // The cell below c along d (the last one, one period lower, from the first layer).
  auto below = [&](std::size_t c, const std::array<int, 3>& ijk, int d) {
    return ijk[d] > 0 ? c - stride[d] : c + stride[d] * static_cast<std::size_t>(grid.cells[d] - 1);
  };
  auto above = [&](std::size_t c, const std::array<int, 3>& ijk, int d) {
    return ijk[d] < grid.cells[d] - 1 ? c + stride[d] : c - stride[d] * static_cast<std::size_t>(grid.cells[d] - 1);
  };
  // Calls f(neighbour, conductance) for each of c's conducting faces.
  auto for_faces = [&](std::size_t c, const std::array<int, 3>& ijk, auto&& f) {
    for (int d = 0; d < 3; ++d) {
      if ((*faces[d])[c] > 0.0) f(below(c, ijk, d), (*faces[d])[c]);
      const std::size_t up = above(c, ijk, d);
      if ((*faces[d])[up] > 0.0) f(up, (*faces[d])[up]);
    }
  };

  // 1. The cells a conducting path joins to the pinned cell (the one whose faces conduct best): the unknowns.
  std::size_t pinned = 0;
  double best = -1.0;
  for (std::size_t c = 0; c < n; ++c) {
    double sum = 0.0;
    for_faces(c, coords(c), [&](std::size_t, double G) { sum += G; });
    if (sum > best) best = sum, pinned = c;
  }
  if (!(best > 0.0)) throw Error("resolve", "nothing in the periodic cell conducts (spheres apart in vacuum?)");
  std::vector<std::uint8_t> unknown(n, 0), seen(n, 0);
  {
    std::deque<std::size_t> queue{pinned};
    seen[pinned] = 1;
    while (!queue.empty()) {
      const std::size_t c = queue.front();
      queue.pop_front();
      if (c != pinned) unknown[c] = 1;
      auto visit = [&](std::size_t b, double) {
        if (!seen[b]) seen[b] = 1, queue.push_back(b);
      };
      for_faces(c, coords(c), visit);
      link_ends.for_links(c, visit);
    }
    for (std::size_t c = 0; c < n; ++c)
      if (!seen[c]) ++level.unconnected_cells;
  }

  // 2. u = T - T_pinned: each face wrapping along the axis sees its lower cell's image at T + delta_T.
  StructGridSystem sys;
  sys.cells = grid.cells;
  sys.periodic = {true, true, true};
  sys.diagonal.assign(n, 1.0);
  sys.rhs.assign(n, 0.0);
  sys.guess.assign(n, 0.0);
  sys.relative_tolerance = options.tolerance;
  sys.max_iterations = options.max_iterations;
  sys.smg = options.smg;
  const double L = g.domain.hi[axis] - g.domain.lo[axis];
  const double x_pinned = grid.mid(axis, coords(pinned)[axis]);
  for (std::size_t c = 0; c < n; ++c) {
    if (!unknown[c]) continue;
    const auto ijk = coords(c);
    double diag = 0.0;
    for_faces(c, ijk, [&](std::size_t, double G) { diag += G; });
    link_ends.for_links(c, [&](std::size_t, double G) { diag += G; });
    sys.diagonal[c] = diag;
    sys.guess[c] = -delta_T * (grid.mid(axis, ijk[axis]) - x_pinned) / L;
  }
  // The jump's sources, on both cells of every wrapping face along the axis (the first layer's west).
  std::vector<std::pair<std::size_t, std::size_t>> wrap_faces;  // (first-layer cell, its image's last-layer cell)
  for (std::size_t c = 0; c < n; ++c) {
    const auto ijk = coords(c);
    if (ijk[axis] != 0 || !((*faces[axis])[c] > 0.0)) continue;
    const std::size_t b = below(c, ijk, axis);
    const double G = (*faces[axis])[c];
    wrap_faces.emplace_back(c, b);
    if (unknown[c]) sys.rhs[c] += G * delta_T;
    if (unknown[b]) sys.rhs[b] -= G * delta_T;
  }
  // Each link: T = u - (periods along the axis) delta_T at its ends, so its flow G (T_i - T_j) puts
  // G (m_i - m_j) delta_T on row i's right-hand side and takes it from row j's.
  for (const NeckLink& l : cells.links) {
    const double jump = l.conductance_W_per_K * (l.periods_i - l.periods_j) * delta_T;
    if (unknown[l.cell_i]) sys.rhs[l.cell_i] += jump;
    if (unknown[l.cell_j]) sys.rhs[l.cell_j] -= jump;
  }
  add_links(cells, unknown, sys);
  // The faces of the middle plane along the axis, for the balance.
  const int middle = grid.cells[axis] / 2;
  std::vector<std::size_t> middle_faces;
  for (std::size_t c = 0; c < n; ++c)
    if (coords(c)[axis] == middle && (*faces[axis])[c] > 0.0) middle_faces.push_back(c);
  const std::vector<double> axis_faces = *faces[axis];  // kept for the heat flows
  // Couplings between two unknowns only (the pinned cell holds u = 0).
  for (int d = 0; d < 3; ++d) {
    std::vector<double>& f = *faces[d];
    for (std::size_t c = 0; c < n; ++c)
      if (f[c] > 0.0 && !(unknown[c] && unknown[below(c, coords(c), d)])) f[c] = 0.0;
  }
  sys.west = std::move(disc.west);
  sys.south = std::move(disc.south);
  sys.down = std::move(disc.down);
  level.discretize_s = seconds_since(t0);

  // 3. CG until the flows through the cell's face and its middle plane agree.
  auto flows = [&](const std::vector<double>& u, double& face, double& mid) {
    auto at = [&](std::size_t c) { return unknown[c] ? u[c] : 0.0; };
    face = mid = 0.0;
    for (const auto& [c, b] : wrap_faces)
      if (seen[c] && seen[b]) face += axis_faces[c] * (at(b) + delta_T - at(c));
    for (const std::size_t c : middle_faces) {
      const std::size_t b = c - stride[axis];
      if (seen[c] && seen[b]) mid += axis_faces[c] * (at(b) - at(c));
    }
    // A link's flow along +axis through the planes it crosses (the cell's face at lo, the middle plane).
    for (const NeckLink& l : cells.links) {
      if (!seen[l.cell_i] || !seen[l.cell_j]) continue;
      const double flow =
          l.conductance_W_per_K * (at(l.cell_i) - l.periods_i * delta_T - at(l.cell_j) + l.periods_j * delta_T);
      auto crossings = [&](double plane) {
        return std::floor((l.axis_j_m - plane) / L) - std::floor((l.axis_i_m - plane) / L);
      };
      face += flow * crossings(g.domain.lo[axis]);
      mid += flow * crossings(grid.nodes_m[axis][static_cast<std::size_t>(middle)]);
    }
  };
  sys.accept = [&](const std::vector<double>& u) {
    double face = 0.0, mid = 0.0;
    flows(u, face, mid);
    return face == 0.0 || std::abs(face - mid) <= options.balance_tolerance * std::abs(face);
  };
  StructGridSolution sol = solve_level_system(sys, level);
  std::vector<double>& u = sol.x;
  double q_face = 0.0, q_mid = 0.0;
  flows(u, q_face, q_mid);
  if (!(q_face > 0.0) || !std::isfinite(q_face) || !std::isfinite(q_mid))
    throw Error("resolve", "at " + detail::format_number(grid.cells[0], "%g") +
                               " cells a side no heat crosses the periodic cell (" +
                               detail::format_number(q_face, "%.3g") + " W): nothing conducts across it");
  level.heat_flow_W = q_face;
  level.heat_flow_cold_W = -q_mid;
  level.energy_balance = std::abs(q_face - q_mid) / std::abs(q_face);
  level.k_eff_W_per_mK = 0.5 * (q_face + q_mid) * k_per_heat_flow;
  if (field) {
    for (std::size_t c = 0; c < n; ++c)
      u[c] = c == pinned ? 0.0 : unknown[c] ? u[c] : std::numeric_limits<double>::quiet_NaN();
    field->rise_K = std::move(u);
    field->sphere_at = std::move(disc.sphere_at);
  }
  return level;
}

}  // namespace tpdnet::resolve
