// Packing validation and CSV input/output.
#include "tpdnet/bed/packing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "base/atomic_file.hpp"
#include "base/csv.hpp"
#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

int Packing::material_index(const std::string& name) {
  for (std::size_t k = 0; k < material_names.size(); ++k)
    if (material_names[k] == name) return static_cast<int>(k);
  material_names.push_back(name);
  return static_cast<int>(material_names.size() - 1);
}

namespace {
void grow(Box& b, const Particle& p) {
  for (int d = 0; d < 3; ++d) {
    b.lo[d] = std::min(b.lo[d], p.position_m[d] - p.radius_m);
    b.hi[d] = std::max(b.hi[d], p.position_m[d] + p.radius_m);
  }
}
Box empty_box() {
  Box b;
  b.lo.fill(std::numeric_limits<double>::infinity());
  b.hi.fill(-std::numeric_limits<double>::infinity());
  return b;
}
}  // namespace

namespace {
// Along a periodic axis the bed fills its cell: the box is the cell.
Box periodic_cell(Box b, const PeriodicBox& cell) {
  for (int d = 0; d < 3; ++d)
    if (cell.periodic[d]) b.lo[d] = cell.lo_m[d], b.hi[d] = cell.lo_m[d] + cell.length_m[d];
  return b;
}
}  // namespace

Box sphere_bounding_box(const Packing& packing) {
  Box b = empty_box();
  for (const auto& p : packing.particles) grow(b, p);
  return periodic_cell(b, packing.box);
}

Box sphere_bounding_box(const Packing& packing, const std::vector<int>& indices) {
  Box b = empty_box();
  for (int i : indices) grow(b, packing.particles[static_cast<std::size_t>(i)]);
  return periodic_cell(b, packing.box);
}

void validate_packing(const Packing& packing, const std::string& source) {
  if (packing.particles.empty()) throw Error(source, "the packing has no particles");
  if (packing.particles.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / 2))
    throw Error(source, "too many particles");
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const Particle& p = packing.particles[i];
    const std::string who = source + ": particle " + std::to_string(i);
    if (!(std::isfinite(p.radius_m) && p.radius_m > 0.0))
      throw Error(who, "radius_m must be a positive finite number, got " + std::to_string(p.radius_m));
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(p.position_m[d])) throw Error(who, std::string("position ") + "xyz"[d] + "_m is not finite");
    if (p.material < 0 || static_cast<std::size_t>(p.material) >= packing.material_names.size())
      throw Error(who, "material index out of range");
  }
}

namespace {
Packing read_packing(detail::CsvReader& csv, const std::string& source, const std::string& default_material) {
  csv.reject_unknown_columns({"x_m", "y_m", "z_m", "radius_m", "material"});
  const int cx = csv.required_column("x_m");
  const int cy = csv.required_column("y_m");
  const int cz = csv.required_column("z_m");
  const int cr = csv.required_column("radius_m");
  const int cm = csv.column("material");
  Packing packing;
  packing.material_names.push_back(default_material);
  while (csv.next()) {
    Particle p;
    p.position_m = {csv.number(cx, "x_m"), csv.number(cy, "y_m"), csv.number(cz, "z_m")};
    p.radius_m = csv.number(cr, "radius_m");
    if (!(std::isfinite(p.radius_m) && p.radius_m > 0.0))
      throw Error(csv.where(), "radius_m = " + std::string(csv.fields()[cr]) + " must be a positive finite number");
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(p.position_m[d])) throw Error(csv.where(), std::string(1, "xyz"[d]) + "_m is not finite");
    if (cm >= 0) {
      const std::string_view name = csv.fields()[cm];
      if (name.empty()) throw Error(csv.where(), "empty material name");
      p.material = packing.material_index(std::string(name));
    }
    packing.particles.push_back(p);
  }
  validate_packing(packing, source);
  return packing;
}

std::vector<ContactForce> read_contact_forces(detail::CsvReader& csv, std::size_t particle_count);
}  // namespace

Packing read_packing_csv(const std::filesystem::path& path, const std::string& default_material) {
  detail::CsvReader csv(path);
  return read_packing(csv, path.string(), default_material);
}

Packing read_packing_csv_text(std::string text, const std::string& source_name, const std::string& default_material) {
  detail::CsvReader csv(std::move(text), source_name);
  return read_packing(csv, source_name, default_material);
}

void validate_contact_forces(const std::vector<ContactForce>& contacts, std::size_t particle_count,
                             const std::string& source) {
  const auto n = static_cast<long long>(particle_count);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const ContactForce& c = contacts[k];
    const std::string where = source + " row " + std::to_string(k);
    if (c.i < 0 || c.j < 0 || c.i >= n || c.j >= n || c.i == c.j)
      throw Error(where, "pair (" + std::to_string(c.i) + ", " + std::to_string(c.j) +
                             ") must name two different rows in [0, " + std::to_string(n) + ")");
    if (!(c.force_N >= 0.0 && std::isfinite(c.force_N)))
      throw Error(where, "force must be finite and >= 0 N, got " + detail::format_number(c.force_N, "%g"));
  }
}

std::vector<ContactForce> read_contact_forces_csv(const std::filesystem::path& path, std::size_t particle_count) {
  detail::CsvReader csv(path);
  return read_contact_forces(csv, particle_count);
}

std::vector<ContactForce> read_contact_forces_csv_text(std::string text, const std::string& source_name,
                                                       std::size_t particle_count) {
  detail::CsvReader csv(std::move(text), source_name);
  return read_contact_forces(csv, particle_count);
}

void write_packing_csv(const Packing& packing, const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& os) {
    os << "x_m,y_m,z_m,radius_m,material\n";
    char buf[256];
    for (std::size_t i = 0; i < packing.size(); ++i) {
      const Particle& p = packing.particles[i];
      std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,", p.position_m[0], p.position_m[1], p.position_m[2],
                    p.radius_m);
      os << buf << detail::csv_field(packing.material_of(i)) << '\n';
    }
  });
}

void write_contact_forces_csv(const std::vector<ContactForce>& contacts, const std::filesystem::path& path) {
  write_file_atomically(path, [&](std::ostream& os) {
    os << "i,j,force_N\n";
    char buf[128];
    for (const ContactForce& c : contacts) {
      std::snprintf(buf, sizeof buf, "%d,%d,%.17g\n", c.i, c.j, c.force_N);
      os << buf;
    }
  });
}

namespace {
std::vector<ContactForce> read_contact_forces(detail::CsvReader& csv, std::size_t particle_count) {
  csv.reject_unknown_columns({"i", "j", "force_N"});
  const int ci = csv.required_column("i");
  const int cj = csv.required_column("j");
  const int cf = csv.required_column("force_N");
  std::vector<ContactForce> out;
  const auto n = static_cast<long long>(particle_count);
  while (csv.next()) {
    const long long i = csv.integer(ci, "i");
    const long long j = csv.integer(cj, "j");
    const double f = csv.number(cf, "force_N");
    if (i < 0 || i >= n || j < 0 || j >= n)
      throw Error(csv.where(), "particle index out of range [0, " + std::to_string(n) + ")");
    if (i == j) throw Error(csv.where(), "a particle cannot touch itself (i = j = " + std::to_string(i) + ")");
    if (!(std::isfinite(f) && f >= 0.0))
      throw Error(csv.where(), "force_N = " + std::string(csv.fields()[cf]) + " must be a non-negative finite number");
    out.push_back({static_cast<int>(i), static_cast<int>(j), f});
  }
  return out;
}

}  // namespace

int bed_dimension(const Packing& packing, double flat_tolerance_radii) {
  if (packing.particles.empty()) return 3;
  Vec3 lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  double r_sum = 0.0;
  for (const auto& p : packing.particles) {
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p.position_m[d]), hi[d] = std::max(hi[d], p.position_m[d]);
    r_sum += p.radius_m;
  }
  const double r_mean = r_sum / static_cast<double>(packing.size());
  for (int d = 0; d < 3; ++d)
    if (hi[d] - lo[d] < flat_tolerance_radii * r_mean) return 2;
  return 3;
}

}  // namespace tpdnet
