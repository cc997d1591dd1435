#include "aerolpv/tables/table.h"

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/tables/table_csv.h"

namespace aerolpv {
namespace {

Table2D small_2d() {
  // z = 1 + 2 r + 3 c + r c on r in {0, 1, 3}, c in {10, 20}: bilinear is exact
  // for this function (it is bilinear), so any interior point is known.
  std::vector<double> v;
  for (double r : {0.0, 1.0, 3.0})
    for (double c : {10.0, 20.0}) v.push_back(1 + 2 * r + 3 * c + r * c);
  return Table2D("t", Axis{"r", {0, 1, 3}}, Axis{"c", {10, 20}}, v);
}

TEST(TableLookup, OneDimensionalExactAtAndBetweenBreakpoints) {
  const Table1D t("t", Axis{"x", {0.0, 1.0, 4.0}}, {2.0, 4.0, -2.0});
  EXPECT_DOUBLE_EQ(t(0.0), 2.0);
  EXPECT_DOUBLE_EQ(t(1.0), 4.0);
  EXPECT_DOUBLE_EQ(t(4.0), -2.0);
  EXPECT_DOUBLE_EQ(t(0.25), 2.5);
  EXPECT_DOUBLE_EQ(t(2.5), 1.0);
}

TEST(TableLookup, ClampsAtTheEndsAndCountsIt) {
  const Table1D t("named", Axis{"x", {0.0, 1.0}}, {2.0, 4.0});
  LookupCounter counter;
  EXPECT_DOUBLE_EQ(t(-5.0, &counter), 2.0);
  EXPECT_DOUBLE_EQ(t(7.0, &counter), 4.0);
  EXPECT_DOUBLE_EQ(t(0.5, &counter), 3.0);
  EXPECT_EQ(counter.clamped, 2);
  EXPECT_EQ(counter.first_table, "named");
}

TEST(TableLookup, BilinearReproducesABilinearFunction) {
  const Table2D t = small_2d();
  for (double r : {0.0, 0.3, 1.0, 2.2, 3.0})
    for (double c : {10.0, 13.0, 20.0}) EXPECT_NEAR(t(r, c), 1 + 2 * r + 3 * c + r * c, 1e-12);
  LookupCounter counter;
  EXPECT_NEAR(t(5.0, 25.0, &counter), t(3.0, 20.0), 1e-12);
  EXPECT_EQ(counter.clamped, 1);
}

TEST(TableLookup, AutoDiffGivesTheSegmentSlope) {
  const Table2D t = small_2d();
  AutoDiffXd r = make_variable<AutoDiffXd>(2.0, 2, 0);
  AutoDiffXd c = make_variable<AutoDiffXd>(12.0, 2, 1);
  const AutoDiffXd z = t(r, c);
  EXPECT_NEAR(z.derivatives()(0), 2 + 12.0, 1e-12);  // dz/dr = 2 + c
  EXPECT_NEAR(z.derivatives()(1), 3 + 2.0, 1e-12);   // dz/dc = 3 + r
  // Clamped: zero derivative.
  AutoDiffXd rc = make_variable<AutoDiffXd>(9.0, 1, 0);
  EXPECT_EQ(t(rc, AutoDiffXd(12.0)).derivatives()(0), 0.0);
}

TEST(TableCsv, ParsesTwoDimensionalTableWithComments) {
  const char* text =
      "# source: test\n# units\nalpha_w_deg\\mach,0.3,0.8\n-5,-0.47,-0.38\n5,0.41,0.61\n";
  const Table2D t = parse_table2d_csv(text, "mem.csv", "cl", "alpha_w_deg", "mach");
  EXPECT_NEAR(t(0.0, 0.55), 0.5 * (-0.47 + 0.41) * 0.5 + 0.5 * (-0.38 + 0.61) * 0.5, 1e-15);
}

void expect_data_error(const std::string& text, const std::string& fragment) {
  try {
    parse_table2d_csv(text, "bad.csv", "t", "alpha_w_deg", "mach");
    FAIL() << "no error for: " << text;
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "message '" << e.what() << "' lacks '" << fragment << "'";
  }
}

TEST(TableCsv, RejectsBadFilesNamingFileAndLine) {
  expect_data_error("", "bad.csv: no header");
  expect_data_error("alpha_deg\\mach,0.3\n1,2\n", "bad.csv:1: header");  // wrong unit
  expect_data_error("alpha_w_deg\\mach,0.3,0.8\n1,2\n", "bad.csv:2: expected 3 cells");
  expect_data_error("alpha_w_deg\\mach,0.3,0.8\n1,2,x\n", "bad.csv:2: 'x' is not a number");
  expect_data_error("alpha_w_deg\\mach,0.3,0.8\n1,2,nan\n", "bad.csv:2: 'nan' is not a finite");
  expect_data_error("alpha_w_deg\\mach,0.3,0.8\n1,2,3\n1,2,3\n", "bad.csv:3: alpha_w_deg breakpoints must increase");
  expect_data_error("alpha_w_deg\\mach,0.8,0.3\n1,2,3\n", "bad.csv:1: mach breakpoints must increase");
  expect_data_error("# only comments\n", "no header");
  expect_data_error("alpha_w_deg\\mach,0.3,0.8\n", "header but no data");
  EXPECT_THROW(read_table2d_csv("/nonexistent/x.csv", "t", "a", "b"), DataError);
}

TEST(TableCsv, OneDimensionalHeaderIsChecked) {
  EXPECT_NO_THROW(parse_table1d_csv("mach,value\n0,1\n1,2\n", "m.csv", "t", "mach"));
  EXPECT_THROW(parse_table1d_csv("mach_deg,value\n0,1\n", "m.csv", "t", "mach"), DataError);
  EXPECT_THROW(parse_table1d_csv("mach,value\n0,1,3\n", "m.csv", "t", "mach"), DataError);
}

}  // namespace
}  // namespace aerolpv
