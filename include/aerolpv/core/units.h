// SPDX-License-Identifier: Apache-2.0
/// @file
/// Unit conversion constants. aerolpv computes in SI units and radians; these
/// constants convert at the boundaries (data files in their source units, the
/// CLI and Python in degrees). Exact definitions where one exists.
#pragma once

namespace aerolpv::units {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

inline constexpr double kFtToM = 0.3048;                ///< exact (international foot)
inline constexpr double kMToFt = 1.0 / kFtToM;
inline constexpr double kFt2ToM2 = kFtToM * kFtToM;
inline constexpr double kLbToKg = 0.45359237;           ///< exact (avoirdupois pound)
inline constexpr double kLbfToN = 4.4482216152605;      ///< exact (lbf = lb * g0)
inline constexpr double kSlugFt2ToKgM2 = 1.3558179483314;  ///< slug ft^2 to kg m^2
inline constexpr double kKtToMs = 1852.0 / 3600.0;      ///< exact (international knot)
inline constexpr double kMsToKt = 1.0 / kKtToMs;

inline constexpr double kStandardGravity = 9.80665;     ///< m/s^2, exact (g0)

}  // namespace aerolpv::units
