// SPDX-License-Identifier: Apache-2.0
// Export of the gridded quasi-LPV models (io/lpv_export.h, io/mat_export.h):
// JSON and MAT round trips to the same numbers, the layout, the per-model
// meaning of A/B/mask, atomic writes and the error messages.

#include "aerolpv/io/lpv_export.h"
#include "aerolpv/qlpv/model_export.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/mat_export.h"
#include "aerolpv/linear/linearize.h"
#include "test_utilities/b747.h"
#include "test_utilities/temp_dir.h"

namespace aerolpv {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using units::kDegToRad;

/// A fresh, unique temporary directory per test, removed afterwards.
class ExportTest : public ::testing::Test {
 protected:
  const aerolpv::testing::TempDir tmp_{"export_test"};
  const fs::path dir_ = tmp_.path();
};

/// A 3 x 2 x 2 Jacobian grid around the paper's trim point.
const GriddedLpvModel& small_grid() {
  static const GriddedLpvModel g = [] {
    LpvGridOptions o;
    o.alpha_rad = {1.0 * kDegToRad, 2.29 * kDegToRad, 4.0 * kDegToRad};
    o.speed_m_s = {203.0, 230.0};
    o.altitude_m = {7000.0, 8000.0};
    return build_gridded_lpv_model(*test::b747(), AeroOptions{}, o);
  }();
  return g;
}

/// Every number of two exports is the same (NaN equal to NaN).
void expect_same(const LpvExport& a, const LpvExport& b) {
  EXPECT_EQ(a.model, b.model);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.aircraft, b.aircraft);
  EXPECT_EQ(a.aero, b.aero);
  EXPECT_EQ(a.alpha_rad, b.alpha_rad);
  EXPECT_EQ(a.speed_m_s, b.speed_m_s);
  EXPECT_EQ(a.altitude_m, b.altitude_m);
  ASSERT_EQ(a.size(), b.size());
  for (size_t p = 0; p < a.size(); ++p) {
    EXPECT_EQ(a.a[p], b.a[p]) << "A at point " << p;
    EXPECT_EQ(a.b[p], b.b[p]) << "B at point " << p;
    EXPECT_EQ(a.x_eq[p], b.x_eq[p]);
    EXPECT_EQ(a.u_eq[p], b.u_eq[p]);
    EXPECT_EQ(a.mask[p], b.mask[p]);
  }
  ASSERT_EQ(a.fields.size(), b.fields.size());
  for (size_t i = 0; i < a.fields.size(); ++i) {
    const LpvExportField& fa = a.fields[i];
    const LpvExportField& fb = b.fields[i];
    EXPECT_EQ(fa.name, fb.name);
    EXPECT_EQ(fa.shape, fb.shape);
    EXPECT_EQ(fa.per_point, fb.per_point);
    EXPECT_EQ(fa.logical, fb.logical);
    EXPECT_EQ(fa.unit, fb.unit);
    EXPECT_EQ(fa.description, fb.description);
    ASSERT_EQ(fa.data.size(), fb.data.size()) << fa.name;
    for (size_t k = 0; k < fa.data.size(); ++k) {
      if (std::isnan(fa.data[k])) {
        EXPECT_TRUE(std::isnan(fb.data[k])) << fa.name << "[" << k << "]";
      } else {
        EXPECT_EQ(fa.data[k], fb.data[k]) << fa.name << "[" << k << "]";
      }
    }
  }
}

TEST_F(ExportTest, JacobianGridHoldsTheLinearisationAtEachNode) {
  const LpvExport e = make_lpv_export(small_grid(), test::b747()->params.name);
  EXPECT_EQ(e.model, "jacobian-grid");
  ASSERT_EQ(e.size(), 12u);
  const size_t p = e.index(1, 0, 0);  // the paper's point
  const LinearModel lin = linearize_at_trim(*test::b747(), AeroOptions{}, 2.29 * kDegToRad, 203.0, 7000.0);
  EXPECT_TRUE(e.a[p].isApprox(lin.a, 1e-9));
  EXPECT_TRUE(e.b[p].isApprox(lin.b, 1e-9));
  EXPECT_EQ(e.mask[p], 1);
  ASSERT_NE(e.field("xdot_eq"), nullptr);
  ASSERT_NE(e.field("converged"), nullptr);
  EXPECT_TRUE(e.field("converged")->logical);
}

TEST_F(ExportTest, JsonRoundTripGivesTheSameNumbers) {
  const LpvExport e = make_lpv_export(small_grid(), "B747");
  const fs::path file = dir_ / "grid.json";
  const LpvExportSummary s = write_lpv_export(e, LpvExportFormat::kJson, file);
  EXPECT_EQ(s.points, 12u);
  EXPECT_GT(s.bytes, 0u);
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(ss.str());
  EXPECT_EQ(j["format"], "aerolpv-lpv-export");
  EXPECT_EQ(j["A"].size(), 3u);           // [alpha]
  EXPECT_EQ(j["A"][0].size(), 2u);        // [speed]
  EXPECT_EQ(j["A"][0][0].size(), 2u);     // [altitude]
  EXPECT_EQ(j["A"][0][0][0].size(), 5u);  // rows
  // A[i][j][k][r][c] is A(r, c) at point (i, j, k).
  EXPECT_EQ(j["A"][2][1][0][1][0].get<double>(), e.a[e.index(2, 1, 0)](1, 0));
  expect_same(e, LpvExport::from_json(j));
}

TEST_F(ExportTest, MatRoundTripV5AndV73) {
  const LpvExport e = make_lpv_export(small_grid(), "B747");
  for (MatVersion v : {MatVersion::kV5, MatVersion::kV73}) {
    const fs::path file = dir_ / (v == MatVersion::kV5 ? "grid5.mat" : "grid73.mat");
    write_lpv_mat(e, file, v);
    expect_same(e, read_lpv_mat(file));
  }
}

TEST_F(ExportTest, StateTransformationInFullStateForm) {
  const StateTransformationModel model(test::b747(), AeroOptions{});
  const SchedulingGrid grid{{2.29 * kDegToRad}, {203.0}, {7000.0}};
  const LpvExport e = make_lpv_export(model, grid, "B747");
  ASSERT_EQ(e.size(), 1u);
  const LinearModel lin = linearize_at_trim(*test::b747(), AeroOptions{}, 2.29 * kDegToRad, 203.0, 7000.0);
  // z-columns zero; w-columns (q, theta) and B equal the nonlinear model's.
  for (int c : {StateIndex::kAlpha, StateIndex::kSpeed, StateIndex::kAltitude}) {
    EXPECT_EQ(e.a[0].col(c).norm(), 0.0);
  }
  for (int c : {StateIndex::kPitchRate, StateIndex::kPitch}) {
    EXPECT_TRUE(e.a[0].col(c).isApprox(lin.a.col(c), 1e-9)) << c;
  }
  EXPECT_TRUE(e.b[0].isApprox(lin.b, 1e-9));
  EXPECT_EQ(e.mask[0], 1);
  const LpvExportField* dwdz = e.field("dw_dz");
  ASSERT_NE(dwdz, nullptr);
  // eq. (32), column-major 2 x 3: [[0 0 0], [1 0 0]].
  EXPECT_EQ(dwdz->data, (std::vector<double>{0, 1, 0, 0, 0, 0}));
}

TEST_F(ExportTest, FunctionSubstitutionExport) {
  FunctionSubstitutionOptions o;
  o.decomposition.alpha_rad = {0.0, 4.0 * kDegToRad};
  o.decomposition.speed_m_s = {180.0, 230.0};
  o.decomposition.altitude_m = {6000.0, 8000.0};
  const FunctionSubstitutionModel model(test::b747(), AeroOptions{}, o);
  const LpvExport e = make_lpv_export(model, test::b747().get());
  EXPECT_EQ(e.model, "function");
  EXPECT_EQ(e.size(), 27u);  // 2 x 2 x 2 plus the trim coordinates
  EXPECT_EQ(e.num_usable(), e.size());
  for (const char* name : {"f", "F", "eps", "lp_status", "z_eq", "f_eq", "gamma", "trim_acceptable"}) {
    EXPECT_NE(e.field(name), nullptr) << name;
  }
  EXPECT_FALSE(e.field("z_eq")->per_point);
  for (size_t p = 0; p < e.size(); ++p) EXPECT_EQ(e.x_eq[p], model.x_eq());
  const fs::path file = dir_ / "fs.json";
  write_lpv_export(e, LpvExportFormat::kJson, file);
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  expect_same(e, LpvExport::from_json(nlohmann::json::parse(ss.str())));
}

TEST_F(ExportTest, CsvHasOneRowPerPoint) {
  const LpvExport e = make_lpv_export(small_grid(), "B747");
  std::ostringstream out;
  write_lpv_csv(e, out);
  std::istringstream in(out.str());
  std::string line;
  int comments = 0, rows = 0;
  std::string header;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      ++comments;
    } else if (header.empty()) {
      header = line;
    } else {
      ++rows;
    }
  }
  EXPECT_GT(comments, 5);
  EXPECT_EQ(rows, 12);
  EXPECT_THAT(header, HasSubstr("A_alpha_q"));
  EXPECT_THAT(header, HasSubstr("B_speed_thrust"));
  EXPECT_THAT(header, HasSubstr("xdot_eq_4"));
}

TEST_F(ExportTest, WritesAreAtomicAndErrorsAreClear) {
  const LpvExport e = make_lpv_export(small_grid(), "B747");
  EXPECT_THROW(write_lpv_export(e, LpvExportFormat::kMat5, dir_ / "no" / "such.mat"), OutputError);
  EXPECT_FALSE(fs::exists(dir_ / "no"));
  const fs::path target = dir_ / "model.mat";
  { std::ofstream(target) << "old"; }
  write_lpv_export(e, LpvExportFormat::kMat5, target);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename(), "model.mat");
    ++files;
  }
  EXPECT_EQ(files, 1);
  try {
    parse_lpv_export_format("xlsx");
    FAIL() << "no exception";
  } catch (const InputError& err) {
    EXPECT_THAT(err.what(), HasSubstr("allowed: mat, mat73, json, csv"));
  }
  EXPECT_EQ(lpv_export_format_for_path("a/b.json"), LpvExportFormat::kJson);
  EXPECT_THROW(lpv_export_format_for_path("a/b.txt"), InputError);
  LpvExport bad = e;
  bad.mask.pop_back();
  EXPECT_THROW(write_lpv_export(bad, LpvExportFormat::kJson, dir_ / "bad.json"), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "bad.json"));
  EXPECT_THROW(LpvExport::from_json(nlohmann::json::object()), DataError);
  EXPECT_THROW(read_lpv_mat(dir_ / "missing.mat"), DataError);
}

TEST_F(ExportTest, BuildByNameForTheCli) {
  ModelFactoryOptions o;
  o.jacobian_grid.alpha_rad = {2.29 * kDegToRad};
  o.jacobian_grid.speed_m_s = {203.0};
  o.jacobian_grid.altitude_m = {7000.0};
  const LpvExportSummary s =
      export_model("state", test::b747(), AeroOptions{}, o, LpvExportFormat::kMat5, dir_ / "state.mat");
  EXPECT_EQ(s.model, "state");
  EXPECT_EQ(s.points, 1u);
  EXPECT_EQ(s.usable, 1u);
  EXPECT_TRUE(fs::exists(dir_ / "state.mat"));
  EXPECT_THAT(s.BriefReport(), HasSubstr("exported state model"));
  try {
    build_lpv_export("nonlinear", test::b747(), AeroOptions{}, o);
    FAIL() << "no exception";
  } catch (const InputError& err) {
    EXPECT_THAT(err.what(), HasSubstr("allowed models are jacobian-grid, state, function"));
  }
}

}  // namespace
}  // namespace aerolpv
