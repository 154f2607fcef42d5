// Static packings: particles (centre, radius, material) as values, CSV input/output, contact-force
// files, and regular lattice generators.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "tpdnet/base/spatial_index.hpp"

namespace tpdnet {

using Vec3 = std::array<double, 3>;

struct Particle {
  Vec3 position_m{0.0, 0.0, 0.0};
  double radius_m = 0.0;
  int material = 0;  // index into Packing::material_names
};

struct Packing {
  std::vector<Particle> particles;
  std::vector<std::string> material_names;  // at least one entry
  PeriodicBox box;                          // periodic axes of the cell the particles live in (none: a walled bed)

  std::size_t size() const { return particles.size(); }
  const std::string& material_of(std::size_t i) const { return material_names[particles[i].material]; }
  // Index of `name` in material_names, appended when new.
  int material_index(const std::string& name);
};

// A normal force given for a pair of particles (0-based indices into the packing).
struct ContactForce {
  int i = 0;
  int j = 0;
  double force_N = 0.0;
  long long line = 0;  // the line of the contact file it was read from (0: not from a file)
};

// The volume of a sphere of radius r, 4/3 pi r^3.
inline double sphere_volume_m3(double radius_m) {
  return 4.0 / 3.0 * 3.14159265358979323846 * radius_m * radius_m * radius_m;
}

// The distance from sphere i's centre, along the centre line, to the radical plane of spheres i and j (where
// both have equal power |x - c|^2 - r^2): (d^2 + r_i^2 - r_j^2) / (2 d). The face of their Laguerre cells.
inline double radical_plane_distance_m(double centre_distance_m, double r_i_m, double r_j_m) {
  return (centre_distance_m * centre_distance_m + r_i_m * r_i_m - r_j_m * r_j_m) / (2.0 * centre_distance_m);
}

// The box enclosing the spheres (centre +- radius) of all particles, or of the listed ones.
struct Box {
  Vec3 lo{0.0, 0.0, 0.0};
  Vec3 hi{0.0, 0.0, 0.0};
  Vec3 centre() const { return {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])}; }
  double volume() const { return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]); }
};
Box sphere_bounding_box(const Packing& packing);
Box sphere_bounding_box(const Packing& packing, const std::vector<int>& indices);

// Throws tpdnet::Error naming the particle when a radius is not positive and finite, a position is
// not finite, or a material index is out of range. `source` names the packing in messages.
// 2 when the bed is one particle deep: the centres' extent along some axis is below
// flat_tolerance_radii mean radii; else 3. Drives the solver choice, the CVODE linear solver, the bed's
// porosity (area or volume) and the correlations.
inline constexpr double default_flat_tolerance_radii = 0.5;
int bed_dimension(const Packing& packing, double flat_tolerance_radii = default_flat_tolerance_radii);

void validate_packing(const Packing& packing, const std::string& source);
// Throws tpdnet::Error naming "`source` row k" when a pair does not name two different rows in
// [0, particle_count) or its force is not finite and >= 0 (contact forces given in memory).
void validate_contact_forces(const std::vector<ContactForce>& contacts, std::size_t particle_count,
                             const std::string& source);

// Reads `x_m,y_m,z_m,radius_m[,material]` (header required, columns in any order, '#' comments).
// Rows without a material column get `default_material`.
Packing read_packing_csv(const std::filesystem::path& path, const std::string& default_material);
// The same from CSV text in memory (an embedded packing); `source_name` names it in messages.
Packing read_packing_csv_text(std::string text, const std::string& source_name, const std::string& default_material);
// Writes the same format (all columns, 17 significant digits), atomically.
void write_packing_csv(const Packing& packing, const std::filesystem::path& path);

// Reads `i,j,force_N` (header required); indices must lie in [0, particle_count) and differ.
std::vector<ContactForce> read_contact_forces_csv(const std::filesystem::path& path, std::size_t particle_count);
std::vector<ContactForce> read_contact_forces_csv_text(std::string text, const std::string& source_name,
                                                       std::size_t particle_count);
// Writes `i,j,force_N` (17 significant digits), atomically.
void write_contact_forces_csv(const std::vector<ContactForce>& contacts, const std::filesystem::path& path);

enum class LatticeKind { sc, bcc, fcc, hex2d };
LatticeKind lattice_kind_from_string(std::string_view name);  // throws listing the known kinds
std::string to_string(LatticeKind kind);

// Equal touching spheres of `radius_m` on a lattice whose first particle sits at the origin.
//  sc:    cells = particles along x, y, z (spacing 2r);
//  bcc:   cells = cubic unit cells along x, y, z (edge 4r/sqrt 3; corner and body-centre sites, one
//         closing layer of corner sites added on the high side of each axis so the bed is symmetric);
//  fcc:   cells = cubic unit cells (edge 2 sqrt 2 r), all sites inside [0, n*edge] on each axis;
//  hex2d: cells = {particles per row along x, rows along y}, one particle deep (z = 0); rows 2r apart
//         along x, r sqrt 3 apart along y, odd rows shifted by r.
// `spacing_m` (> 0: at least 2 r) replaces 2r as the nearest-neighbour distance and scales every lattice
// by spacing / 2r; spheres farther apart than 2r do not touch.
Packing make_lattice(LatticeKind kind, std::array<int, 3> cells, double radius_m, const std::string& material,
                     double spacing_m = 0.0);
// The same sc, bcc or fcc lattice as one periodic block of `cells` cubic cells (sc: particles) per axis: no
// closing layers, Packing::box periodic on all three axes with the block's edges as its periods.
Packing make_periodic_lattice(LatticeKind kind, std::array<int, 3> cells, double radius_m, const std::string& material,
                              double spacing_m = 0.0);

}  // namespace tpdnet
