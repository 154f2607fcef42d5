// LIGGGHTS/LAMMPS text dump readers (the format of LAMMPS' dump custom and dump local, text mode, plain or
// gzip-compressed).
#include "tpdnet/input/lammps_dump.hpp"

#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>
#include <unordered_map>

#include "base/input_file.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {

// The lines of a text dump, plain or gzip-compressed (zlib reads both; LAMMPS writes .gz dumps through
// gzip). A file that is not a text dump but another kind LAMMPS or LIGGGHTS writes (binary, VTK) is
// refused by name with what to write instead.
class DumpLines {
 public:
  explicit DumpLines(const std::filesystem::path& path) : name_(path.string()) {
    detail::require_input_file(path, "dump file");
    file_ = gzopen(name_.c_str(), "rb");
    if (!file_) throw Error(name_, "cannot open file for reading");
    gzbuffer(file_, 1 << 17);
    refuse_other_kinds();
  }
  ~DumpLines() { gzclose(file_); }
  DumpLines(const DumpLines&) = delete;
  DumpLines& operator=(const DumpLines&) = delete;

  bool next(std::string& line) {
    line.clear();
    char buffer[4096];
    while (true) {
      if (!gzgets(file_, buffer, sizeof buffer)) {
        check_stream();
        if (line.empty()) return false;
        break;
      }
      line += buffer;
      if (!line.empty() && line.back() == '\n') {
        line.pop_back();
        break;
      }
    }
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  std::string expect(const std::string& what) {
    std::string line;
    if (!next(line)) throw Error(where(), "unexpected end of file: expected " + what);
    return line;
  }
  std::string where() const { return name_ + ":" + std::to_string(number_); }
  long long line() const { return number_; }

 private:
  void check_stream() const {
    int code = Z_OK;
    const char* message = gzerror(file_, &code);
    if (code != Z_OK && code != Z_STREAM_END)
      throw Error(name_ + ":" + std::to_string(number_ + 1),
                  std::string("the compressed file is corrupt or cut short (zlib: ") + message + ")");
  }
  // Looks at the first bytes (decompressed) and rewinds.
  void refuse_other_kinds() {
    char head[512];
    const int n = gzread(file_, head, sizeof head);
    if (n < 0) check_stream();
    const std::string start(head, static_cast<std::size_t>(std::max(n, 0)));
    static const std::string write_text =
        ": tpdnet reads text dumps, write `dump custom N atoms.dump id type x y z radius` (and `dump local` for "
        "the pairs)";
    if (start.rfind("# vtk DataFile", 0) == 0 || start.rfind("<?xml", 0) == 0 || start.rfind("<VTKFile", 0) == 0)
      throw Error(name_, "is a VTK file (dump custom/vtk or dump vtk), not a text dump" + write_text);
    const bool binary = std::any_of(start.begin(), start.end(), [](char c) {
      const auto u = static_cast<unsigned char>(c);
      return u == 0 || (u < 32 && c != '\n' && c != '\r' && c != '\t');
    });
    if (binary)
      throw Error(name_, "is a binary file (a LAMMPS binary dump, dump ... *.bin?), not a text dump" + write_text);
    if (gzrewind(file_) != 0) check_stream();
  }

  std::string name_;
  gzFile file_ = nullptr;
  long long number_ = 0;
};

std::vector<std::string> words(const std::string& line) {
  std::istringstream is(line);
  std::vector<std::string> out;
  for (std::string w; is >> w;) out.push_back(w);
  return out;
}

double to_number(const std::string& w, const std::string& where, const std::string& what) {
  double x = 0.0;
  const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), x);
  if (ec != std::errc() || p != w.data() + w.size() || !std::isfinite(x))
    throw Error(where, what + " = \"" + w + "\" is not a finite number");
  return x;
}

long long to_integer(const std::string& w, const std::string& where, const std::string& what) {
  long long x = 0;
  const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), x);
  if (ec != std::errc() || p != w.data() + w.size()) {
    // ids written as floats by some dump styles ("12.0") are accepted when integral
    const double d = to_number(w, where, what);
    if (d != std::floor(d)) throw Error(where, what + " = \"" + w + "\" is not an integer");
    // Beyond 2^53 a double no longer holds every integer: an id written that way is not exact.
    if (!(std::abs(d) <= 9007199254740992.0))
      throw Error(where, what + " = \"" + w + "\" is too large to be an exact integer");
    return static_cast<long long>(d);
  }
  return x;
}

// An atom id: an integer. One in exponent form (dump local writes ids with %g by default: 1.0005e+06)
// has lost its last digits and names another atom.
long long to_id(const std::string& w, const std::string& where, const std::string& what) {
  if (w.find_first_of("eE") != std::string::npos)
    throw Error(where, what + " = \"" + w +
                           "\" is in exponent form, which drops digits of large ids: write the id columns with "
                           "%.0f (dump_modify <dump-ID> format \"... %.0f %.0f ...\")");
  return to_integer(w, where, what);
}

// The first word of the next line; a blank or missing line is an error that says what was expected.
std::string first_word(DumpLines& in, const std::string& what) {
  const auto w = words(in.expect(what));
  if (w.empty()) throw Error(in.where(), "blank line: expected " + what);
  return w.front();
}

// One snapshot: the header items, then `count` rows under the ITEM line that starts with `body_item`.
struct Snapshot {
  long long timestep = 0;
  PeriodicBox box;  // the periodic axes of ITEM: BOX BOUNDS (pp), with their bounds
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<long long> row_lines;
};

// The timesteps of a file, for messages: the first few and the last.
std::string list_timesteps(const std::vector<long long>& steps) {
  std::string out;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (k == 5 && steps.size() > 6) {
      out += ", ..., " + std::to_string(steps.back());
      break;
    }
    out += (k ? ", " : "") + std::to_string(steps[k]);
  }
  return out;
}

// Reads every snapshot, keeping the one of `wanted` (or the last); `timesteps` gets every timestep
// found. `count_item` is "NUMBER OF ATOMS" or "NUMBER OF ENTRIES".
Snapshot read_snapshot(const std::filesystem::path& path, const std::string& count_item, const std::string& body_item,
                       std::optional<long long> wanted, std::vector<long long>& timesteps) {
  DumpLines in(path);
  Snapshot last;
  bool any = false, found = false;
  std::string line;
  while (in.next(line)) {
    if (words(line).empty()) continue;
    if (line.rfind("ITEM: TIMESTEP", 0) != 0)
      throw Error(in.where(), "expected \"ITEM: TIMESTEP\", found \"" + line + "\"");
    Snapshot s;
    s.timestep = to_integer(first_word(in, "the timestep"), in.where(), "timestep");
    long long count = -1;
    while (true) {
      const std::string item = in.expect("an ITEM line");
      if (item.rfind("ITEM: " + count_item, 0) == 0) {
        count = to_integer(first_word(in, "the count after ITEM: " + count_item), in.where(), "count");
        if (count < 0) throw Error(in.where(), "negative count");
      } else if (item.rfind("ITEM: BOX BOUNDS", 0) == 0) {
        // ITEM: BOX BOUNDS [xy xz yz] pp|ff|fm|... x3; a periodic axis ("pp") wraps the bed.
        const auto w = words(item);
        std::vector<std::string> flags(w.begin() + 3, w.end());
        const bool triclinic = !flags.empty() && flags.front() == "xy";
        if (triclinic) flags.erase(flags.begin(), flags.begin() + std::min<std::size_t>(3, flags.size()));
        for (int d = 0; d < 3; ++d) {
          const auto b = words(in.expect("a box bounds line"));
          if (b.size() < 2) throw Error(in.where(), "expected the low and high bound of the box");
          if (d < static_cast<int>(flags.size()) && flags[static_cast<std::size_t>(d)] == "pp") {
            if (triclinic)
              throw Error(in.where(), "a triclinic periodic box is not supported (tpdnet reads orthogonal boxes)");
            const double lo = to_number(b[0], in.where(), "box low bound"),
                         hi = to_number(b[1], in.where(), "box high bound");
            if (!(hi > lo)) throw Error(in.where(), "the periodic box has no extent along this axis");
            s.box.periodic[static_cast<std::size_t>(d)] = true;
            s.box.lo_m[static_cast<std::size_t>(d)] = lo;
            s.box.length_m[static_cast<std::size_t>(d)] = hi - lo;
          }
        }
      } else if (item.rfind("ITEM: " + body_item, 0) == 0) {
        if (count < 0) throw Error(in.where(), "ITEM: " + body_item + " before ITEM: " + count_item);
        const auto w = words(item);
        s.columns.assign(w.begin() + 2, w.end());
        for (long long k = 0; k < count; ++k) {
          std::string row = in.expect(std::to_string(count) + " rows under ITEM: " + body_item + " (found " +
                                      std::to_string(k) + ")");
          auto fields = words(row);
          if (fields.size() != s.columns.size())
            throw Error(in.where(), "expected " + std::to_string(s.columns.size()) + " values as named on the ITEM: " +
                                        body_item + " line, found " + std::to_string(fields.size()));
          s.rows.push_back(std::move(fields));
          s.row_lines.push_back(in.line());
        }
        break;
      } else {
        throw Error(in.where(), "unexpected line \"" + item + "\" (expected ITEM: " + count_item +
                                    ", ITEM: BOX BOUNDS or ITEM: " + body_item + ")");
      }
    }
    timesteps.push_back(s.timestep);
    any = true;
    if (!found) last = std::move(s);
    found = found || (wanted && last.timestep == *wanted);
  }
  if (!any) throw Error(path.string(), "no snapshot found (a dump starts with ITEM: TIMESTEP)");
  if (wanted && !found)
    throw Error(path.string(), "no snapshot of timestep " + std::to_string(*wanted) + " (the file holds timesteps " +
                                   list_timesteps(timesteps) + ")");
  return last;
}

}  // namespace

const std::vector<PairDumpLayout>& known_pair_dump_layouts() {
  static const std::vector<PairDumpLayout> layouts{
      {"compute pair/gran/local pos id force", 12, {7, 8, {10, 11, 12}}},
      {"compute pair/gran/local without keywords (pos vel id force torque history contactArea)",
       25,
       {13, 14, {16, 17, 18}}}};
  return layouts;
}

LammpsAtoms read_lammps_atom_dump(const std::filesystem::path& path, const std::string& material,
                                  std::optional<long long> timestep, const TypeMaterials& types) {
  std::vector<long long> timesteps;
  const Snapshot s = read_snapshot(path, "NUMBER OF ATOMS", "ATOMS", timestep, timesteps);
  auto column = [&](const std::string& name) {
    const auto it = std::find(s.columns.begin(), s.columns.end(), name);
    return it == s.columns.end() ? -1 : static_cast<int>(it - s.columns.begin());
  };
  const std::string where = path.string() + ": ITEM: ATOMS";
  const int cid = column("id"), cx = column("x"), cy = column("y"), cz = column("z");
  int cr = column("radius");
  const int cd = column("diameter");
  if (cid < 0) throw Error(where, "needs an id column");
  if (cx < 0 || cy < 0 || cz < 0) {
    if (column("xs") >= 0 || column("xu") >= 0)
      throw Error(where, "needs unscaled, wrapped coordinates x y z (dump custom ... x y z), not xs/xu");
    throw Error(where, "needs the columns x y z");
  }
  if (cr < 0 && cd < 0) throw Error(where, "needs a radius (or diameter) column");
  const int ctype = column("type");
  if (!types.empty() && ctype < 0)
    throw Error(where, "has no type column for the type materials (dump custom ... id type x y z radius)");
  LammpsAtoms out;
  out.packing.box = s.box;
  out.timestep = s.timestep;
  out.snapshots = timesteps.size();
  out.path = path;
  out.packing.material_names.push_back(types.empty() ? material : types.begin()->second);
  std::set<long long> seen;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    const auto& f = s.rows[k];
    const std::string at = path.string() + ":" + std::to_string(s.row_lines[k]);
    Particle p;
    p.position_m = {to_number(f[cx], at, "x"), to_number(f[cy], at, "y"), to_number(f[cz], at, "z")};
    p.radius_m = cr >= 0 ? to_number(f[cr], at, "radius") : 0.5 * to_number(f[cd], at, "diameter");
    if (!(p.radius_m > 0.0)) throw Error(at, "radius must be positive");
    const long long id = to_id(f[cid], at, "id");
    if (!seen.insert(id).second) throw Error(at, "duplicate atom id " + std::to_string(id));
    if (ctype >= 0) {
      const long long type = to_integer(f[ctype], at, "type");
      ++out.type_counts[type];
      if (!types.empty()) {
        const auto it = types.find(type);
        if (it == types.end()) {
          std::string mapped;
          for (const auto& [t, name] : types) mapped += (mapped.empty() ? "" : ", ") + std::to_string(t);
          throw Error(at, "atom " + std::to_string(id) + " is of type " + std::to_string(type) +
                              ", which has no material (type materials are given for types " + mapped + ")");
        }
        p.material = out.packing.material_index(it->second);
      }
    }
    out.ids.push_back(id);
    out.packing.particles.push_back(p);
  }
  validate_packing(out.packing, path.string());
  return out;
}

namespace {

// The columns of a pair dump whose scene gives none: the known layout of its width, checked on the first
// row (integer ids, a periodic flag of 0 or 1).
PairDumpLayout layout_by_width(const Snapshot& s, const std::filesystem::path& path) {
  const std::size_t width = s.columns.size();
  std::string known;
  for (const auto& l : known_pair_dump_layouts()) {
    known += "\n  " + std::to_string(l.width) + " columns: " + l.name;
    if (l.width != width) continue;
    if (!s.rows.empty()) {
      const auto& f = s.rows.front();
      const std::string at = path.string() + ":" + std::to_string(s.row_lines.front());
      auto integral = [&](int column) {
        double x = 0.0;
        const std::string& w = f[static_cast<std::size_t>(column - 1)];
        const auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), x);
        return ec == std::errc() && p == w.data() + w.size() && x == std::floor(x);
      };
      const int flag = l.columns.id2 + 1;
      const std::string& flag_word = f[static_cast<std::size_t>(flag - 1)];
      if (!integral(l.columns.id1) || !integral(l.columns.id2) || (flag_word != "0" && flag_word != "1"))
        throw Error(at, "the entries have " + std::to_string(width) + " columns, the width of " + l.name +
                            ", but columns " + std::to_string(l.columns.id1) + "-" + std::to_string(flag) +
                            " do not hold two atom ids and a periodic flag: give [packing] pair_id_columns and "
                            "pair_force_columns");
    }
    return l;
  }
  throw Error(path.string() + ": ITEM: ENTRIES",
              "the entries have " + std::to_string(width) +
                  " columns, a layout tpdnet does not know: give [packing] pair_id_columns and pair_force_columns "
                  "(1-based), or dump one of the layouts it knows:" +
                  known);
}

}  // namespace

PairDump read_lammps_pair_dump(const std::filesystem::path& path, const LammpsAtoms& atoms,
                               const std::optional<PairDumpColumns>& given) {
  std::vector<long long> timesteps;
  Snapshot s;
  try {
    s = read_snapshot(path, "NUMBER OF ENTRIES", "ENTRIES", atoms.timestep, timesteps);
  } catch (const Error&) {
    if (timesteps.empty() || std::find(timesteps.begin(), timesteps.end(), atoms.timestep) != timesteps.end()) throw;
    throw Error(path.string(), "the pair dump holds timesteps " + list_timesteps(timesteps) + ", the atom dump " +
                                   atoms.path.string() + " timestep " + std::to_string(atoms.timestep) +
                                   ": the forces must be those of the positions (dump both at the same step, or pick "
                                   "one the two share with [packing] timestep)");
  }
  PairDump out;
  PairDumpColumns columns;
  if (given) {
    columns = *given;
    out.layout = "given columns";
  } else {
    const PairDumpLayout layout = layout_by_width(s, path);
    columns = layout.columns;
    out.layout = layout.name;
  }
  const int width = static_cast<int>(s.columns.size());
  const std::string where = path.string() + ": ITEM: ENTRIES";
  std::vector<int> used{columns.id1, columns.id2};
  used.insert(used.end(), columns.force.begin(), columns.force.end());
  if (columns.force.size() != 1 && columns.force.size() != 3)
    throw Error(where, "give one force column (the normal force) or three (the force vector)");
  for (int c : used)
    if (c < 1 || c > width)
      throw Error(where, "column " + std::to_string(c) + " does not exist (the entries have " + std::to_string(width) +
                             " columns)");
  std::unordered_map<long long, int> index;
  for (std::size_t i = 0; i < atoms.ids.size(); ++i) index[atoms.ids[i]] = static_cast<int>(i);
  std::vector<ContactForce>& forces = out.forces;
  std::set<std::pair<int, int>> seen;
  for (std::size_t k = 0; k < s.rows.size(); ++k) {
    const auto& f = s.rows[k];
    const std::string at = path.string() + ":" + std::to_string(s.row_lines[k]);
    const long long a = to_id(f[columns.id1 - 1], at, "id1"), b = to_id(f[columns.id2 - 1], at, "id2");
    const auto ia = index.find(a), ib = index.find(b);
    if (ia == index.end() || ib == index.end())
      throw Error(at, "atom id " + std::to_string(ia == index.end() ? a : b) + " is not in the atom dump");
    int i = ia->second, j = ib->second;
    if (i == j) throw Error(at, "a particle cannot touch itself");
    if (i > j) std::swap(i, j);
    double fn = 0.0;
    if (columns.force.size() == 1) {
      fn = std::abs(to_number(f[columns.force[0] - 1], at, "force"));
    } else {
      // The line of centres by the minimum image (a pair across a periodic boundary).
      const Vec3 dv = atoms.packing.box.displacement(atoms.packing.particles[static_cast<std::size_t>(i)].position_m,
                                                     atoms.packing.particles[static_cast<std::size_t>(j)].position_m);
      double d2 = 0.0, proj = 0.0;
      for (int d = 0; d < 3; ++d) d2 += dv[d] * dv[d];
      const double dist = std::sqrt(d2);
      if (dist == 0.0) throw Error(at, "the two particles share a centre");
      for (int d = 0; d < 3; ++d) proj += to_number(f[columns.force[d] - 1], at, "force") * dv[d] / dist;
      fn = std::abs(proj);
    }
    if (!seen.insert({i, j}).second) continue;
    forces.push_back({i, j, fn, s.row_lines[k]});
  }
  std::sort(forces.begin(), forces.end(),
            [](const ContactForce& x, const ContactForce& y) { return std::pair(x.i, x.j) < std::pair(y.i, y.j); });
  return out;
}

}  // namespace tpdnet
