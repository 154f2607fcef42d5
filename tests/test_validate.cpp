// tpdnet validate end to end on one small row: a cached bed (a cylinder cut from a simple cubic lattice,
// so no DEM runs here), every gas model, ZBS and Hadley at the row's porosity, the CSV, the figure and
// the report; a row whose gas lacks data is listed as not built, with the reason.
#include <gtest/gtest.h>

#include <fstream>

#include "apps/validate.hpp"
#include "base/csv.hpp"
#include "test_support.hpp"
#include "tpdnet/geometry/porosity.hpp"
#include "tpdnet/network/contacts.hpp"
#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/physics/correlations.hpp"

namespace tpdnet::test {
namespace {

TEST(Validate, OneRowEndToEnd) {
  TempDir dir;
  const auto data = dir.path() / "data";
  std::filesystem::create_directories(data / "validation");
  std::filesystem::create_directories(data / "packings" / "validation");
  // The cached bed: spheres of radius 3 mm on a simple cubic lattice, those within 4.5 spacings of the axis.
  Packing bed;
  bed.material_names = {"ss304"};
  const double r = 3e-3;
  for (int i = -5; i <= 5; ++i)
    for (int j = -5; j <= 5; ++j)
      for (int k = 0; k < 14; ++k)
        if (i * i + j * j <= 20) bed.particles.push_back({{2 * r * i, 2 * r * j, 2 * r * k}, r, 0});
  std::vector<ContactForce> forces;
  for (const auto& c : find_touching_pairs(bed, 1e-6)) forces.push_back({c.i, c.j, 1.0});
  const Box box = sphere_bounding_box(bed);
  double r_out = 0.0;
  for (const auto& p : bed.particles) r_out = std::max(r_out, std::hypot(p.position_m[0], p.position_m[1]) + r);
  const double core = cylinder_core_porosity(bed, {0.0, 0.0, 0.0}, r_out - 4 * r, box.lo[2] + 4 * r, box.hi[2] - 4 * r);
  char e[16];
  std::snprintf(e, sizeof e, "%.3f", core);
  const std::string stem = (data / "packings" / "validation" / ("coaxial3d_n2000_e" + std::string(e))).string();
  write_packing_csv(bed, stem + ".csv");
  write_contact_forces_csv(forces, stem + ".contacts.csv");
  std::ofstream(data / "validation" / "measurements.csv")
      << "id,source,how,solid,k_s_W_per_mK,fluid,temperature_K,pressure_Pa,saturation,diameter_m,porosity,shape,"
         "extrapolated,estimated,k_e_over_k_g_measured,k_eff_measured_W_per_mK\n"
      << "row-air,test,table value,beads,1.0,air,300,101325,0,0.003," << e << ",sphere,0,,6.0,0.1572\n"
      << "row-h2,test,table value,beads,1.0,hydrogen,300,101325,0,0.003," << e << ",sphere,0,,2.0,0.3738\n";
  ValidateOptions o;
  o.data_dir = data;
  o.out_dir = dir.path() / "out";
  const ValidationSummary s = run_validation(o, MaterialLibrary::builtin());
  EXPECT_EQ(s.rows, 2u);
  EXPECT_EQ(s.rows_built, 1u);
  ASSERT_EQ(s.skipped.size(), 1u);
  EXPECT_NE(s.skipped[0].find("row-h2: no accommodation coefficient"), std::string::npos) << s.skipped[0];

  detail::CsvReader csv(o.out_dir / "validation.csv");
  std::vector<std::string> models;
  const int model = csv.required_column("model"), pred = csv.required_column("k_eff_predicted_W_per_mK"),
            meas = csv.required_column("k_eff_measured_W_per_mK"), ratio = csv.required_column("uniform_medium_ratio"),
            normalized = csv.required_column("k_eff_normalized_W_per_mK");
  std::map<std::string, double> predicted;
  std::vector<double> ratios;
  while (csv.next()) {
    models.emplace_back(csv.fields()[static_cast<std::size_t>(model)]);
    predicted[models.back()] = csv.number(pred, "predicted");
    EXPECT_EQ(csv.number(meas, "measured"), 0.1572);
    // Network models: k_eff over the uniform medium's ratio between the bed's isothermal sets, above 1 (whole
    // spheres held reach past R1 and R2); the correlations have no sets.
    const bool network = models.back() != "zbs" && models.back() != "hadley";
    const double r_um = csv.number(ratio, "ratio");
    if (network) {
      EXPECT_GT(r_um, 1.05) << models.back();
      ratios.push_back(r_um);
    } else {
      EXPECT_EQ(r_um, 1.0) << models.back();
    }
    EXPECT_NEAR(csv.number(normalized, "normalized") * r_um / predicted[models.back()], 1.0, 1e-12) << models.back();
  }
  // The ratio belongs to the bed and its sets, not to the model.
  for (double r_um : ratios) EXPECT_DOUBLE_EQ(r_um, ratios.front());
  std::vector<std::string> expected;
  for (const auto& m : conduction_model_names())
    if (make_conduction_model(m)->info().has_gas_path) expected.push_back(m);
  expected.push_back("zbs");
  expected.push_back("hadley");
  EXPECT_EQ(models, expected);
  for (const auto& [m, k] : predicted) EXPECT_GT(k, 0.0) << m;
  // The correlations at the row's porosity (air at 300 K: 0.0262 W/(m K), data/fluids.toml).
  EXPECT_NEAR(predicted["hadley"], *correlations::hadley_W_per_mK(1.0, 0.0262, std::stod(e)), 1e-12);
  std::ifstream in(o.out_dir / "report.md");
  const std::string report((std::istreambuf_iterator<char>(in)), {});
  for (const char* piece : {"mean abs log10", "row-air", "row-h2: no accommodation", "fig10_validation.png",
                            "network models normalized", "Best network model on the stagnant rows, normalized"})
    EXPECT_NE(report.find(piece), std::string::npos) << piece;
  EXPECT_GT(std::filesystem::file_size(o.out_dir / "fig10_validation.png"), 5000u);
  EXPECT_FALSE(std::filesystem::exists(o.out_dir / "work"));
}

}  // namespace
}  // namespace tpdnet::test
