// VTK XML UnstructuredGrid output of the bed's particles and network edges.
#include "tpdnet/output/vtk_output.hpp"

#include <cmath>
#include <functional>
#include <ostream>

#include "base/atomic_file.hpp"
#include "base/format.hpp"

namespace tpdnet {

namespace {

std::string num(double x) { return detail::format_number(x); }

void data_array(std::ostream& os, const char* type, const char* name, std::size_t count,
                const std::function<void(std::ostream&, std::size_t)>& value) {
  os << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < count; ++k) {
    value(os, k);
    os << '\n';
  }
  os << "        </DataArray>\n";
}

int role_code(NodeRole role) { return role == NodeRole::hot ? 1 : role == NodeRole::cold ? 2 : 0; }

}  // namespace

void write_vtu(const RunResult& r, const std::vector<double>& rise_K, const std::filesystem::path& path,
               bool with_edges) {
  write_file_atomically(path, [&](std::ostream& os) {
    const Network& net = r.network;
    const std::size_t n = net.node_count();
    const std::size_t e = with_edges ? net.edges.size() : 0;
    const auto& particles = r.packing->particles;
    auto particle_of = [&](std::size_t v) { return static_cast<std::size_t>(net.particle[v]); };
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "  <UnstructuredGrid>\n"
       << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n + e << "\">\n"
       << "      <PointData Scalars=\"temperature_K\">\n";
    data_array(os, "Float64", "temperature_K", n,
               [&](std::ostream& o, std::size_t v) { o << num(net.cold_K + rise_K[v]); });
    data_array(os, "Float64", "radius_m", n,
               [&](std::ostream& o, std::size_t v) { o << num(particles[particle_of(v)].radius_m); });
    data_array(os, "Int32", "role", n, [&](std::ostream& o, std::size_t v) { o << role_code(net.role[v]); });
    data_array(os, "Int64", "particle", n, [&](std::ostream& o, std::size_t v) {
      o << (r.input_index ? (*r.input_index)[particle_of(v)] : static_cast<int>(particle_of(v)));
    });
    os << "      </PointData>\n";
    if (with_edges) {
      // Particle cells first (0 in the edge arrays), then one line per edge.
      auto edge_value = [&](const std::function<double(const NetworkEdge&)>& f) {
        return [&, f](std::ostream& o, std::size_t c) { o << (c < n ? "0" : num(f(net.edges[c - n]))); };
      };
      os << "      <CellData Scalars=\"heat_W\">\n";
      data_array(os, "Int32", "kind", n + e, [&](std::ostream& o, std::size_t c) { o << (c < n ? 0 : 1); });
      data_array(os, "Float64", "heat_W", n + e, edge_value([&](const NetworkEdge& ed) {
                   return std::abs(ed.H.total_W_per_K() *
                                   (rise_K[static_cast<std::size_t>(ed.i)] - rise_K[static_cast<std::size_t>(ed.j)]));
                 }));
      data_array(os, "Float64", "H_W_per_K", n + e,
                 edge_value([](const NetworkEdge& ed) { return ed.H.total_W_per_K(); }));
      data_array(os, "Float64", "H_contact_W_per_K", n + e,
                 edge_value([](const NetworkEdge& ed) { return ed.H.contact_W_per_K; }));
      data_array(os, "Float64", "H_gas_W_per_K", n + e,
                 edge_value([](const NetworkEdge& ed) { return ed.H.gas_W_per_K; }));
      data_array(os, "Float64", "H_liquid_W_per_K", n + e,
                 edge_value([](const NetworkEdge& ed) { return ed.H.liquid_W_per_K; }));
      os << "      </CellData>\n";
    }
    os << "      <Points>\n"
       << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t v = 0; v < n; ++v) {
      const auto& p = particles[particle_of(v)].position_m;
      os << num(p[0]) << ' ' << num(p[1]) << ' ' << num(p[2]) << '\n';
    }
    os << "        </DataArray>\n"
       << "      </Points>\n"
       << "      <Cells>\n";
    data_array(os, "Int64", "connectivity", n + e, [&](std::ostream& o, std::size_t c) {
      if (c < n)
        o << c;
      else
        o << net.edges[c - n].i << ' ' << net.edges[c - n].j;
    });
    data_array(os, "Int64", "offsets", n + e,
               [&](std::ostream& o, std::size_t c) { o << (c < n ? c + 1 : n + 2 * (c - n + 1)); });
    data_array(os, "UInt8", "types", n + e,
               [&](std::ostream& o, std::size_t c) { o << (c < n ? 1 : 3); });  // VTK_VERTEX, VTK_LINE
    os << "      </Cells>\n"
       << "    </Piece>\n"
       << "  </UnstructuredGrid>\n"
       << "</VTKFile>\n";
  });
}

}  // namespace tpdnet
