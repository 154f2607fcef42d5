// Reading data/validation/measurements.csv.
#include "apps/measurements.hpp"

#include <cmath>
#include <set>

#include "base/csv.hpp"
#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

std::vector<Measurement> read_measurements(const std::filesystem::path& path) {
  detail::CsvReader csv(path);
  const std::vector<std::string> columns{"id",
                                         "source",
                                         "how",
                                         "solid",
                                         "k_s_W_per_mK",
                                         "fluid",
                                         "temperature_K",
                                         "pressure_Pa",
                                         "saturation",
                                         "diameter_m",
                                         "porosity",
                                         "shape",
                                         "extrapolated",
                                         "estimated",
                                         "k_e_over_k_g_measured",
                                         "k_eff_measured_W_per_mK",
                                         "yagi_kunii_model_k_e_over_k_g"};
  csv.reject_unknown_columns(columns);
  std::vector<int> col;
  for (std::size_t k = 0; k + 1 < columns.size(); ++k) col.push_back(csv.required_column(columns[k]));
  auto at = [&](int c) -> std::string_view {
    const auto& f = csv.fields();
    if (static_cast<std::size_t>(c) >= f.size())
      throw Error(csv.where(), "the row has " + std::to_string(f.size()) + " fields, fewer than the header");
    return f[static_cast<std::size_t>(c)];
  };
  auto text = [&](std::size_t k, bool required) {
    const std::string s(at(col[k]));
    if (required && s.empty()) throw Error(csv.where(), columns[k] + " is empty");
    return s;
  };
  auto number = [&](std::size_t k, double lo, double hi, bool lo_open) {
    at(col[k]);
    const double x = csv.number(col[k], columns[k]);
    const bool ok = std::isfinite(x) && (lo_open ? x > lo : x >= lo) && x <= hi;
    if (!ok)
      throw Error(csv.where(), columns[k] + " = " + detail::format_number(x, "%g") + " lies outside " +
                                   (lo_open ? "(" : "[") + detail::format_number(lo, "%g") + ", " +
                                   detail::format_number(hi, "%g") + "]");
    return x;
  };
  std::vector<Measurement> out;
  std::set<std::string> ids;
  while (csv.next()) {
    Measurement m;
    m.line = csv.where();
    m.id = text(0, true);
    if (!ids.insert(m.id).second) throw Error(csv.where(), "id \"" + m.id + "\" appears twice");
    m.source = text(1, true);
    m.how = text(2, true);
    if (m.how != "table value" && m.how != "stated in text" && m.how != "digitized")
      throw Error(csv.where(), "how = \"" + m.how + "\": expected table value, stated in text or digitized");
    m.solid = text(3, true);
    m.solid_W_per_mK = number(4, 0.0, 1e4, true);
    m.fluid = text(5, true);
    m.temperature_K = number(6, 0.0, 5000.0, true);
    m.pressure_Pa = number(7, 0.0, 1e9, false);
    m.saturation = number(8, 0.0, 1.0, false);
    if (!at(col[9]).empty()) m.diameter_m = number(9, 0.0, 1.0, true);
    m.porosity = number(10, 0.0, 1.0, true);
    if (m.porosity >= 1.0) throw Error(csv.where(), "porosity must be below 1");
    m.shape = text(11, true);
    const std::string& e = text(12, true);
    if (e != "0" && e != "1") throw Error(csv.where(), "extrapolated = \"" + e + "\": expected 0 or 1");
    m.extrapolated = e == "1";
    m.estimated = text(13, false);
    m.k_e_over_k_g_measured = number(14, 0.0, 1e5, true);
    m.k_eff_measured_W_per_mK = number(15, 0.0, 1e5, true);
    out.push_back(std::move(m));
  }
  if (out.empty()) throw Error(path.string(), "no measured rows");
  return out;
}

}  // namespace tpdnet
