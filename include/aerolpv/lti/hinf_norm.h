// SPDX-License-Identifier: Apache-2.0
/// @file
/// Frequency-domain analysis of an LTI system: poles with damping and natural
/// frequency, the frequency response, and the H-infinity norm with its peak
/// frequency by the Hamiltonian level-set iteration of Bruinsma & Steinbuch
/// (1990), "A fast algorithm to compute the H-infinity norm of a transfer
/// function matrix", Systems & Control Letters 14, 287-293.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerolpv/lti/state_space.h"

namespace aerolpv::lti {

/// One pole with its damping ratio and natural frequency (rad/s):
/// `zeta = -Re(p)/|p|`, `omega_n = |p|` (a pole at the origin has zeta = 1,
/// omega_n = 0 by convention).
struct Pole {
  std::complex<double> value;
  double damping = 0.0;
  double natural_frequency_rad_s = 0.0;
};

/// Poles of `sys.A`, sorted by increasing natural frequency.
std::vector<Pole> poles(const StateSpace& sys);

/// True if every eigenvalue of A has real part < -tolerance.
bool is_stable(const StateSpace& sys, double tolerance = 0.0);

/// `G(j omega) = C (j omega I - A)^{-1} B + D`; omega = +-infinity gives `D`,
/// NaN is an InputError.
Eigen::MatrixXcd frequency_response(const StateSpace& sys, double omega_rad_s);

/// Largest singular value of `G(j omega)`.
double max_singular_value(const StateSpace& sys, double omega_rad_s);

struct HinfNormOptions {
  /// On the norm: the result is within tol * lower of the true norm (the
  /// level-set iteration stops when upper <= (1 + 2 tol) lower and returns
  /// their midpoint).
  double relative_tolerance = 1e-9;
  int max_iterations = 100;
};

/// What `hinf_norm` found. For an unstable system the induced L2 norm is
/// infinite: `stable` is false and `norm` is +infinity (never NaN).
struct HinfNormResult {
  double norm = 0.0;                 ///< sup over omega of sigma_max(G(j omega))
  /// An omega where the sup is attained (0 for a static gain; +infinity when
  /// the sup is sigma_max(D), approached as omega -> infinity).
  double peak_frequency_rad_s = 0.0;
  bool stable = true;
  bool converged = true;
  int iterations = 0;
  std::string message;
};

/// H-infinity norm of a continuous-time system. Systems with no states return
/// `sigma_max(D)`. Marginally stable systems (poles on the imaginary axis
/// within 1e-12 relative) are reported as unstable.
HinfNormResult hinf_norm(const StateSpace& sys, const HinfNormOptions& options = {});

}  // namespace aerolpv::lti
