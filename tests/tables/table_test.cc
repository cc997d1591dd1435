// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/tables/table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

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

// The segment search (a branch-free count on short axes, a binary search on
// long ones) gives upper_bound's segment for every argument: at, between and
// beyond the breakpoints, on axes of 2 to 40 breakpoints.
TEST(TableLookup, SegmentSearchEqualsUpperBound) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(0.01, 3.0);
  for (int n = 2; n <= 40; ++n) {
    Axis axis{"x", {}};
    double b = -5.0;
    for (int k = 0; k < n; ++k) axis.breakpoints.push_back(b += step(rng));
    std::vector<double> xs = axis.breakpoints;
    std::uniform_real_distribution<double> anywhere(axis.lo() - 2.0, axis.hi() + 2.0);
    for (int k = 0; k < 200; ++k) xs.push_back(anywhere(rng));
    for (double x : xs) {
      const Axis::Segment s = axis.find(x);
      int expected = static_cast<int>(std::upper_bound(axis.breakpoints.begin(), axis.breakpoints.end(), x) -
                                      axis.breakpoints.begin()) - 1;
      expected = std::clamp(expected, 0, n - 2);
      EXPECT_EQ(s.index, expected) << "n " << n << " x " << x;
      EXPECT_EQ(s.below, x < axis.lo());
      EXPECT_EQ(s.above, x > axis.hi());
    }
  }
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


// ---------------------------------------------------------------- monotone cubic
// Reference values from scipy 1.10 (an independent implementation):
//   PchipInterpolator([0, 1, 2.5, 4, 6], [2, 4, 3, 3.5, 7])(x) and .derivative()(x)
// and, in 2-D, PchipInterpolator(r, PchipInterpolator(c, Z, axis=1)(cq))(rq)
// with Z below (central differences of that for the derivatives).

Table1D cubic_1d() { return Table1D("p", Axis{"x", {0.0, 1.0, 2.5, 4.0, 6.0}}, {2.0, 4.0, 3.0, 3.5, 7.0}); }

TEST(TableMonotoneCubic, OneDimensionalMatchesScipyPchip) {
  const Table1D t = cubic_1d();
  const std::vector<double> x{0.3, 1.0, 1.7, 2.5, 3.1, 4.9, 5.5};
  const std::vector<double> y{2.8828, 4.0, 3.5499259259259257, 3.0, 3.097889298892989, 4.565919115709014,
                              5.784112249604639};
  const std::vector<double> dy{2.734666666666667, 0.0, -0.9955555555555555, 0.0, 0.3064206642066421,
                               1.7456704665260943, 2.279149644175013};
  for (size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(t(x[i], nullptr, Interpolation::kMonotoneCubic), y[i], 1e-13) << "x = " << x[i];
    const AutoDiffXd xa = make_variable<AutoDiffXd>(x[i], 1, 0);
    EXPECT_NEAR(t(xa, nullptr, Interpolation::kMonotoneCubic).derivatives()(0), dy[i], 1e-12) << "x = " << x[i];
  }
}

TEST(TableMonotoneCubic, ExactAtTheDataHeldBeyondAndLinearDataStayLinear) {
  const Table1D t = cubic_1d();
  for (size_t i = 0; i < t.values().size(); ++i) {
    EXPECT_EQ(t(t.x_axis().breakpoints[i], nullptr, Interpolation::kMonotoneCubic), t.values()[i]);
  }
  LookupCounter counter;
  EXPECT_EQ(t(-3.0, &counter, Interpolation::kMonotoneCubic), 2.0);
  EXPECT_EQ(t(9.0, &counter, Interpolation::kMonotoneCubic), 7.0);
  EXPECT_EQ(counter.clamped, 2);
  EXPECT_EQ(t(make_variable<AutoDiffXd>(9.0, 1, 0), nullptr, Interpolation::kMonotoneCubic).derivatives()(0), 0.0);
  const Table1D lin("l", Axis{"x", {0.0, 1.0, 3.0, 3.5}}, {1.0, 3.0, 7.0, 8.0});  // y = 1 + 2x
  for (double x : {0.2, 1.5, 3.2}) EXPECT_NEAR(lin(x, nullptr, Interpolation::kMonotoneCubic), 1 + 2 * x, 1e-14);
}

TEST(TableMonotoneCubic, MonotoneDataGiveAMonotoneCurveWithAContinuousSlope) {
  // Steps that a natural cubic spline would overshoot.
  const Table1D t("m", Axis{"x", {0, 1, 2, 3, 4, 5}}, {0.0, 0.0, 0.0, 1.0, 1.0, 1.0});
  double last = -1.0;
  for (double x = 0.0; x <= 5.0; x += 0.01) {
    const double y = t(x, nullptr, Interpolation::kMonotoneCubic);
    EXPECT_GE(y, last - 1e-15);
    EXPECT_GE(y, 0.0);
    EXPECT_LE(y, 1.0 + 1e-15);  // rounding of the Hermite sum
    last = y;
  }
  // At each interior breakpoint the slopes of the two segments agree (C1),
  // where linear interpolation jumps.
  const Table1D c = cubic_1d();
  for (double b : {1.0, 2.5, 4.0}) {
    const double h = 1e-7;
    auto slope = [&](double x, Interpolation m) {
      return c(make_variable<AutoDiffXd>(x, 1, 0), nullptr, m).derivatives()(0);
    };
    EXPECT_NEAR(slope(b - h, Interpolation::kMonotoneCubic), slope(b + h, Interpolation::kMonotoneCubic), 1e-5);
    EXPECT_GT(std::abs(slope(b - h, Interpolation::kLinear) - slope(b + h, Interpolation::kLinear)), 0.3);
  }
}

Table2D cubic_2d() {
  const std::vector<double> r{0.0, 1.0, 3.0, 4.0};
  const std::vector<double> c{10.0, 20.0, 25.0, 40.0};
  std::vector<double> v;
  for (double ri : r)
    for (double ci : c) v.push_back(std::sin(0.3 * ri) + 0.01 * std::pow(ci, 1.5) + 0.1 * ri * std::cos(ci / 7));
  return Table2D("p2", Axis{"r", r}, Axis{"c", c}, v);
}

TEST(TableMonotoneCubic, TwoDimensionalIsTheTensorProductOfScipyPchip) {
  const Table2D t = cubic_2d();
  const std::vector<std::pair<double, double>> pts{{0.4, 12.0}, {2.2, 23.0}, {3.5, 33.0}, {1.0, 20.0}, {3.9, 11.0}};
  const std::vector<double> z{0.5330570868166868, 1.497249663039117, 2.6666562343011813, 1.0939657775390565,
                              1.292931428909849};
  const std::vector<double> dzdr{0.2812058045864596, 0.14518453761436234, 0.12136965565900937,
                                 0.17274760522045796, 0.13885837757410258};
  const std::vector<double> dzdc{0.04695146194055866, 0.07955942671333815, 0.1282026493854005,
                                 0.05814656700575682, 0.0031989417781375096};
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto [r, c] = pts[i];
    EXPECT_NEAR(t(r, c, nullptr, Interpolation::kMonotoneCubic), z[i], 1e-13);
    const AutoDiffXd ra = make_variable<AutoDiffXd>(r, 2, 0);
    const AutoDiffXd ca = make_variable<AutoDiffXd>(c, 2, 1);
    const AutoDiffXd za = t(ra, ca, nullptr, Interpolation::kMonotoneCubic);
    EXPECT_NEAR(za.value(), z[i], 1e-13);
    // scipy's derivatives are central differences (step 1e-6): about 1e-10
    // inside a cell, 3e-8 at (1, 20), a breakpoint in both axes, where the
    // curvature jumps.
    EXPECT_NEAR(za.derivatives()(0), dzdr[i], 1e-7) << "r " << r << " c " << c;
    EXPECT_NEAR(za.derivatives()(1), dzdc[i], 1e-7) << "r " << r << " c " << c;
  }
  // With fixed-size AD too (the qlpv builders' scalar).
  const AutoDiffN<2> ra = make_variable<AutoDiffN<2>>(2.2, 2, 0);
  const AutoDiffN<2> ca = make_variable<AutoDiffN<2>>(23.0, 2, 1);
  EXPECT_NEAR(t(ra, ca, nullptr, Interpolation::kMonotoneCubic).derivatives()(1), dzdc[1], 1e-8);
}

TEST(TableBreakpoints, RecordsArgumentsOnAKinkOnlyWhenAsked) {
  const Table2D t = cubic_2d();
  LookupCounter quiet;
  t(1.0, 20.0, &quiet);
  EXPECT_TRUE(quiet.on_breakpoints.empty());

  LookupCounter linear;
  linear.record_breakpoints = true;
  t(1.0, 22.0, &linear);
  t(1.0 + 1e-12, 22.0, &linear);  // within 1e-9: the same hit, recorded once
  ASSERT_EQ(linear.on_breakpoints.size(), 1u);
  EXPECT_EQ(linear.on_breakpoints[0].table, "p2");
  EXPECT_EQ(linear.on_breakpoints[0].axis, "r");
  t(2.0, 25.0, &linear);
  ASSERT_EQ(linear.on_breakpoints.size(), 2u);
  EXPECT_EQ(linear.on_breakpoints[1].axis, "c");
  EXPECT_EQ(linear.on_breakpoints[1].value, 25.0);

  // The cubic is C1 inside: only the data's ends are kinks.
  LookupCounter cubic;
  cubic.record_breakpoints = true;
  t(1.0, 25.0, &cubic, Interpolation::kMonotoneCubic);
  EXPECT_TRUE(cubic.on_breakpoints.empty());
  t(4.0, 25.0, &cubic, Interpolation::kMonotoneCubic);
  ASSERT_EQ(cubic.on_breakpoints.size(), 1u);
  EXPECT_EQ(cubic.on_breakpoints[0].axis, "r");
}

TEST(EnumNames, InterpolationNamesRoundTripAndUnknownNamesListTheAllowedOnes) {
  EXPECT_EQ(enum_name(Interpolation::kMonotoneCubic), "monotone-cubic");
  EXPECT_EQ(parse_enum<Interpolation>("linear"), Interpolation::kLinear);
  try {
    parse_enum<Interpolation>("spline");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "interpolation 'spline' is unknown (allowed: linear, monotone-cubic)");
  }
}

}  // namespace
}  // namespace aerolpv
