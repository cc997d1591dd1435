// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/linear/stability_derivatives.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/json_number.h"
#include "aerolpv/core/scalar.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/core/options_json.h"
#include "aerolpv/linear/breakpoint_report.h"
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv {
namespace {

using S = StateIndex;
using I = InputIndex;
using Complex = std::complex<double>;

/// Lift, drag and moment about the cg at a given alpha' (the lift loop of
/// longitudinal_dynamics.h solved for n_z only: with alpha' given,
/// CL = (CL_static + dCL/dalpha' alpha') / (1 - dCL/dn_z q S / (m g))).
template <class T>
struct Coefficients {
  T cl, cd, cm;
};

template <class T>
Coefficients<T> coefficients_at(const Aircraft& ac, const AeroOptions& opt, const T& alpha, const T& speed,
                                const T& q, const T& alpha_dot, const T& elevator, const T& stabilizer,
                                double altitude_m, LookupCounter* counter) {
  using std::cos;
  using std::sin;
  const AircraftParams& p = ac.params;
  const double g = units::kStandardGravity;
  const AtmosphereState<double> atm = isa(altitude_m);
  const T qs = 0.5 * atm.density_kg_m3 * speed * speed * p.wing_area_m2;
  const T mach = speed / atm.speed_of_sound_m_s;
  const T altitude = make_constant<T>(altitude_m);
  const AeroCondition<T> cond{alpha,    q,         speed, altitude, mach, elevator, stabilizer,
                              make_constant<T>(atm.density_kg_m3)};
  const AeroTerms<T> at = aero_terms(ac, opt, cond, counter);
  const T cl = (at.cl_static + at.dcl_dalphadot * alpha_dot) / (1.0 - at.dcl_dnz * qs / (p.mass_kg * g));
  const T load_factor = qs * cl / (p.mass_kg * g);
  const T cl_star = cl - at.cl_controls;
  const T cd = drag_after_lift(ac, opt, cond, cl, cl_star, alpha_dot, load_factor, counter);
  const T sa = sin(alpha), ca = cos(alpha);
  const T cm = moment_coefficient_about_cg(p, at, cl, cd, sa, ca, alpha_dot, load_factor);
  return {cl, cd, cm};
}

CoefficientDerivatives to_derivatives(const AutoDiffN<6>& c, double mach) {
  const Eigen::Matrix<double, 6, 1>& d = c.derivatives();
  CoefficientDerivatives out;
  out.value = c.value();
  out.alpha = d(0);
  out.mach = d(1);
  out.u_hat = mach * d(1);
  out.q_hat = d(2);
  out.alpha_dot_hat = d(3);
  out.elevator = d(4);
  out.stabilizer = d(5);
  return out;
}

NondimensionalDerivatives nondimensional(const Aircraft& ac, const AeroOptions& opt, const StateVectord& x,
                                         const InputVectord& u, LookupCounter* counter) {
  using Ad = AutoDiffN<6>;
  const double h = x(S::kAltitude);
  const double a_sound = isa(h).speed_of_sound_m_s;
  const double mach0 = x(S::kSpeed) / a_sound;
  const Ad alpha = make_variable<Ad>(x(S::kAlpha), 6, 0);
  const Ad mach = make_variable<Ad>(mach0, 6, 1);
  const Ad q_hat = make_variable<Ad>(0.0, 6, 2);
  const Ad ad_hat = make_variable<Ad>(0.0, 6, 3);
  const Ad elevator = make_variable<Ad>(u(I::kElevator), 6, 4);
  const Ad stabilizer = make_variable<Ad>(u(I::kStabilizer), 6, 5);
  const Ad speed = mach * a_sound;
  const Ad rate_scale = 2.0 * speed / ac.params.mean_chord_m;  // rad/s per rad of hat
  const Coefficients<Ad> c = coefficients_at<Ad>(ac, opt, alpha, speed, q_hat * rate_scale,
                                                 ad_hat * rate_scale, elevator, stabilizer, h, counter);
  return {to_derivatives(c.cl, mach0), to_derivatives(c.cd, mach0), to_derivatives(c.cm, mach0)};
}

/// Dimensional derivatives in axes rotated by `axis_angle_rad` from the body
/// axes (0: body, alpha0: stability). Variables: u, w, q, w', elevator,
/// stabilizer, thrust.
DimensionalDerivatives dimensional(const Aircraft& ac, const AeroOptions& opt, const StateVectord& x,
                                   const InputVectord& u, DerivativeAxes axes, LookupCounter* counter) {
  using Ad = AutoDiffN<8>;
  using std::atan;
  using std::sqrt;
  const AircraftParams& p = ac.params;
  const double alpha0 = x(S::kAlpha), v0 = x(S::kSpeed), h = x(S::kAltitude);
  const double phi = axes == DerivativeAxes::kBody ? 0.0 : alpha0;
  const double cphi = std::cos(phi), sphi = std::sin(phi);
  const double u0 = v0 * std::cos(alpha0 - phi), w0 = v0 * std::sin(alpha0 - phi);
  const Ad us = make_variable<Ad>(u0, 8, 0);
  const Ad ws = make_variable<Ad>(w0, 8, 1);
  const Ad q = make_variable<Ad>(x(S::kPitchRate), 8, 2);
  const Ad wdot = make_variable<Ad>(0.0, 8, 3);
  const Ad elevator = make_variable<Ad>(u(I::kElevator), 8, 4);
  const Ad stabilizer = make_variable<Ad>(u(I::kStabilizer), 8, 5);
  const Ad thrust = make_variable<Ad>(u(I::kThrust), 8, 6);
  const Ad ub = us * cphi - ws * sphi;
  const Ad wb = us * sphi + ws * cphi;
  const Ad v2 = ub * ub + wb * wb;
  const Ad speed = sqrt(v2);
  const Ad alpha = atan(wb / ub);
  const Ad udot = make_variable<Ad>(0.0, 8, 7);
  // alpha' = d/dt atan(w/u) = (u w' - w u') / V^2 in any axes fixed to the body.
  const Ad alpha_dot = (us * wdot - ws * udot) / v2;
  const Coefficients<Ad> c =
      coefficients_at<Ad>(ac, opt, alpha, speed, q, alpha_dot, elevator, stabilizer, h, counter);
  const double rho = isa(h).density_kg_m3;
  const Ad qs = 0.5 * rho * v2 * p.wing_area_m2;
  const Ad sa = sin(alpha), ca = cos(alpha);
  const double n = static_cast<double>(p.engines);
  const Ad xb = -qs * (c.cd * ca - c.cl * sa) + n * thrust * std::cos(p.thrust_inclination_rad);
  const Ad zb = -qs * (c.cd * sa + c.cl * ca) - n * thrust * std::sin(p.thrust_inclination_rad);
  const Ad my = qs * p.mean_chord_m * c.cm + n * thrust * p.thrust_arm_m;
  const Ad fx = (xb * cphi + zb * sphi) / p.mass_kg;
  const Ad fz = (-xb * sphi + zb * cphi) / p.mass_kg;
  const Ad mm = my / p.iyy_kg_m2;

  DimensionalDerivatives out;
  out.axes = axes;
  out.u0_m_s = u0;
  out.w0_m_s = w0;
  out.theta0_rad = x(S::kPitch) - phi;
  const auto& dx = fx.derivatives();
  const auto& dz = fz.derivatives();
  const auto& dm = mm.derivatives();
  out.xu = dx(0), out.xw = dx(1), out.xq = dx(2), out.xwdot = dx(3);
  out.zu = dz(0), out.zw = dz(1), out.zq = dz(2), out.zwdot = dz(3);
  out.mu = dm(0), out.mw = dm(1), out.mq = dm(2), out.mwdot = dm(3);
  out.x_elevator = dx(4), out.z_elevator = dz(4), out.m_elevator = dm(4);
  out.x_stabilizer = dx(5), out.z_stabilizer = dz(5), out.m_stabilizer = dm(5);
  out.x_thrust = dx(6), out.z_thrust = dz(6), out.m_thrust = dm(6);
  out.xudot = dx(7), out.zudot = dz(7), out.mudot = dm(7);
  return out;
}

nlohmann::json coefficient_json(const CoefficientDerivatives& c) {
  return {{"value", json_number(c.value)},         {"alpha", json_number(c.alpha)},
          {"mach", json_number(c.mach)},           {"u_hat", json_number(c.u_hat)},
          {"q_hat", json_number(c.q_hat)},         {"alpha_dot_hat", json_number(c.alpha_dot_hat)},
          {"elevator", json_number(c.elevator)},   {"stabilizer", json_number(c.stabilizer)}};
}

nlohmann::json dimensional_json(const DimensionalDerivatives& d) {
  nlohmann::json j;
  j["axes"] = std::string(to_string(d.axes));
  j["u0_m_s"] = json_number(d.u0_m_s);
  j["w0_m_s"] = json_number(d.w0_m_s);
  j["theta0_deg"] = json_number(d.theta0_rad * units::kRadToDeg);
  const std::array<std::pair<const char*, double>, 24> fields = {{
      {"Xu", d.xu}, {"Xw", d.xw}, {"Xwdot", d.xwdot}, {"Xq", d.xq},
      {"Xudot", d.xudot}, {"Zudot", d.zudot}, {"Mudot", d.mudot},
      {"Zu", d.zu}, {"Zw", d.zw}, {"Zwdot", d.zwdot}, {"Zq", d.zq},
      {"Mu", d.mu}, {"Mw", d.mw}, {"Mwdot", d.mwdot}, {"Mq", d.mq},
      {"X_elevator", d.x_elevator}, {"Z_elevator", d.z_elevator}, {"M_elevator", d.m_elevator},
      {"X_stabilizer", d.x_stabilizer}, {"Z_stabilizer", d.z_stabilizer}, {"M_stabilizer", d.m_stabilizer},
      {"X_thrust", d.x_thrust}, {"Z_thrust", d.z_thrust}, {"M_thrust", d.m_thrust},
  }};
  for (const auto& [name, value] : fields) j[name] = json_number(value);
  return j;
}

// E of E x' = F x (x = u, w, q, theta): the u' and w' derivatives move to
// the left-hand side.
Eigen::Matrix4d four_state_rate_coupling(const DimensionalDerivatives& d) {
  Eigen::Matrix4d e = Eigen::Matrix4d::Identity();
  e(0, 0) = 1.0 - d.xudot;
  e(1, 0) = -d.zudot;
  e(2, 0) = -d.mudot;
  e(0, 1) = -d.xwdot;
  e(1, 1) = 1.0 - d.zwdot;
  e(2, 1) = -d.mwdot;
  return e;
}

}  // namespace

std::string_view to_string(DerivativeAxes axes) { return enum_name(axes); }

Eigen::Matrix4d DimensionalDerivatives::four_state_a() const {
  const double g = units::kStandardGravity;
  const Eigen::Matrix4d e = four_state_rate_coupling(*this);
  Eigen::Matrix4d f = Eigen::Matrix4d::Zero();
  f.row(0) << xu, xw, xq - w0_m_s, -g * std::cos(theta0_rad);
  f.row(1) << zu, zw, zq + u0_m_s, -g * std::sin(theta0_rad);
  f.row(2) << mu, mw, mq, 0.0;
  f.row(3) << 0.0, 0.0, 1.0, 0.0;
  return e.partialPivLu().solve(f);
}

Eigen::Matrix<double, 4, 3> DimensionalDerivatives::four_state_b() const {
  const Eigen::Matrix4d e = four_state_rate_coupling(*this);
  Eigen::Matrix<double, 4, 3> f = Eigen::Matrix<double, 4, 3>::Zero();
  f.row(0) << x_elevator, x_stabilizer, x_thrust;
  f.row(1) << z_elevator, z_stabilizer, z_thrust;
  f.row(2) << m_elevator, m_stabilizer, m_thrust;
  return e.partialPivLu().solve(f);
}

FourStateModes analyze_four_state_modes(const Eigen::Matrix4d& a) {
  if (!a.allFinite()) throw InputError("analyze_four_state_modes: the matrix has a non-finite entry");
  FourStateModes out;
  out.short_period.kind = ModeKind::kShortPeriod;
  out.phugoid.kind = ModeKind::kPhugoid;
  Eigen::EigenSolver<Eigen::Matrix4d> es(a, /*computeEigenvectors=*/false);
  if (es.info() != Eigen::Success) return out;
  std::array<Complex, 4> ev;
  for (int i = 0; i < 4; ++i) ev[static_cast<size_t>(i)] = es.eigenvalues()(i);
  std::sort(ev.begin(), ev.end(), [](const Complex& x, const Complex& y) {
    if (std::abs(x) != std::abs(y)) return std::abs(x) > std::abs(y);
    return x.imag() > y.imag();
  });
  out.eigenvalues.assign(ev.begin(), ev.end());
  auto conj_pair = [&](size_t i, size_t j) {
    return std::abs(ev[i] - std::conj(ev[j])) <= 1e-9 * std::max(1.0, std::abs(ev[i]));
  };
  auto is_real = [&](size_t i) { return std::abs(ev[i].imag()) <= 1e-12 * std::max(1.0, std::abs(ev[i])); };
  auto valid = [&](size_t i, size_t j) { return (is_real(i) && is_real(j)) || conj_pair(i, j); };
  // Fast set first; keep conjugate pairs together.
  const std::array<std::array<size_t, 4>, 3> splits = {{{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}}};
  for (const auto& s : splits) {
    if (!valid(s[0], s[1]) || !valid(s[2], s[3])) continue;
    auto fill = [&](ModeInfo& m, size_t i, size_t j) {
      Complex l1 = ev[i], l2 = ev[j];
      if (l1.imag() < l2.imag()) std::swap(l1, l2);
      m.eigenvalues = {l1, l2};
      m.indices = {static_cast<int>(i), static_cast<int>(j)};
      characterise_mode(m);
    };
    fill(out.short_period, s[0], s[1]);
    fill(out.phugoid, s[2], s[3]);
    auto split_note = [](const ModeInfo& mode, const char* name) {
      const double l1 = mode.eigenvalues[0].real(), l2 = mode.eigenvalues[1].real();
      return fmt::format("{} split into two real roots {:.6g} and {:.6g} 1/s{}", name, l1, l2,
                         l1 * l2 < 0.0 ? " (opposite signs: a static divergence; omega_n = sqrt(l1 l2) undefined)"
                                       : " (omega_n = sqrt(l1 l2), zeta = -(l1 + l2) / (2 omega_n))");
    };
    if (!out.phugoid.oscillatory) out.phugoid.note = split_note(out.phugoid, "phugoid");
    if (!out.short_period.oscillatory) out.short_period.note = split_note(out.short_period, "short period");
    break;
  }
  return out;
}

StabilityDerivatives stability_derivatives(const Aircraft& ac, const AeroOptions& aero, const StateVectord& x,
                                           const InputVectord& u) {
  for (int i = 0; i < kNumStates; ++i) {
    require_finite(fmt::format("stability_derivatives: state {}", kStateNames[static_cast<size_t>(i)]), x(i));
  }
  for (int j = 0; j < kNumInputs; ++j) {
    require_finite(fmt::format("stability_derivatives: input {}", kInputNames[static_cast<size_t>(j)]), u(j));
  }
  require_positive("stability_derivatives: speed", x(S::kSpeed), "m/s");
  if (x(S::kPitchRate) != 0.0) {
    throw InputError(fmt::format(
        "stability_derivatives: pitch rate q = {} rad/s; the derivatives are defined about a point with q = 0 "
        "(straight flight: trim modes paper, conventional, climb)",
        x(S::kPitchRate)));
  }
  StabilityDerivatives out;
  out.aero = aero;
  LookupCounter counter;
  FlightQuantities<double> fq;
  longitudinal_derivatives<double>(ac, aero, x, u, &counter, &fq);
  out.point.alpha_rad = x(S::kAlpha);
  out.point.speed_m_s = x(S::kSpeed);
  out.point.altitude_m = x(S::kAltitude);
  out.point.theta_rad = x(S::kPitch);
  out.point.mach = fq.mach;
  out.point.dynamic_pressure_pa = fq.dynamic_pressure_pa;
  out.point.load_factor = fq.load_factor;
  out.nondimensional = nondimensional(ac, aero, x, u, nullptr);
  // The body-axis AD evaluation records the arguments that sit on a kink
  // (only those that vary with u, w, q, w' or the controls).
  LookupCounter kinks;
  kinks.record_breakpoints = true;
  out.body = dimensional(ac, aero, x, u, DerivativeAxes::kBody, &kinks);
  out.stability = dimensional(ac, aero, x, u, DerivativeAxes::kStability, nullptr);
  out.four_state_modes = analyze_four_state_modes(out.body.four_state_a());
  out.clamped_lookups = counter.clamped;
  out.on_breakpoints = kinks.on_breakpoints;
  return out;
}

StabilityDerivatives stability_derivatives_at_trim(const Aircraft& ac, const AeroOptions& aero,
                                                   const TrimRequest& request, const TrimOptions& options) {
  if (request.mode == TrimMode::kPullUp) {
    throw InputError(
        "stability_derivatives_at_trim: mode pull-up has q != 0; the derivatives are defined about straight "
        "flight (allowed modes: paper, conventional, climb, at-alpha)");
  }
  const TrimResult t = trim(ac, aero, request, options);
  StabilityDerivatives out = stability_derivatives(ac, aero, t.state.to_vector(), t.controls.to_vector());
  out.trim = t;
  return out;
}

nlohmann::json StabilityDerivatives::to_json() const {
  nlohmann::json j;
  j["aero"] = options_to_json(aero);
  j["point"] = {{"alpha_deg", json_number(point.alpha_rad * units::kRadToDeg)},
                {"speed_m_s", json_number(point.speed_m_s)},
                {"altitude_m", json_number(point.altitude_m)},
                {"theta_deg", json_number(point.theta_rad * units::kRadToDeg)},
                {"mach", json_number(point.mach)},
                {"dynamic_pressure_pa", json_number(point.dynamic_pressure_pa)},
                {"load_factor", json_number(point.load_factor)}};
  j["nondimensional"] = {{"axes", "stability"},
                         {"units", "per rad; rates per rad of q cbar/(2V), alphadot cbar/(2V); mach per unit Mach"},
                         {"CL", coefficient_json(nondimensional.cl)},
                         {"CD", coefficient_json(nondimensional.cd)},
                         {"Cm", coefficient_json(nondimensional.cm)}};
  j["dimensional"] = {{"units", "SI: forces per unit mass, moment per Iyy; controls per rad and per N per engine"},
                      {"body", dimensional_json(body)},
                      {"stability", dimensional_json(stability)}};
  nlohmann::json fs = nlohmann::json::object();
  fs["states"] = {"u", "w", "q", "theta"};
  fs["A_body"] = json_matrix(body.four_state_a());
  fs["B_body"] = json_matrix(body.four_state_b());
  fs["short_period"] = four_state_modes.short_period.to_json();
  fs["phugoid"] = four_state_modes.phugoid.to_json();
  fs["short_period"].erase("participation");
  fs["phugoid"].erase("participation");
  j["four_state"] = fs;
  j["clamped_lookups"] = clamped_lookups;
  j["on_breakpoints"] = breakpoints_json(on_breakpoints);
  j["trim"] = trim ? trim->to_json() : nlohmann::json(nullptr);
  return j;
}

std::string StabilityDerivatives::FullReport() const {
  std::ostringstream os;
  os << fmt::format("Stability derivatives ({} model) at alpha {:.3f} deg, V {:.2f} m/s, h {:.0f} m, Mach {:.3f}, "
                    "qbar {:.0f} Pa, n_z {:.3f}\n",
                    to_string(aero.model), point.alpha_rad * units::kRadToDeg, point.speed_m_s, point.altitude_m,
                    point.mach, point.dynamic_pressure_pa, point.load_factor);
  if (trim) os << "  trim: " << trim->BriefReport() << "\n";
  os << "  non-dimensional, stability axes (per rad; rates per rad of cbar/(2V); Mach per unit Mach)\n";
  os << fmt::format("    {:4} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}\n", "", "value", "alpha", "Mach", "q_hat",
                    "ad_hat", "elevator", "stabil.");
  auto row = [&](const char* name, const CoefficientDerivatives& c) {
    os << fmt::format("    {:4} {:9.4f} {:9.4f} {:9.4f} {:9.3f} {:9.3f} {:9.4f} {:9.4f}\n", name, c.value, c.alpha,
                      c.mach, c.q_hat, c.alpha_dot_hat, c.elevator, c.stabilizer);
  };
  row("CL", nondimensional.cl);
  row("CD", nondimensional.cd);
  row("Cm", nondimensional.cm);
  for (const DimensionalDerivatives* d : {&body, &stability}) {
    os << fmt::format("  dimensional, {} axes (SI, per unit mass / Iyy), u0 {:.2f} m/s, w0 {:.2f} m/s\n",
                      to_string(d->axes), d->u0_m_s, d->w0_m_s);
    os << fmt::format("    Xu {:.5g}  Xw {:.5g}  Xwdot {:.5g}  Xq {:.5g}\n", d->xu, d->xw, d->xwdot, d->xq);
    os << fmt::format("    Zu {:.5g}  Zw {:.5g}  Zwdot {:.5g}  Zq {:.5g}\n", d->zu, d->zw, d->zwdot, d->zq);
    os << fmt::format("    Mu {:.5g}  Mw {:.5g}  Mwdot {:.5g}  Mq {:.5g}\n", d->mu, d->mw, d->mwdot, d->mq);
    os << fmt::format("    elevator X {:.5g} Z {:.5g} M {:.5g}; stabilizer X {:.5g} Z {:.5g} M {:.5g}\n",
                      d->x_elevator, d->z_elevator, d->m_elevator, d->x_stabilizer, d->z_stabilizer,
                      d->m_stabilizer);
  }
  os << "  four-state (u, w, q, theta) modes\n";
  os << "    " << four_state_modes.short_period.describe() << "\n";
  os << "    " << four_state_modes.phugoid.describe() << "\n";
  if (clamped_lookups > 0) os << fmt::format("  clamped lookups {} (extrapolated tables)\n", clamped_lookups);
  os << breakpoint_report(on_breakpoints);
  return os.str();
}

}  // namespace aerolpv
