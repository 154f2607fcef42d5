// Faces of the radical tessellation matched to the contact list, each turned into the 2-D outline about
// its foot that the face models integrate over.
#include "tpdnet/tessellation/face_pairs.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "tpdnet/base/error.hpp"
#include "tpdnet/physics/conduction_formulas.hpp"

namespace tpdnet::tessellation {

namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The polygon in the face's plane, in an orthonormal frame about its foot.
FaceShape outline(const LaguerreFace& f) {
  const Vec3& n = f.normal;
  int smallest = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(n[d]) < std::abs(n[smallest])) smallest = d;
  Vec3 axis{0.0, 0.0, 0.0};
  axis[smallest] = 1.0;
  Vec3 e1 = cross(n, axis);
  const double norm = std::sqrt(dot(e1, e1));
  for (double& c : e1) c /= norm;
  const Vec3 e2 = cross(n, e1);
  std::vector<std::array<double, 2>> v;
  v.reserve(f.polygon_m.size());
  for (const Vec3& p : f.polygon_m) {
    const Vec3 r{p[0] - f.foot_m[0], p[1] - f.foot_m[1], p[2] - f.foot_m[2]};
    v.push_back({dot(r, e1), dot(r, e2)});
  }
  return face_shape(v);
}

}  // namespace

Region bed_region(const Packing& packing) {
  Region region;
  if (packing.box.any()) {
    for (int d = 0; d < 3; ++d) {
      const auto u = static_cast<std::size_t>(d);
      region.periodic[u] = packing.box.periodic[u];
      region.box.lo[d] = packing.box.lo_m[u];
      region.box.hi[d] = packing.box.lo_m[u] + packing.box.length_m[u];
    }
    // Axes that are not periodic close at the spheres' surfaces.
    const Box spheres = sphere_bounding_box(packing);
    for (int d = 0; d < 3; ++d)
      if (!region.periodic[static_cast<std::size_t>(d)])
        region.box.lo[d] = spheres.lo[d], region.box.hi[d] = spheres.hi[d];
  } else {
    region.box = sphere_bounding_box(packing);
  }
  return region;
}

FacePairs face_pairs(const Packing& packing, const std::vector<Contact>& contacts, const Region& region) {
  const LaguerreTessellation tess = laguerre_tessellation(packing, region);
  // Each sphere's solid in the prisms over its cell's faces (walls too), for the faces' solid shares: each
  // face's outline and its two sides' prism solid in parallel, summed per sphere in face order.
  std::vector<FaceShape> shapes(tess.faces.size());
  std::vector<std::array<double, 2>> face_prism_m3(tess.faces.size(), {0.0, 0.0});
  const auto face_count = static_cast<std::ptrdiff_t>(tess.faces.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (std::ptrdiff_t n = 0; n < face_count; ++n) {
    const auto k = static_cast<std::size_t>(n);
    const LaguerreFace& f = tess.faces[k];
    shapes[k] = outline(f);
    const double Ri = packing.particles[static_cast<std::size_t>(f.i)].radius_m;
    if (f.j < 0) {
      face_prism_m3[k][0] = conduction::face_prism_solid_m3(shapes[k], Ri, 0.0, f.distance_i_m);
      continue;
    }
    const double Rj = packing.particles[static_cast<std::size_t>(f.j)].radius_m;
    face_prism_m3[k][0] = conduction::face_prism_solid_m3(shapes[k], Ri, Rj, f.centre_distance_m);
    face_prism_m3[k][1] = conduction::face_prism_solid_m3(shapes[k], Rj, Ri, f.centre_distance_m);
  }
  std::vector<double> prism_solid_m3(packing.size(), 0.0);
  for (std::size_t k = 0; k < tess.faces.size(); ++k) {
    prism_solid_m3[static_cast<std::size_t>(tess.faces[k].i)] += face_prism_m3[k][0];
    if (tess.faces[k].j >= 0) prism_solid_m3[static_cast<std::size_t>(tess.faces[k].j)] += face_prism_m3[k][1];
  }
  auto share = [&](int i) {
    const double r = packing.particles[static_cast<std::size_t>(i)].radius_m;
    const double in_prisms = prism_solid_m3[static_cast<std::size_t>(i)];
    return in_prisms > 0.0 ? std::min(1.0, 3.0 * sphere_volume_m3(r) / in_prisms) : 1.0;
  };
  for (std::size_t k = 0; k < tess.faces.size(); ++k)
    if (tess.faces[k].j >= 0) {
      shapes[k].solid_share_i = share(tess.faces[k].i);
      shapes[k].solid_share_j = share(tess.faces[k].j);
    }
  FacePairs out;
  out.faces.resize(contacts.size());
  std::vector<unsigned char> has_face(contacts.size(), 0);
  std::vector<std::pair<Contact, FaceShape>> apart;
  auto before = [](const Contact& c, std::pair<int, int> key) { return std::pair{c.i, c.j} < key; };
  for (std::size_t n = 0; n < tess.faces.size(); ++n) {
    const LaguerreFace& f = tess.faces[n];
    if (f.j < 0) {
      ++out.wall_faces;
      continue;
    }
    const std::pair<int, int> key{f.i, f.j};
    const auto it = std::lower_bound(contacts.begin(), contacts.end(), key, before);
    if (it != contacts.end() && it->i == f.i && it->j == f.j) {
      const auto k = static_cast<std::size_t>(it - contacts.begin());
      if (has_face[k])
        throw Error("tessellation", "particles " + std::to_string(f.i) + " and " + std::to_string(f.j) +
                                        " share two faces: the periodic cell is too small for the face model");
      has_face[k] = 1;
      out.faces[k] = std::move(shapes[n]);
      continue;
    }
    const Particle& pi = packing.particles[static_cast<std::size_t>(f.i)];
    const Particle& pj = packing.particles[static_cast<std::size_t>(f.j)];
    Contact c{f.i, f.j, f.centre_distance_m, pi.radius_m + pj.radius_m - f.centre_distance_m, 0.0};
    apart.emplace_back(c, std::move(shapes[n]));
  }
  std::sort(apart.begin(), apart.end(), [](const auto& a, const auto& b) {
    return std::pair{a.first.i, a.first.j} < std::pair{b.first.i, b.first.j};
  });
  for (std::size_t k = 1; k < apart.size(); ++k)
    if (apart[k].first.i == apart[k - 1].first.i && apart[k].first.j == apart[k - 1].first.j)
      throw Error("tessellation", "particles " + std::to_string(apart[k].first.i) + " and " +
                                      std::to_string(apart[k].first.j) +
                                      " share two faces: the periodic cell is too small for the face model");
  for (auto& [c, shape] : apart) {
    out.apart.push_back(c);
    out.faces.push_back(std::move(shape));
  }
  for (unsigned char h : has_face) out.contacts_without_face += h == 0;
  return out;
}

}  // namespace tpdnet::tessellation
