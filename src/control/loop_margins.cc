// SPDX-License-Identifier: Apache-2.0
// Loop-at-a-time gain and phase margins at the plant inputs (control/loop_margins.h).

#include "aerolpv/control/loop_margins.h"

#include <cmath>
#include <complex>
#include <numbers>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/lti/hinf_norm.h"

namespace aerolpv::control {

nlohmann::json LoopMargin::to_json() const {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"input", input},
          {"gain_margin_db", num(gain_margin_db)},
          {"phase_crossover_rad_s", num(phase_crossover_rad_s)},
          {"lower_gain_margin_db", num(lower_gain_margin_db)},
          {"lower_phase_crossover_rad_s", num(lower_phase_crossover_rad_s)},
          {"phase_margin_deg", num(phase_margin_deg)},
          {"gain_crossover_rad_s", num(gain_crossover_rad_s)}};
}

namespace {

using cd = std::complex<double>;

// Return ratio L_i(j w) of the loop broken at controller output i.
struct BrokenLoop {
  lti::StateSpace plant;       // controls (controller output order) -> measurements (controller input order)
  lti::StateSpace controller;
  cd at(int i, double w) const {
    const Eigen::MatrixXcd P = lti::frequency_response(plant, w);
    const Eigen::MatrixXcd K = lti::frequency_response(controller, w);
    const Eigen::MatrixXcd M = K * P;
    const int m = static_cast<int>(M.rows());
    if (m == 1) return -M(0, 0);
    std::vector<int> o;
    for (int k = 0; k < m; ++k)
      if (k != i) o.push_back(k);
    const int no = static_cast<int>(o.size());
    Eigen::MatrixXcd Moo(no, no), Moi(no, 1), Mio(1, no);
    for (int a = 0; a < no; ++a) {
      Moi(a, 0) = M(o[a], i);
      Mio(0, a) = M(i, o[a]);
      for (int b = 0; b < no; ++b) Moo(a, b) = M(o[a], o[b]);
    }
    const Eigen::MatrixXcd I = Eigen::MatrixXcd::Identity(no, no);
    const cd r = M(i, i) + (Mio * (I - Moo).partialPivLu().solve(Moi))(0, 0);
    return -r;
  }
};

double wrap_deg(double a) {
  while (a > 180.0) a -= 360.0;
  while (a <= -180.0) a += 360.0;
  return a;
}

}  // namespace

std::vector<LoopMargin> input_loop_margins(const lti::StateSpace& plant, const lti::StateSpace& controller,
                                           const MarginOptions& options) {
  plant.validate("loop margins: plant");
  controller.validate("loop margins: controller");
  if (!(options.omega_min_rad_s > 0) || !(options.omega_max_rad_s > options.omega_min_rad_s) || options.points < 10) {
    throw InputError(fmt::format("loop margins: frequency range [{}, {}] rad/s with {} points is not valid",
                                 options.omega_min_rad_s, options.omega_max_rad_s, options.points));
  }
  BrokenLoop loop{lti::select(plant, controller.output_names, controller.input_names), controller};
  const int m = controller.num_outputs();
  std::vector<LoopMargin> out;
  const double lw0 = std::log(options.omega_min_rad_s), lw1 = std::log(options.omega_max_rad_s);
  std::vector<double> w(options.points);
  for (int k = 0; k < options.points; ++k) w[k] = std::exp(lw0 + (lw1 - lw0) * k / (options.points - 1));
  for (int i = 0; i < m; ++i) {
    LoopMargin lm;
    lm.input = controller.output_names[i];
    std::vector<cd> L(w.size());
    for (std::size_t k = 0; k < w.size(); ++k) L[k] = loop.at(i, w[k]);
    auto refine = [&](double a, double b, auto&& g) {
      double ga = g(loop.at(i, a));
      for (int it = 0; it < 50; ++it) {
        const double c = std::sqrt(a * b);
        const double gc = g(loop.at(i, c));
        if ((gc > 0) == (ga > 0)) {
          a = c;
          ga = gc;
        } else {
          b = c;
        }
      }
      return std::sqrt(a * b);
    };
    auto mag_db = [](cd l) { return 20.0 * std::log10(std::abs(l)); };
    auto imag_part = [](cd l) { return l.imag(); };
    for (std::size_t k = 0; k + 1 < w.size(); ++k) {
      // gain crossover
      if ((mag_db(L[k]) > 0) != (mag_db(L[k + 1]) > 0)) {
        const double wc = refine(w[k], w[k + 1], mag_db);
        const cd l = loop.at(i, wc);
        const double pm = wrap_deg(180.0 + std::arg(l) * 180.0 / std::numbers::pi);
        if (std::abs(pm) < std::abs(lm.phase_margin_deg)) {
          lm.phase_margin_deg = pm;
          lm.gain_crossover_rad_s = wc;
        }
      }
      // phase crossover: the imaginary part changes sign on the negative real axis
      if ((L[k].imag() > 0) != (L[k + 1].imag() > 0) && (L[k].real() < 0 || L[k + 1].real() < 0)) {
        const double wp = refine(w[k], w[k + 1], imag_part);
        const cd l = loop.at(i, wp);
        if (l.real() < 0) {
          const double gm = -mag_db(l);
          if (gm >= 0 && gm < lm.gain_margin_db) {
            lm.gain_margin_db = gm;
            lm.phase_crossover_rad_s = wp;
          } else if (gm < 0 && gm > lm.lower_gain_margin_db) {
            lm.lower_gain_margin_db = gm;
            lm.lower_phase_crossover_rad_s = wp;
          }
        }
      }
    }
    out.push_back(lm);
  }
  return out;
}

}  // namespace aerolpv::control
