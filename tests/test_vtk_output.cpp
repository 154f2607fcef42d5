// The steady field as VTK (write_vtu with the network's edges; `tpdnet run --vtk`): the file holds the
// network's temperatures and edges, and the heat its edges carry balances at every free particle and
// sums to the run's heat flow.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "cli_support.hpp"
#include "test_support.hpp"
#include "tpdnet/output/vtk_output.hpp"

namespace tpdnet::test {
namespace {

// The values of the DataArray called `name` (the points' array has no name: "").
std::vector<double> array_of(const std::string& vtu, const std::string& name, std::size_t& found) {
  const std::string key = name.empty() ? "NumberOfComponents=\"3\"" : "Name=\"" + name + "\"";
  const auto at = vtu.find(key);
  found = at;
  if (at == std::string::npos) return {};
  const auto begin = vtu.find('>', at) + 1, end = vtu.find("</DataArray>", begin);
  std::istringstream in(vtu.substr(begin, end - begin));
  std::vector<double> out;
  for (double x; in >> x;) out.push_back(x);
  return out;
}

TEST(VtkOutput, SteadyFieldWithEdgesBalancesTheHeat) {
  const RunResult r = run_scene(default_scene(), MaterialLibrary::builtin());
  ASSERT_TRUE(r.ok()) << r.failure();
  TempDir dir;
  write_vtu(r, r.steady.rise_K, dir.path() / "bed.vtu", true);
  const std::string vtu = slurp(dir.path() / "bed.vtu");
  std::string why;
  ASSERT_TRUE(well_formed(vtu, why)) << why;
  const std::size_t n = r.network.node_count(), e = r.network.edges.size();
  ASSERT_GT(e, n);
  std::map<std::string, std::vector<double>> a;
  for (const char* name :
       {"temperature_K", "radius_m", "role", "particle", "kind", "heat_W", "H_W_per_K", "H_contact_W_per_K",
        "H_gas_W_per_K", "H_liquid_W_per_K", "connectivity", "offsets", "types", ""}) {
    std::size_t found = 0;
    a[name] = array_of(vtu, name, found);
    ASSERT_NE(found, std::string::npos) << name;
  }
  EXPECT_NE(vtu.find("NumberOfCells=\"" + std::to_string(n + e) + "\""), std::string::npos);
  ASSERT_EQ(a["temperature_K"].size(), n);
  ASSERT_EQ(a[""].size(), 3 * n);
  ASSERT_EQ(a["heat_W"].size(), n + e);
  ASSERT_EQ(a["connectivity"].size(), n + 2 * e);
  ASSERT_EQ(a["offsets"].back(), static_cast<double>(n + 2 * e));
  for (std::size_t v = 0; v < n; ++v) {
    EXPECT_NEAR(a["temperature_K"][v], r.network.cold_K + r.steady.rise_K[v], 1e-9);
    const auto role = r.network.role[v];
    EXPECT_EQ(a["role"][v], role == NodeRole::hot ? 1.0 : role == NodeRole::cold ? 2.0 : 0.0);
    EXPECT_EQ(a["types"][v], 1.0);  // vertex
  }
  // Each line joins the two nodes of its edge; the heat it carries, signed by the temperatures read from
  // the file, balances at every free node and sums over the hot set's edges to the run's heat flow.
  std::vector<double> net_W(n, 0.0), scale_W(n, 0.0);
  double hot_out_W = 0.0;
  for (std::size_t k = 0; k < e; ++k) {
    const std::size_t c = n + k;
    EXPECT_EQ(a["types"][c], 3.0);  // line
    EXPECT_EQ(a["kind"][c], 1.0);
    const auto i = static_cast<std::size_t>(a["connectivity"][n + 2 * k]),
               j = static_cast<std::size_t>(a["connectivity"][n + 2 * k + 1]);
    ASSERT_EQ(i, static_cast<std::size_t>(r.network.edges[k].i));
    ASSERT_EQ(j, static_cast<std::size_t>(r.network.edges[k].j));
    EXPECT_NEAR(a["H_W_per_K"][c], a["H_contact_W_per_K"][c] + a["H_gas_W_per_K"][c] + a["H_liquid_W_per_K"][c],
                1e-9 * a["H_W_per_K"][c]);
    const double from_i_W = std::copysign(a["heat_W"][c], a["temperature_K"][i] - a["temperature_K"][j]);
    EXPECT_NEAR(a["heat_W"][c], a["H_W_per_K"][c] * std::abs(a["temperature_K"][i] - a["temperature_K"][j]),
                1e-8 * a["H_W_per_K"][c] * 10.0);
    net_W[i] -= from_i_W, net_W[j] += from_i_W;
    scale_W[i] += a["heat_W"][c], scale_W[j] += a["heat_W"][c];
    const bool hot_i = r.network.role[i] == NodeRole::hot, hot_j = r.network.role[j] == NodeRole::hot;
    if (hot_i != hot_j) hot_out_W += hot_i ? from_i_W : -from_i_W;
  }
  for (std::size_t v = 0; v < n; ++v) {
    if (r.network.role[v] == NodeRole::free) {
      EXPECT_NEAR(net_W[v], 0.0, 1e-7 * scale_W[v]) << "node " << v;
    }
  }
  EXPECT_NEAR(hot_out_W / r.keff.heat_flow_W, 1.0, 1e-7);
  for (std::size_t c = 0; c < n; ++c) EXPECT_EQ(a["heat_W"][c], 0.0);  // particle cells
}

TEST(VtkOutput, RunWritesItOnlyWhenTheRunSucceeds) {
  TempDir dir;
  const auto vtu = dir.path() / "bed.vtu";
  const Outcome ok = run_cli("run -q --vtk " + vtu.string(), dir.path() / "err");
  ASSERT_EQ(ok.exit_code, 0) << slurp(dir.path() / "err");
  std::string why;
  EXPECT_TRUE(well_formed(slurp(vtu), why)) << why;
  // A scene that fails leaves no file behind.
  const auto bad = dir.write("bad.toml", "[packing]\nsource = \"lattice\"\n");
  const auto none = dir.path() / "none.vtu";
  const Outcome failed = run_cli("run -q --vtk " + none.string() + " " + bad.string(), dir.path() / "err");
  EXPECT_NE(failed.exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(none));
}

}  // namespace
}  // namespace tpdnet::test
