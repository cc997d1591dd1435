// SPDX-License-Identifier: Apache-2.0
// Property tests of the error index (analysis/error_index.h, Marcos & Balas
// eqs. 34-35), on random runs: zero for identical runs; J1 (alpha) and J5
// (q), scaled by the constant (pi/180)^2, are symmetric in the two runs;
// every J_i is >= 0 and J is their sum. J2..J4 are relative to the reference
// run (S_i = y_nl,i^2) and so are not symmetric (not tested).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "aerolpv/analysis/error_index.h"
#include "aerolpv/core/units.h"
#include "property/property_generators.h"

namespace aerolpv {
namespace {

using property::uniform;
using units::kDegToRad;

rc::Gen<StateVectord> state_sample() {
  return rc::gen::apply(
      [](double a, double q, double v, double th, double h) {
        StateVectord x;
        x << a * kDegToRad, q * kDegToRad, v, th * kDegToRad, h;
        return x;
      },
      uniform(-5, 15), uniform(-5, 5), uniform(120, 280), uniform(-10, 20), uniform(100, 12000));
}

struct Run {
  std::vector<double> t;
  std::vector<StateVectord> x;
};

rc::Gen<Run> random_run(std::size_t n, double dt) {
  return rc::gen::map(rc::gen::container<std::vector<StateVectord>>(n, state_sample()),
                      [n, dt](std::vector<StateVectord> x) {
                        Run r;
                        for (std::size_t k = 0; k < n; ++k) r.t.push_back(static_cast<double>(k) * dt);
                        r.x = std::move(x);
                        return r;
                      });
}

AEROLPV_PROP(PropertyErrorIndex, IsZeroForIdenticalRuns, 500, ()) {
  const auto n = static_cast<std::size_t>(*property::uniform_int(2, 200));
  const Run a = *random_run(n, *uniform(0.001, 1.0));
  const ErrorIndex e = error_index(a.t, a.x, a.t, a.x);
  for (double j : e.j) RC_ASSERT(j == 0.0);
  RC_ASSERT(e.sum == 0.0);
  RC_ASSERT(e.coverage == 1.0);
}

AEROLPV_PROP(PropertyErrorIndex, AbsoluteIndicesAreSymmetricAndNoneIsNegative, 500, ()) {
  const auto n = static_cast<std::size_t>(*property::uniform_int(2, 200));
  const double dt = *uniform(0.001, 1.0);
  const Run a = *random_run(n, dt);
  const Run b = *random_run(n, dt);
  const ErrorIndex ab = error_index(a.t, a.x, b.t, b.x);
  const ErrorIndex ba = error_index(b.t, b.x, a.t, a.x);
  RC_ASSERT(ab.j[0] == ba.j[0]);  // alpha, scaled by (pi/180)^2
  RC_ASSERT(ab.j[4] == ba.j[4]);  // q, scaled by (pi/180)^2
  double sum = 0.0;
  for (double j : ab.j) {
    RC_ASSERT(j >= 0.0);
    RC_ASSERT(std::isfinite(j));
    sum += j;
  }
  RC_ASSERT(std::abs(ab.sum - sum) <= 1e-12 * sum);
}

}  // namespace
}  // namespace aerolpv
