// Regular lattices of equal touching spheres.
#include <cmath>

#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/packing.hpp"

namespace tpdnet {

LatticeKind lattice_kind_from_string(std::string_view name) {
  if (name == "sc") return LatticeKind::sc;
  if (name == "bcc") return LatticeKind::bcc;
  if (name == "fcc") return LatticeKind::fcc;
  if (name == "hex2d") return LatticeKind::hex2d;
  throw Error("lattice \"" + std::string(name) + "\"", "unknown lattice (known: sc, bcc, fcc, hex2d)");
}

std::string to_string(LatticeKind kind) {
  switch (kind) {
    case LatticeKind::sc:
      return "sc";
    case LatticeKind::bcc:
      return "bcc";
    case LatticeKind::fcc:
      return "fcc";
    case LatticeKind::hex2d:
      return "hex2d";
  }
  return "?";
}

Packing make_lattice(LatticeKind kind, std::array<int, 3> cells, double radius_m, const std::string& material,
                     double spacing_m) {
  if (!(std::isfinite(radius_m) && radius_m > 0.0)) throw Error("lattice", "radius_m must be a positive finite number");
  if (spacing_m != 0.0 && !(std::isfinite(spacing_m) && spacing_m >= 2.0 * radius_m))
    throw Error("lattice", "spacing_m must be at least 2 radius_m (the spheres would overlap)");
  const int axes = kind == LatticeKind::hex2d ? 2 : 3;
  for (int d = 0; d < axes; ++d)
    if (cells[d] < 1) throw Error("lattice", "cell counts must be at least 1");
  // Refuse beds that cannot fit (int node indices, and memory) before allocating anything.
  const double n3 = static_cast<double>(cells[0]) * cells[1] * (axes == 3 ? cells[2] : 1);
  const double expected = kind == LatticeKind::bcc   ? 2.0 * (cells[0] + 1.0) * (cells[1] + 1.0) * (cells[2] + 1.0)
                          : kind == LatticeKind::fcc ? 4.0 * (cells[0] + 1.0) * (cells[1] + 1.0) * (cells[2] + 1.0)
                                                     : n3;
  constexpr double kMaxParticles = 2e8;
  if (expected > kMaxParticles)
    throw Error("lattice", "cells " + std::to_string(cells[0]) + " x " + std::to_string(cells[1]) + " x " +
                               std::to_string(cells[2]) + " make about " +
                               std::to_string(static_cast<long long>(expected)) +
                               " particles, more than the 2e8 this version handles");
  Packing packing;
  packing.material_names.push_back(material);
  packing.particles.reserve(static_cast<std::size_t>(expected));
  // Every site below is r times a pure number: scaling r scales the lattice (the spheres keep radius_m).
  const double r = spacing_m > 0.0 ? 0.5 * spacing_m : radius_m;
  auto add = [&](double x, double y, double z) { packing.particles.push_back({{x, y, z}, radius_m, 0}); };
  const int nx = cells[0], ny = cells[1], nz = axes == 3 ? cells[2] : 1;

  switch (kind) {
    case LatticeKind::sc:
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) add(2 * r * i, 2 * r * j, 2 * r * k);
      break;
    case LatticeKind::bcc: {
      const double a = 4.0 * r / std::sqrt(3.0);
      for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
          for (int i = 0; i <= nx; ++i) {
            add(a * i, a * j, a * k);
            if (i < nx && j < ny && k < nz) add(a * (i + 0.5), a * (j + 0.5), a * (k + 0.5));
          }
      break;
    }
    case LatticeKind::fcc: {
      const double a = 2.0 * std::sqrt(2.0) * r;
      // Half-cell grid: a site at (i, j, k) * a/2 is an fcc site when i + j + k is even.
      for (int k = 0; k <= 2 * nz; ++k)
        for (int j = 0; j <= 2 * ny; ++j)
          for (int i = 0; i <= 2 * nx; ++i)
            if ((i + j + k) % 2 == 0) add(0.5 * a * i, 0.5 * a * j, 0.5 * a * k);
      break;
    }
    case LatticeKind::hex2d: {
      const double dy = std::sqrt(3.0) * r;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) add(2 * r * i + (j % 2 ? r : 0.0), dy * j, 0.0);
      break;
    }
  }
  return packing;
}

Packing make_periodic_lattice(LatticeKind kind, std::array<int, 3> cells, double radius_m, const std::string& material,
                              double spacing_m) {
  if (kind == LatticeKind::hex2d) throw Error("lattice", "a periodic lattice is sc, bcc or fcc");
  for (int d = 0; d < 3; ++d)
    if (cells[static_cast<std::size_t>(d)] < 3)
      throw Error("lattice",
                  "a periodic lattice needs at least 3 cells along each axis (with fewer a particle's "
                  "two neighbours along an axis are the same particle's images)");
  Packing full = make_lattice(kind, cells, radius_m, material, spacing_m);  // checks the arguments
  const double nn = spacing_m > 0.0 ? spacing_m : 2.0 * radius_m;
  const double edge = kind == LatticeKind::sc    ? nn
                      : kind == LatticeKind::bcc ? 2.0 * nn / std::sqrt(3.0)
                                                 : std::sqrt(2.0) * nn;
  Packing out;
  out.material_names = full.material_names;
  for (int d = 0; d < 3; ++d) {
    out.box.periodic[static_cast<std::size_t>(d)] = true;
    out.box.lo_m[static_cast<std::size_t>(d)] = -0.25 * edge;  // sites well inside [lo, lo + L)
    out.box.length_m[static_cast<std::size_t>(d)] = cells[static_cast<std::size_t>(d)] * edge;
  }
  // The closing layers of make_lattice lie at the block's high faces: their sites are the low ones' images.
  for (const Particle& p : full.particles) {
    bool inside = true;
    for (int d = 0; d < 3; ++d)
      inside = inside &&
               p.position_m[static_cast<std::size_t>(d)] < out.box.length_m[static_cast<std::size_t>(d)] - 0.25 * edge;
    if (inside) out.particles.push_back(p);
  }
  return out;
}

}  // namespace tpdnet
