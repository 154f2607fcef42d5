// The measured beds of data/validation: the shipped file reads, agrees with the project's gas data,
// and bad rows are errors naming the file, the line and the column.
#include <gtest/gtest.h>

#include "apps/measurements.hpp"
#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/materials.hpp"

namespace tpdnet::test {
namespace {

TEST(ValidationData, ShippedRowsAgreeWithTheGasData) {
  const auto rows = read_measurements(std::filesystem::path(TPDNET_SOURCE_DIR) / "data/validation/measurements.csv");
  ASSERT_EQ(rows.size(), 14u);  // Yagi & Kunii 1957, Table 3 (the subset transcribed)
  const MaterialLibrary lib = MaterialLibrary::builtin();
  int extrapolated = 0;
  for (const auto& m : rows) {
    EXPECT_NE(m.source.find("Yagi & Kunii"), std::string::npos) << m.id;
    EXPECT_NE(m.source.find("pymrm-gallery"), std::string::npos) << m.id;
    // k_eff = (k_e/k_g) k_g(T) with the library's own gas table (6 significant digits in the file).
    const double k_g = lib.gas(m.fluid).conductivity_W_per_mK.at(m.temperature_K, m.fluid);
    EXPECT_NEAR(m.k_eff_measured_W_per_mK, m.k_e_over_k_g_measured * k_g, 1e-5 * m.k_eff_measured_W_per_mK) << m.id;
    EXPECT_EQ(m.pressure_Pa, 101325.0);
    extrapolated += m.extrapolated;
  }
  EXPECT_EQ(extrapolated, 7);  // the rows Yagi & Kunii dagger as extrapolated to zero flow
  EXPECT_EQ(rows[8].id, "yk1957-09");
  EXPECT_EQ(rows[8].solid, "Sand");
  EXPECT_EQ(rows[8].shape, "sand");
  ASSERT_TRUE(rows[8].diameter_m.has_value());
  EXPECT_NEAR(*rows[8].diameter_m, 0.64e-3, 1e-12);
  EXPECT_FALSE(rows[0].diameter_m.has_value());  // not printed
}

TEST(ValidationData, BadRowsNameFileLineAndColumn) {
  TempDir dir;
  const std::string header =
      "id,source,how,solid,k_s_W_per_mK,fluid,temperature_K,pressure_Pa,saturation,diameter_m,porosity,shape,"
      "extrapolated,estimated,k_e_over_k_g_measured,k_eff_measured_W_per_mK\n";
  const std::string good = "a,paper,table value,glass,1.0,air,300,101325,0,0.003,0.4,sphere,0,,5.0,0.131\n";
  auto message = [&](const std::string& body) {
    const auto path = dir.write("m.csv", header + body);
    try {
      read_measurements(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(good), "no error");
  struct Case {
    std::string row, expect;
  };
  for (const Case& c :
       {Case{"b,paper,table value,glass,1.0,air,300,101325,0,0.003,1.2,sphere,0,,5.0,0.131\n", "m.csv:3: porosity"},
        Case{"b,paper,guessed,glass,1.0,air,300,101325,0,0.003,0.4,sphere,0,,5.0,0.131\n", "m.csv:3: how"},
        Case{"a,paper,table value,glass,1.0,air,300,101325,0,0.003,0.4,sphere,0,,5.0,0.131\n",
             "m.csv:3: id \"a\" appears twice"},
        Case{"b,paper,table value,glass,hot,air,300,101325,0,0.003,0.4,sphere,0,,5.0,0.131\n", "m.csv:3: k_s_W_per_mK"},
        Case{"b,paper,table value,glass,1.0,air,300,101325,0,0.003,0.4,sphere,2,,5.0,0.131\n", "m.csv:3: extrapolated"},
        Case{"b,paper,table value,glass,1.0,air,300\n", "m.csv:3: expected 16 fields"},
        Case{"b,,table value,glass,1.0,air,300,101325,0,0.003,0.4,sphere,0,,5.0,0.131\n", "m.csv:3: source is empty"}})
    EXPECT_NE(message(good + c.row).find(c.expect), std::string::npos) << message(good + c.row);
  const auto no_rows = dir.write("empty.csv", header);
  EXPECT_THROW(read_measurements(no_rows), Error);
}

}  // namespace
}  // namespace tpdnet::test
