// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/atmosphere/isa.h"

#include <gtest/gtest.h>

namespace aerolpv {
namespace {

// US Standard Atmosphere 1976, tabulated at geometric altitudes (NOAA-S/T
// 76-1562, Table I). Columns: z (m), T (K), p (Pa), rho (kg/m^3), a (m/s).
struct Row {
  double z, t, p, rho, a;
};
constexpr Row kUsSa1976[] = {
    {0.0, 288.150, 101325.0, 1.2250, 340.29},   {1000.0, 281.651, 89876.0, 1.1117, 336.43},
    {5000.0, 255.676, 54048.0, 0.73643, 320.55}, {7000.0, 242.700, 41105.0, 0.59002, 312.31},
    {10000.0, 223.252, 26500.0, 0.41351, 299.53}, {11000.0, 216.774, 22700.0, 0.36480, 295.15},
    {15000.0, 216.650, 12111.0, 0.19476, 295.07}, {20000.0, 216.650, 5529.3, 0.088910, 295.07},
    {25000.0, 221.552, 2549.2, 0.040084, 298.39},
};

TEST(AtmosphereIsa, MatchesUsStandardAtmosphere1976Table) {
  for (const Row& r : kUsSa1976) {
    const AtmosphereState<double> s = isa(r.z);
    EXPECT_NEAR(s.temperature_k, r.t, 0.01) << "z = " << r.z;
    EXPECT_NEAR(s.pressure_pa / r.p, 1.0, 2e-4) << "z = " << r.z;
    EXPECT_NEAR(s.density_kg_m3 / r.rho, 1.0, 2e-4) << "z = " << r.z;
    EXPECT_NEAR(s.speed_of_sound_m_s, r.a, 0.02) << "z = " << r.z;
  }
}

TEST(AtmosphereIsa, IsContinuousAtLayerBoundaries) {
  // 11 km and 20 km geopotential, in geometric altitude.
  for (double h_geopotential : {11000.0, 20000.0}) {
    const double z = IsaConstants::kEarthRadiusM * h_geopotential /
                     (IsaConstants::kEarthRadiusM - h_geopotential);
    const auto below = isa(z - 1e-6);
    const auto above = isa(z + 1e-6);
    EXPECT_NEAR(below.pressure_pa, above.pressure_pa, 1e-4);
    EXPECT_NEAR(below.temperature_k, above.temperature_k, 1e-6);
  }
}

TEST(AtmosphereIsa, AutoDiffDerivativeMatchesFiniteDifference) {
  for (double z : {500.0, 7000.0, 15000.0, 24000.0}) {
    AutoDiffXd za = make_variable<AutoDiffXd>(z, 1, 0);
    const auto s = isa(za);
    const double h = 1e-2;
    const double drho = (isa(z + h).density_kg_m3 - isa(z - h).density_kg_m3) / (2 * h);
    EXPECT_NEAR(s.density_kg_m3.derivatives()(0) / drho, 1.0, 1e-6) << "z = " << z;
  }
}

}  // namespace
}  // namespace aerolpv
