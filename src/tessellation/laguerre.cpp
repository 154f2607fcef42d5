// The radical tessellation through voro++'s container_poly (see laguerre.hpp): every cell computed with
// its neighbours, face areas, normals and vertices, in parallel over cells; each particle pair's face kept once
// (from the lower index), wall faces per particle.
#include "tpdnet/tessellation/laguerre.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>
#include <voro++/voro++.hh>

#include "tpdnet/base/error.hpp"

namespace tpdnet::tessellation {

LaguerreTessellation laguerre_tessellation(const Packing& packing, const Region& region) {
  const Box& b = region.box;
  for (int d = 0; d < 3; ++d)
    if (!(b.hi[d] > b.lo[d])) throw Error("tessellation", "the region has no extent along axis " + std::to_string(d));
  const std::size_t n = packing.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = packing.particles[i].position_m;
    for (int d = 0; d < 3; ++d)
      if (!region.periodic[static_cast<std::size_t>(d)] && (x[d] < b.lo[d] || x[d] > b.hi[d]))
        throw Error("tessellation", "particle " + std::to_string(i) + " lies outside the region");
  }
  // About 5 particles a block, the blocks shaped like the box.
  const double volume = b.volume();
  const double per_block = std::cbrt(volume * 5.0 / static_cast<double>(std::max<std::size_t>(n, 1)));
  std::array<int, 3> blocks{};
  for (int d = 0; d < 3; ++d) blocks[d] = std::max(1, static_cast<int>(std::lround((b.hi[d] - b.lo[d]) / per_block)));
  std::optional<voro::wall_cylinder> cylinder;
  if (region.cylinder_radius_m > 0.0) {
    double axis_dir[3] = {0.0, 0.0, 0.0};
    axis_dir[region.axis] = 1.0;
    cylinder.emplace(region.axis_point_m[0], region.axis_point_m[1], region.axis_point_m[2], axis_dir[0], axis_dir[1],
                     axis_dir[2], region.cylinder_radius_m, -7);
  }
  // voro++'s container computes its cells through one scratch object, so each thread fills a container of its
  // own (a few milliseconds) and computes its share of the cells; they are gathered in the serial loop's order,
  // so that the faces come out as from one thread, bit for bit.
  auto make_container = [&] {
    auto con = std::make_unique<voro::container_poly>(b.lo[0], b.hi[0], b.lo[1], b.hi[1], b.lo[2], b.hi[2], blocks[0],
                                                      blocks[1], blocks[2], region.periodic[0], region.periodic[1],
                                                      region.periodic[2], 8);
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 x = packing.particles[i].position_m;
      for (int d = 0; d < 3; ++d)  // periodic axes: into the cell
        if (region.periodic[static_cast<std::size_t>(d)]) {
          const double L = b.hi[d] - b.lo[d];
          x[d] = b.lo[d] + std::fmod(std::fmod(x[d] - b.lo[d], L) + L, L);
        }
      con->put(static_cast<int>(i), x[0], x[1], x[2], packing.particles[i].radius_m);
    }
    if (cylinder) con->add_wall(*cylinder);
    return con;
  };
  const int threads = std::max(1, std::min(omp_get_max_threads(), static_cast<int>(n / 512) + 1));
  std::vector<std::unique_ptr<voro::container_poly>> containers(static_cast<std::size_t>(threads));
  containers[0] = make_container();
  std::vector<std::pair<int, int>> order;  // (block, index in the block) in the serial loop's order
  order.reserve(n);
  voro::c_loop_all loop(*containers[0]);
  if (loop.start()) do
      order.emplace_back(loop.ijk, loop.q);
    while (loop.inc());

  PeriodicBox box;
  for (int d = 0; d < 3; ++d) {
    box.periodic[static_cast<std::size_t>(d)] = region.periodic[static_cast<std::size_t>(d)];
    box.lo_m[static_cast<std::size_t>(d)] = b.lo[d];
    box.length_m[static_cast<std::size_t>(d)] = b.hi[d] - b.lo[d];
  }
  struct Cell {
    bool computed = false;
    double volume_m3 = 0.0;
    std::vector<LaguerreFace> faces;
    int own_image = -1;  // a particle that neighbours its own periodic image
  };
  std::vector<Cell> cells(order.size());
  const auto cell_count = static_cast<std::ptrdiff_t>(order.size());
#pragma omp parallel num_threads(threads)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    if (t > 0) containers[t] = make_container();
    voro::container_poly& con = *containers[t];
    voro::voronoicell_neighbor cell;
    std::vector<int> neighbours, face_vertices;
    std::vector<double> areas, normals, vertices;
#pragma omp for schedule(dynamic, 64)
    for (std::ptrdiff_t m = 0; m < cell_count; ++m) {
      const auto [ijk, q] = order[static_cast<std::size_t>(m)];
      Cell& out_cell = cells[static_cast<std::size_t>(m)];
      if (!con.compute_cell(cell, ijk, q)) continue;
      out_cell.computed = true;
      const int i = con.id[ijk][q];
      const double* centre = con.p[ijk] + 4 * q;
      const double x = centre[0], y = centre[1], z = centre[2];
      out_cell.volume_m3 = cell.volume();
      cell.neighbors(neighbours);
      cell.face_areas(areas);
      cell.normals(normals);
      cell.face_vertices(face_vertices);
      cell.vertices(x, y, z, vertices);
      const Particle& pi = packing.particles[static_cast<std::size_t>(i)];
      std::size_t fv = 0;
      for (std::size_t f = 0; f < neighbours.size(); ++f) {
        const int j = neighbours[f];
        const int count = face_vertices[fv];
        LaguerreFace face;
        face.i = i;
        face.j = j;
        face.area_m2 = areas[f];
        face.normal = {normals[3 * f], normals[3 * f + 1], normals[3 * f + 2]};
        for (int k = 0; k < count; ++k) {
          const auto v = static_cast<std::size_t>(face_vertices[fv + 1 + static_cast<std::size_t>(k)]);
          face.polygon_m.push_back({vertices[3 * v], vertices[3 * v + 1], vertices[3 * v + 2]});
        }
        fv += static_cast<std::size_t>(count) + 1;
        if (j >= 0) {
          if (j == i) {
            out_cell.own_image = i;
            break;
          }
          if (j < i) continue;  // kept from the lower index
          const Particle& pj = packing.particles[static_cast<std::size_t>(j)];
          const Vec3 dv = box.displacement(pi.position_m, pj.position_m);
          const double dist = std::sqrt(dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]);
          face.centre_distance_m = dist;
          face.distance_i_m = radical_plane_distance_m(dist, pi.radius_m, pj.radius_m);
          face.foot_m = {x + face.distance_i_m * face.normal[0], y + face.distance_i_m * face.normal[1],
                         z + face.distance_i_m * face.normal[2]};
        } else {
          // A wall: the distance from the centre to the face's plane along its normal.
          const Vec3& v0 = face.polygon_m.front();
          face.distance_i_m =
              (v0[0] - x) * face.normal[0] + (v0[1] - y) * face.normal[1] + (v0[2] - z) * face.normal[2];
          face.foot_m = {x + face.distance_i_m * face.normal[0], y + face.distance_i_m * face.normal[1],
                         z + face.distance_i_m * face.normal[2]};
        }
        out_cell.faces.push_back(std::move(face));
      }
    }
  }

  LaguerreTessellation out;
  out.volume_m3.assign(n, 0.0);
  std::size_t face_count = 0;
  for (const Cell& c : cells) face_count += c.faces.size();
  out.faces.reserve(face_count);
  for (std::size_t m = 0; m < cells.size(); ++m) {
    Cell& c = cells[m];
    if (c.own_image >= 0)
      throw Error("tessellation", "particle " + std::to_string(c.own_image) +
                                      " neighbours its own periodic image: the periodic cell is too small");
    if (!c.computed) continue;
    const auto [ijk, q] = order[m];
    out.volume_m3[static_cast<std::size_t>(containers[0]->id[ijk][q])] = c.volume_m3;
    ++out.cells;
    std::move(c.faces.begin(), c.faces.end(), std::back_inserter(out.faces));
  }
  return out;
}

}  // namespace tpdnet::tessellation
