// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/aircraft/hanke747/hanke_aero.h"
#include "aerolpv/aircraft/aircraft_loader.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "test_utilities/b747.h"
#include "test_utilities/temp_dir.h"

namespace aerolpv {
namespace {

namespace fs = std::filesystem;

TEST(AircraftLoader, LoadsTheBuiltInB747InSi) {
  const Aircraft& ac = *test::b747();
  EXPECT_NEAR(ac.params.wing_area_m2, 5500 * 0.3048 * 0.3048, 1e-9);
  EXPECT_NEAR(ac.params.mean_chord_m, 27.31 * 0.3048, 1e-12);
  EXPECT_NEAR(ac.params.iyy_kg_m2, 3.31e7 * units::kSlugFt2ToKgM2, 1e-3);
  EXPECT_NEAR(ac.params.xcg_mac, 0.25, 0);
  EXPECT_EQ(ac.params.engines, 4);
  EXPECT_NEAR(ac.limits.stabilizer_max_rad * units::kRadToDeg, 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(hanke_tables(ac).cl_basic(5.0, 0.30), 0.41);  // a printed table value
}

/// A scratch copy of data/b747 that a test may break.
class BrokenDataTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::copy(fs::path(AEROLPV_TEST_DATA_DIR) / "b747", dir_, fs::copy_options::recursive);
  }
  void write(const std::string& rel, const std::string& text) {
    std::ofstream(dir_ / rel) << text;
  }
  std::string load_error() {
    try {
      load_aircraft(dir_);
    } catch (const DataError& e) {
      return e.what();
    }
    return "";
  }
  const aerolpv::testing::TempDir tmp_{"loader"};  // unique, removed after the test
  const fs::path dir_ = tmp_.path();
};

TEST_F(BrokenDataTest, MissingTableFileIsNamed) {
  fs::remove(dir_ / "tables" / "Cm_q_mach_alt.csv");
  EXPECT_NE(load_error().find("Cm_q_mach_alt.csv: cannot open"), std::string::npos) << load_error();
}

TEST_F(BrokenDataTest, MalformedRowNamesFileAndLine) {
  write("tables/CL_q_mach_alt.csv", "mach\\alt_ft,0,20000\n0.0,6.8,6.8\n0.4,4.8\n");
  EXPECT_NE(load_error().find("CL_q_mach_alt.csv:3:"), std::string::npos) << load_error();
}

TEST_F(BrokenDataTest, WrongUnitHeaderIsRejected) {
  write("tables/CL_q_mach_alt.csv", "mach\\alt_m,0,6000\n0.0,6.8,6.8\n0.4,4.8,5.3\n");
  EXPECT_NE(load_error().find("should start 'mach\\alt_ft'"), std::string::npos) << load_error();
}

TEST_F(BrokenDataTest, NanAndNonMonotonicAreRejected) {
  write("tables/CL_q_mach_alt.csv", "mach\\alt_ft,0,20000\n0.0,6.8,NaN\n");
  EXPECT_NE(load_error().find("not a finite number"), std::string::npos) << load_error();
  write("tables/CL_q_mach_alt.csv", "mach\\alt_ft,0,20000\n0.4,6.8,6.8\n0.2,4.8,5.3\n");
  EXPECT_NE(load_error().find("must increase strictly"), std::string::npos) << load_error();
}

TEST_F(BrokenDataTest, MissingOrOutOfRangeFieldIsNamed) {
  write("aircraft.json", R"({"name": "x", "geometry": {"wing_area_ft2": 5500}})");
  EXPECT_NE(load_error().find("missing field 'geometry.mean_chord_ft'"), std::string::npos) << load_error();
  write("aircraft.json", "{ not json");
  EXPECT_NE(load_error().find("invalid JSON"), std::string::npos) << load_error();
}

TEST(AircraftLoader, DataDirOverrideByEnvironment) {
  ::setenv("AEROLPV_DATA_DIR", "/nonexistent_dir", 1);
  EXPECT_THROW(default_data_dir(), DataError);
  ::setenv("AEROLPV_DATA_DIR", AEROLPV_TEST_DATA_DIR, 1);
  EXPECT_EQ(default_data_dir(), fs::path(AEROLPV_TEST_DATA_DIR));
  ::unsetenv("AEROLPV_DATA_DIR");
  EXPECT_NO_THROW(load_b747());
}

}  // namespace
}  // namespace aerolpv
