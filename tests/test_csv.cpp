// CSV as spreadsheets and pandas write it (RFC 4180): quoted headers and fields, doubled quotes, commas
// and line breaks inside quotes, CRLF, a byte-order mark; the writers' quoting reads back as written; and
// malformed quoting is an error naming the line.
#include <gtest/gtest.h>

#include <fstream>

#include "apps/measurements.hpp"
#include "base/csv.hpp"
#include "test_support.hpp"
#include "tpdnet/bed/packing.hpp"

namespace {

using namespace tpdnet;
using namespace tpdnet::test;

TEST(Csv, QuotedHeaderBomAndCrlfAsSpreadsheetsWriteThem) {
  const std::string text =
      "\xEF\xBB\xBF\"x_m\",\"y_m\",\"z_m\",\"radius_m\",\"material\"\r\n"
      "0.0,0.0,0.0,1e-3,\"ss304\"\r\n"
      "2e-3,0,0,1e-3,ss304\r\n";
  const Packing p = read_packing_csv_text(text, "sheet.csv", "glass");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p.particles[1].position_m[0], 2e-3);
  EXPECT_EQ(p.material_of(0), "ss304");
}

TEST(Csv, QuotedFieldsHoldCommasQuotesAndLineBreaks) {
  detail::CsvReader csv(
      "id,source,value\n"
      "a,\"Yagi, S. and \"\"Kunii\"\"\nTable 3\",1.5\n"
      "# a comment line\n"
      "b,  \"padded\"  ,2\n"
      "c,,3\n",
      "rows.csv");
  ASSERT_TRUE(csv.next());
  EXPECT_EQ(csv.fields()[1], "Yagi, S. and \"Kunii\"\nTable 3");
  EXPECT_DOUBLE_EQ(csv.number(2, "value"), 1.5);
  ASSERT_TRUE(csv.next());
  EXPECT_EQ(csv.where(), "rows.csv:5");  // lines counted through the quoted line break and the comment
  EXPECT_EQ(csv.fields()[1], "padded");
  ASSERT_TRUE(csv.next());
  EXPECT_EQ(csv.fields()[1], "");
  EXPECT_FALSE(csv.next());
}

TEST(Csv, MalformedQuotingNamesTheLine) {
  auto message = [](const std::string& text) {
    try {
      detail::CsvReader csv(text, "bad.csv");
      while (csv.next()) {
      }
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("a,b\n1,\"open\n2,3\n"), "bad.csv:2: unterminated quoted field");
  EXPECT_EQ(message("a,b\n1,x\"y\n"), "no error");  // a quote inside an unquoted field is a character (as pandas)
  EXPECT_NE(message("a,b\n\"q\"x,1\n").find("bad.csv:2: text after the closing quote of field 1"), std::string::npos);
}

TEST(Csv, WrittenFieldsReadBackAsWritten) {
  const std::vector<std::string> values{"plain", "a,b", "say \"hi\"", "two\nlines", " padded ", "#x", ""};
  std::string text = "v\n";
  for (const auto& v : values) text += detail::csv_field(v) + "\n";
  detail::CsvReader csv(text, "round.csv");
  for (const auto& v : values) {
    if (v.empty()) break;  // an empty last line is a blank line, which CSV readers skip
    ASSERT_TRUE(csv.next()) << v;
    EXPECT_EQ(csv.fields()[0], v);
  }
}

TEST(Csv, MeasurementWhoseSourceHoldsACommaReads) {
  TempDir dir;
  std::ifstream in(std::string(TPDNET_SOURCE_DIR) + "/data/validation/measurements.csv");
  std::string line, text;
  int data_rows = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#' && line.rfind("id,", 0) != 0 && data_rows++ == 0) {
      // The first row's source, quoted with a comma and quotes in it.
      const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
      line = line.substr(0, c1 + 1) + detail::csv_field("Yagi, S. & Kunii, D. \"Table 3\"") + line.substr(c2);
    }
    text += line + "\n";
  }
  const auto path = dir.write("measurements.csv", text);
  const auto rows = read_measurements(path);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front().source, "Yagi, S. & Kunii, D. \"Table 3\"");
}

}  // namespace
