// SPDX-License-Identifier: Apache-2.0
/// @file
/// International Standard Atmosphere (ISO 2533 / US Standard Atmosphere 1976
/// below 32 km): temperature, pressure, density and speed of sound at a
/// geometric altitude, templated on the scalar so AD passes through.
///
/// Layers (geopotential altitude H): troposphere 0-11 km, lapse -6.5 K/km;
/// tropopause 11-20 km, isothermal 216.65 K; stratosphere 20-32 km, lapse
/// +1.0 K/km. Geometric altitude z is converted to H = r0 z / (r0 + z) with
/// r0 = 6,356,766 m, as the 1976 standard does.
#pragma once

#include <cmath>

#include "aerolpv/core/scalar.h"

namespace aerolpv {

/// Atmospheric properties at one altitude, SI units.
template <class T>
struct AtmosphereState {
  T temperature_k;
  T pressure_pa;
  T density_kg_m3;
  T speed_of_sound_m_s;
};

/// Constants of the standard atmosphere.
struct IsaConstants {
  static constexpr double kSeaLevelTemperatureK = 288.15;
  static constexpr double kSeaLevelPressurePa = 101325.0;
  static constexpr double kGasConstant = 287.05287;  ///< J/(kg K), dry air (R*/M0)
  static constexpr double kGamma = 1.4;
  static constexpr double kG0 = 9.80665;
  static constexpr double kEarthRadiusM = 6356766.0;
  static constexpr double kMinAltitudeM = -2000.0;  ///< lowest geometric altitude supported
  static constexpr double kMaxAltitudeM = 32000.0;  ///< highest geometric altitude supported
};

/// ISA at geometric altitude `altitude_m` (valid in
/// [IsaConstants::kMinAltitudeM, IsaConstants::kMaxAltitudeM]; callers check
/// the range, this function does not throw so that it can sit in a
/// right-hand side: above 32 km it continues the 20-32 km layer).
template <class T>
AtmosphereState<T> isa(const T& altitude_m) {
  using std::exp;
  using std::pow;
  using std::sqrt;
  using C = IsaConstants;
  const T h = C::kEarthRadiusM * altitude_m / (C::kEarthRadiusM + altitude_m);  // geopotential
  constexpr double kL0 = -0.0065, kH1 = 11000.0, kH2 = 20000.0, kL2 = 0.001;
  constexpr double kT1 = C::kSeaLevelTemperatureK + kL0 * kH1;  // 216.65 K
  const double p1 =
      C::kSeaLevelPressurePa * std::pow(kT1 / C::kSeaLevelTemperatureK, -C::kG0 / (kL0 * C::kGasConstant));
  const double p2 = p1 * std::exp(-C::kG0 * (kH2 - kH1) / (C::kGasConstant * kT1));
  T temperature;
  T pressure;
  if (value_of(h) <= kH1) {
    temperature = C::kSeaLevelTemperatureK + kL0 * h;
    pressure = C::kSeaLevelPressurePa *
               pow(temperature / C::kSeaLevelTemperatureK, -C::kG0 / (kL0 * C::kGasConstant));
  } else if (value_of(h) <= kH2) {
    temperature = make_constant<T>(kT1) + 0.0 * h;
    pressure = p1 * exp(-C::kG0 * (h - kH1) / (C::kGasConstant * kT1));
  } else {
    temperature = kT1 + kL2 * (h - kH2);
    pressure = p2 * pow(temperature / kT1, -C::kG0 / (kL2 * C::kGasConstant));
  }
  const T density = pressure / (C::kGasConstant * temperature);
  const T speed_of_sound = sqrt(C::kGamma * C::kGasConstant * temperature);
  return {temperature, pressure, density, speed_of_sound};
}

}  // namespace aerolpv
