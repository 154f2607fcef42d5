// The figure set from the shipped packings: every figure's CSV has the expected shape and the physical
// trends of the seed (sections 3.1-3.2); the report links every PNG.
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "apps/figures.hpp"
#include "base/csv.hpp"
#include "test_support.hpp"

using namespace tpdnet;

namespace {

struct Table {
  std::vector<std::map<std::string, std::string>> rows;
  double num(std::size_t r, const std::string& c) const { return std::stod(rows.at(r).at(c)); }
};

Table read_table(const std::filesystem::path& p) {
  detail::CsvReader csv(p);
  std::ifstream in(p);
  std::string header;
  while (std::getline(in, header) && !header.empty() && header[0] == '#') {
  }
  const auto names = detail::split_csv_line(header);
  Table t;
  while (csv.next()) {
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < names.size(); ++k) row[names[k]] = csv.fields()[k];
    t.rows.push_back(row);
  }
  return t;
}

// (x, y) of the rows whose `key` column equals `value`, in file order.
std::vector<std::pair<double, double>> series(const Table& t, const std::string& key, const std::string& value,
                                              const std::string& x, const std::string& y) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (t.rows[r].at(key) == value) out.emplace_back(t.num(r, x), t.num(r, y));
  return out;
}

// Pressure at which k_eff is halfway between its 1 Pa and 1 atm values (log interpolation).
double half_rise_pressure(const std::vector<std::pair<double, double>>& s) {
  const double half = 0.5 * (s.front().second + s.back().second);
  for (std::size_t k = 1; k < s.size(); ++k)
    if (s[k].second >= half) {
      const double f = (half - s[k - 1].second) / (s[k].second - s[k - 1].second);
      return std::exp(std::log(s[k - 1].first) + f * (std::log(s[k].first) - std::log(s[k - 1].first)));
    }
  return s.back().first;
}

class FigureSet : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir();
    FigureOptions o;
    o.out_dir = dir_->path() / "figs";
    o.data_dir = std::filesystem::path(TPDNET_SOURCE_DIR) / "data";
    o.settle_missing = false;  // a test never writes into the source tree
    summary_ = make_figures(o, MaterialLibrary::builtin());
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::filesystem::path out(const std::string& name) { return dir_->path() / "figs" / name; }
  static test::TempDir* dir_;
  static FigureSummary summary_;
};
test::TempDir* FigureSet::dir_ = nullptr;
FigureSummary FigureSet::summary_;

}  // namespace

TEST_F(FigureSet, EveryFigureHasItsPngAndTheReportLinksThem) {
  std::ifstream in(out("report.md"));
  const std::string report((std::istreambuf_iterator<char>(in)), {});
  for (const char* png : {"fig4_temperature_2d.png", "fig4_temperature_3d_slice.png", "fig5_pressure_2d.png",
                          "fig6_pressure_3d.png", "fig7_saturation_3d.png", "fig8_load_2d.png", "fig9_fractions_2d.png",
                          "models_bed_3d.png", "models_pressure_3d.png", "validation/fig10_validation.png"}) {
    EXPECT_GT(std::filesystem::file_size(out(png)), 5000u) << png;
    EXPECT_NE(report.find(png), std::string::npos) << png;
  }
}

TEST_F(FigureSet, ModelsFigureHasEveryGasModelAndTheBounds) {
  const Table t = read_table(out("models_bed_3d.csv"));
  for (const char* model : {"vargas2002", "voronoi_core", "gap_integral", "batchelor_obrien", "zbs", "hadley",
                            "hashin_shtrikman_lower", "hashin_shtrikman_upper"}) {
    const auto s = series(t, "model", model, "k_s_over_k_f", "k_eff_over_k_f");
    ASSERT_EQ(s.size(), 9u) << model;
    EXPECT_EQ(s.front().first, 1.5);
    EXPECT_EQ(s.back().first, 1e4);
  }
  // The seed's model sits above the upper bound at small k_s/k_f (the reason for the others).
  const auto seed = series(t, "model", "vargas2002", "k_s_over_k_f", "k_eff_over_k_f");
  const auto upper = series(t, "model", "hashin_shtrikman_upper", "k_s_over_k_f", "k_eff_over_k_f");
  EXPECT_GT(seed.front().second, upper.front().second);
}

TEST_F(FigureSet, PressureRaisesKeffAndHeliumStaysRarefiedLonger) {
  const Table t = read_table(out("fig5_pressure_2d.csv"));
  ASSERT_EQ(t.rows.size(), 3u * 13u);
  std::map<std::string, double> half;
  for (const char* gas : {"air", "co2", "helium"}) {
    const auto s = series(t, "gas", gas, "pressure_Pa", "k_eff_W_per_mK");
    ASSERT_EQ(s.size(), 13u);
    for (std::size_t k = 1; k < s.size(); ++k)
      EXPECT_GE(s[k].second, s[k - 1].second * (1 - 1e-10)) << gas;  // k_eff converged to ~1e-12
    EXPECT_GT(s.back().second, 1.5 * s.front().second) << gas;       // the gas matters at 1 atm
    half[gas] = half_rise_pressure(s);
  }
  // Seed 3.1.1: helium's longer mean free path moves its transition to higher pressure.
  EXPECT_GT(half["helium"], 2.0 * half["air"]);
  // Saturation: air's rise over the last decade is a small part of its total rise.
  const auto a = series(t, "gas", "air", "pressure_Pa", "k_eff_W_per_mK");
  EXPECT_LT(a.back().second - a[a.size() - 3].second, 0.25 * (a.back().second - a.front().second));
}

TEST_F(FigureSet, ThreeDimensionalPressureSeriesAtEachLoad) {
  const Table t = read_table(out("fig6_pressure_3d.csv"));
  ASSERT_EQ(t.rows.size(), 3u * 11u);
  std::vector<double> at_1atm;
  for (const char* kg : {"2", "10", "50"}) {
    const auto s = series(t, "load_kg", kg, "pressure_Pa", "k_eff_W_per_mK");
    ASSERT_EQ(s.size(), 11u);
    for (std::size_t k = 1; k < s.size(); ++k) EXPECT_GE(s[k].second, s[k - 1].second * (1 - 1e-10));
    at_1atm.push_back(s.back().second);
  }
  EXPECT_LT(at_1atm[0], at_1atm[1]);  // a heavier load, larger contacts
  EXPECT_LT(at_1atm[1], at_1atm[2]);
}

TEST_F(FigureSet, TheDefaultModelsAgainstPressureOnTheThreeDimensionalBed) {
  const Table t = read_table(out("models_pressure_3d.csv"));
  ASSERT_EQ(t.rows.size(), 2u * 13u);
  std::map<std::string, double> half;
  for (const char* model : {"vargas2002", "radical_face"}) {
    const auto s = series(t, "model", model, "pressure_Pa", "k_eff_W_per_mK");
    ASSERT_EQ(s.size(), 13u);
    for (std::size_t k = 1; k < s.size(); ++k) EXPECT_GE(s[k].second, s[k - 1].second * (1 - 1e-10)) << model;
    half[model] = half_rise_pressure(s);
  }
  half["zbs"] = half_rise_pressure(series(t, "model", "radical_face", "pressure_Pa", "zbs_W_per_mK"));
  // radical_face's half-rise lies nearer ZBS's (an independent correlation with the Smoluchowski jump) than
  // the seed's lens does (measured from 0.1 Pa to 1 atm: 40, 200, 350 Pa); the resolved reference's lies near
  // 435 Pa (docs/resolve.md).
  EXPECT_LT(std::abs(std::log(half["radical_face"] / half["zbs"])),
            std::abs(std::log(half["vargas2002"] / half["zbs"])));
  // At 1 atm, the last point of the sweep, radical_face against the stored resolved value (its estimate 2.6%, a
  // guess: the levels are not asymptotic; measured -0.9%), and the seed's lens further off (measured -21%).
  const auto radical_face = series(t, "model", "radical_face", "pressure_Pa", "k_eff_W_per_mK");
  const auto vargas = series(t, "model", "vargas2002", "pressure_Pa", "k_eff_W_per_mK");
  const Table resolved =
      read_table(std::filesystem::path(TPDNET_SOURCE_DIR) / "data" / "reference" / "resolved_pressure_3d.csv");
  std::vector<std::pair<double, double>> reference;
  for (std::size_t r = 0; r < resolved.rows.size(); ++r)
    reference.emplace_back(resolved.num(r, "pressure_Pa"), resolved.num(r, "k_eff_W_per_mK"));
  ASSERT_FALSE(reference.empty());
  ASSERT_NEAR(reference.back().first, radical_face.back().first, 1e-6);
  EXPECT_NEAR(radical_face.back().second / reference.back().second, 1.0, 0.03);
  EXPECT_GT(std::abs(vargas.back().second / reference.back().second - 1.0),
            std::abs(radical_face.back().second / reference.back().second - 1.0));
}

TEST_F(FigureSet, LiquidRaisesKeffSteeplyAtLowSaturation) {
  const Table t = read_table(out("fig7_saturation_3d.csv"));
  ASSERT_EQ(t.rows.size(), 6u * 12u);
  for (const char* solid : {"ss304", "glass"}) {
    std::vector<std::pair<double, double>> s;
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (t.rows[r].at("solid") == solid && t.rows[r].at("liquid") == "water")
        s.emplace_back(t.num(r, "saturation"), t.num(r, "k_eff_W_per_mK"));
    ASSERT_EQ(s.size(), 12u);
    for (std::size_t k = 1; k < s.size(); ++k) {
      EXPECT_GT(s[k].first, s[k - 1].first);
      EXPECT_GT(s[k].second, s[k - 1].second) << solid;
    }
    // Seed 3.2.1: steep at first, then slower: the slope over the first three points exceeds the last three's.
    const double early = (s[2].second - s[0].second) / (s[2].first - s[0].first);
    const double late = (s[11].second - s[9].second) / (s[11].first - s[9].first);
    EXPECT_GT(early, 2.0 * late) << solid;
  }
}

TEST_F(FigureSet, LoadRaisesKeffWithDiminishingGainsAndTheContactShareGrows) {
  const Table t = read_table(out("fig8_load_2d.csv"));
  const auto& loads = figure_loads_2d_kg();
  ASSERT_EQ(t.rows.size(), 2u * 3u * loads.size());
  for (const char* dir : {"parallel", "perpendicular"})
    for (const char* fluid : {"vacuum", "air 1 atm"}) {
      std::vector<std::pair<double, double>> s;
      for (std::size_t r = 0; r < t.rows.size(); ++r)
        if (t.rows[r].at("direction") == dir && t.rows[r].at("fluid") == fluid)
          s.emplace_back(t.num(r, "load_kg"), t.num(r, "k_eff_W_per_mK"));
      ASSERT_EQ(s.size(), loads.size());
      for (std::size_t k = 1; k < s.size(); ++k) EXPECT_GT(s[k].second, s[k - 1].second) << dir << " " << fluid;
      // The gain per kg falls: the rise saturates.
      const std::size_t n = s.size();
      const double first = (s[1].second - s[0].second) / (s[1].first - s[0].first);
      const double last = (s[n - 1].second - s[n - 2].second) / (s[n - 1].first - s[n - 2].first);
      EXPECT_LT(last, first) << dir << " " << fluid;
    }
  // Fig. 9: in air the contacts carry a growing share as the load rises.
  std::vector<double> contact;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (t.rows[r].at("direction") == "parallel" && t.rows[r].at("fluid") == "air 1 atm")
      contact.push_back(t.num(r, "contact"));
  for (std::size_t k = 1; k < contact.size(); ++k) EXPECT_GT(contact[k], contact[k - 1]);
  // In vacuum all the heat goes through the contacts.
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (t.rows[r].at("fluid") == "vacuum") {
      EXPECT_DOUBLE_EQ(t.num(r, "contact"), 1.0);
    }
}
