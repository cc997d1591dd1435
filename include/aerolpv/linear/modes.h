// SPDX-License-Identifier: Apache-2.0
/// @file
/// Eigen-decomposition of the longitudinal state matrix `A` and identification
/// of the three longitudinal modes: short period, phugoid and height mode,
/// with natural frequency, damping, period and times to half / double
/// amplitude.
///
/// ## Participation factors (why not ordering)
///
/// With `A R = R Lambda` (right eigenvectors `r_k`, the columns of `R`) and
/// `L = R^{-1}` (rows `l_k`, the left eigenvectors normalised so that
/// `l_k r_k = 1`), the participation of state `i` in eigenvalue `k` is
///
/// \f[
///   p_{ik} = \frac{|r_{ik}\, l_{ki}|}{\sum_j |r_{jk}\, l_{kj}|}.
/// \f]
///
/// Unlike the raw eigenvector components, `p_ik` is dimensionless and
/// invariant under a rescaling of the states (`x -> D x` maps
/// `r_k -> D r_k`, `l_k -> l_k D^{-1}`), so radians, m/s and metres can be
/// compared. Each column sums to one. (If `R` is numerically singular --
/// a defective `A` -- the normalised magnitudes `|r_ik| / s_i` with typical
/// sizes `s = [1 deg, 1 deg/s, 1 m/s, 1 deg, 10 m]` are used instead, and the
/// analysis says so in `message`.)
///
/// ## Identification
///
/// A real 5x5 matrix has at least one real eigenvalue.
///  1. *Height mode*: the real eigenvalue with the largest altitude
///     participation. It is close to zero (the h-dependence of the density
///     makes it slightly unstable or stable; it is not an exact integrator).
///  2. The four remaining eigenvalues are split into two sets of two, keeping
///     complex-conjugate pairs together, by maximising
///     `(p_alpha + p_q)(short-period set) + (p_V + p_theta)(phugoid set)`.
///     Normally both are complex pairs. If the phugoid (or the short period)
///     has split into two real roots, that set is reported with
///     `oscillatory = false` and a note, never forced into a pair.
///
/// ## Characteristics
///
/// For an oscillatory pair `lambda = sigma +- j omega`:
/// `omega_n = |lambda|`, `zeta = -sigma / omega_n`, period `2 pi / omega`,
/// time to half amplitude `ln 2 / (-sigma)` (if `sigma < 0`), time to double
/// `ln 2 / sigma` (if `sigma > 0`). For two real roots `l1, l2` (overdamped
/// second-order factor `s^2 - (l1 + l2) s + l1 l2`): `omega_n = sqrt(l1 l2)`
/// and `zeta = -(l1 + l2) / (2 omega_n)` when `l1 l2 > 0`; for roots of
/// opposite sign (a divergent saddle, negative stiffness) `omega_n =
/// sqrt(-l1 l2)` with the same `zeta` formula, and the note says so; times to half /
/// double from the slowest stable / fastest unstable root. For one real root:
/// time constant `1 / |lambda|` and the time to half / double. Quantities
/// that do not apply are NaN (JSON null).
#pragma once

#include <array>
#include <complex>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/state.h"

namespace aerolpv {

/// The longitudinal modes.
enum class ModeKind {
  kShortPeriod,  ///< fast pair dominated by alpha and q
  kPhugoid,      ///< slow pair dominated by V and theta
  kHeight,       ///< real root near 0 dominated by h
};

template <>
struct EnumNames<ModeKind> {
  static constexpr std::string_view kWhat = "mode kind";
  static constexpr std::array<std::pair<ModeKind, std::string_view>, 3> kNames{{
      {ModeKind::kShortPeriod, "short_period"}, {ModeKind::kPhugoid, "phugoid"}, {ModeKind::kHeight, "height"}}};
};

/// `short_period`, `phugoid`, `height`.
std::string_view to_string(ModeKind kind);

/// One identified mode.
struct ModeInfo {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  ModeKind kind = ModeKind::kShortPeriod;
  bool found = false;        ///< false only if the eigen-decomposition failed
  bool oscillatory = false;  ///< a complex pair (false: real root(s))
  /// The eigenvalue(s), 1/s: one for the height mode, two otherwise (for a
  /// pair, the one with positive imaginary part first).
  std::vector<std::complex<double>> eigenvalues;
  std::vector<int> indices;                  ///< positions in ModalAnalysis::eigenvalues
  double natural_frequency_rad_s = kNaN;     ///< omega_n (see file comment)
  double damping_ratio = kNaN;               ///< zeta
  double period_s = kNaN;                    ///< 2 pi / omega (oscillatory only)
  double time_constant_s = kNaN;             ///< 1 / |lambda| (single real root only)
  double time_to_half_s = kNaN;              ///< ln 2 / decay rate (stable only)
  double time_to_double_s = kNaN;            ///< ln 2 / growth rate (unstable only)
  /// Participation of each state (StateIndex order), averaged over the
  /// mode's eigenvalues; sums to one.
  StateVectord participation = StateVectord::Zero();
  std::string note;  ///< e.g. "phugoid split into two real roots"

  /// One line: eigenvalues, omega_n, zeta, period, times.
  std::string describe() const;
  /// Every field (non-finite numbers as null).
  nlohmann::json to_json() const;
};

/// The eigen-decomposition of A and the three modes.
struct ModalAnalysis {
  using ComplexVector = Eigen::Matrix<std::complex<double>, kNumStates, 1>;
  using ComplexMatrix = Eigen::Matrix<std::complex<double>, kNumStates, kNumStates>;

  ComplexVector eigenvalues = ComplexVector::Zero();    ///< sorted by decreasing |lambda|
  ComplexMatrix eigenvectors = ComplexMatrix::Zero();   ///< right eigenvectors (columns, unit norm)
  /// participation(i, k): state i in eigenvalue k (file comment); columns sum to 1.
  Eigen::Matrix<double, kNumStates, kNumStates> participation =
      Eigen::Matrix<double, kNumStates, kNumStates>::Zero();
  bool participation_from_left_eigenvectors = true;  ///< false: the fallback for a defective A
  ModeInfo short_period;
  ModeInfo phugoid;
  ModeInfo height;
  std::string message;  ///< what was found, one line

  /// One line per mode.
  std::string BriefReport() const;
  /// Eigenvalues, the participation table and the modes.
  std::string FullReport() const;
  /// `{"eigenvalues": [{"re","im"}], "participation": [[...]] (state rows),
  ///  "short_period": {...}, "phugoid": {...}, "height": {...}, "message"}`.
  nlohmann::json to_json() const;
};

/// Fills `found`, `oscillatory`, omega_n, zeta, period and the times of
/// `mode` from its one or two `eigenvalues` (file comment).
void characterise_mode(ModeInfo& mode);

/// Eigenvalues, participation factors and the identified modes of `a`.
/// @throws InputError if `a` has a non-finite entry.
ModalAnalysis analyze_modes(const StateMatrix& a);

}  // namespace aerolpv
