// SPDX-License-Identifier: Apache-2.0
#include "trim_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <fmt/format.h>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/scalar.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv::trim_internal {
namespace {

using units::kRadToDeg;
using Ad3 = AutoDiffN<3>;

/// Residual and its Jacobian with respect to the scaled unknowns.
struct Evaluation {
  Eigen::Vector3d r;
  Eigen::Matrix3d j;
  double norm;
  LookupCounter counter;  ///< the lookups outside the data at this point
};

Evaluation evaluate(const Aircraft& ac, const AeroOptions& aero, const TrimProblem& prob,
                    const Eigen::Vector3d& p) {
  const Ad3 p0 = make_variable<Ad3>(p(0), 3, 0);
  const Ad3 p1 = make_variable<Ad3>(p(1), 3, 1);
  const Ad3 thrust = make_variable<Ad3>(p(2), 3, 2) * prob.thrust_scale_n;
  StateVector<Ad3> x;
  InputVector<Ad3> u;
  x(StateIndex::kPitchRate) = Ad3(prob.pitch_rate_rad_s);
  x(StateIndex::kSpeed) = Ad3(prob.speed_m_s);
  x(StateIndex::kAltitude) = Ad3(prob.altitude_m);
  u(InputIndex::kThrust) = thrust;
  if (prob.alpha_free) {
    x(StateIndex::kAlpha) = p0;
    x(StateIndex::kPitch) = p0 + prob.gamma_rad;
    const int fixed = prob.fixed == FixedEffector::kElevator ? InputIndex::kElevator : InputIndex::kStabilizer;
    const int free = prob.fixed == FixedEffector::kElevator ? InputIndex::kStabilizer : InputIndex::kElevator;
    u(fixed) = Ad3(prob.fixed_value_rad);
    u(free) = p1;
  } else if (prob.q_free) {
    x(StateIndex::kAlpha) = Ad3(prob.alpha_rad);
    x(StateIndex::kPitch) = Ad3(prob.alpha_rad + prob.gamma_rad);
    x(StateIndex::kPitchRate) = p1;
    u(InputIndex::kElevator) = p0;
    u(InputIndex::kStabilizer) = Ad3(prob.fixed_value_rad);
  } else {
    x(StateIndex::kAlpha) = Ad3(prob.alpha_rad);
    x(StateIndex::kPitch) = Ad3(prob.alpha_rad + prob.gamma_rad);
    u(InputIndex::kElevator) = p0;
    u(InputIndex::kStabilizer) = p1;
  }
  Evaluation e;
  const StateVector<Ad3> f = longitudinal_derivatives<Ad3>(ac, aero, x, u, &e.counter);
  const Eigen::Vector3d s = residual_scales(ac, prob.speed_m_s);
  const Ad3* rows[3] = {&f(StateIndex::kSpeed), &f(StateIndex::kAlpha), &f(StateIndex::kPitchRate)};
  for (int i = 0; i < 3; ++i) {
    e.r(i) = rows[i]->value() * s(i);
    e.j.row(i) = rows[i]->derivatives().transpose() * s(i);
  }
  e.norm = e.r.norm();
  if (!std::isfinite(e.norm)) e.norm = std::numeric_limits<double>::infinity();
  return e;
}

/// Keeps alpha inside the data range (the tables are held constant beyond
/// it, which would give a flat, meaningless residual).
Eigen::Vector3d project(const TrimProblem& prob, Eigen::Vector3d p) {
  if (prob.alpha_free) p(0) = std::clamp(p(0), prob.alpha_lo_rad, prob.alpha_hi_rad);
  return p;
}

struct NewtonOutcome {
  Eigen::Vector3d p;
  Eigen::Vector3d r;
  double norm;
  int iterations;
  LookupCounter counter;  ///< of the evaluation at p
};

/// Newton with a backtracking (Armijo) line search on ||r||; when the Newton
/// direction is singular or gives no decrease, a Levenberg-Marquardt step
/// with increasing damping. Stops at the tolerance, after max_iterations, or
/// when neither step decreases the residual.
NewtonOutcome newton(const Aircraft& ac, const AeroOptions& aero, const TrimProblem& prob,
                     const Eigen::Vector3d& start, const TrimOptions& opt) {
  Eigen::Vector3d p = project(prob, start);
  Evaluation e = evaluate(ac, aero, prob, p);
  int it = 0;
  for (; it < opt.max_iterations && e.norm > opt.tolerance && std::isfinite(e.norm); ++it) {
    bool improved = false;
    auto try_step = [&](const Eigen::Vector3d& step, double lambda) {
      if (!step.allFinite()) return false;
      const Eigen::Vector3d trial = project(prob, p + lambda * step);
      const Evaluation et = evaluate(ac, aero, prob, trial);
      if (et.norm < (1.0 - 1e-4 * lambda) * e.norm) {
        p = trial;
        e = et;
        return true;
      }
      return false;
    };
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(e.j);
    if (lu.rank() == 3) {
      const Eigen::Vector3d step = lu.solve(-e.r);
      for (double lambda = 1.0; lambda > 1e-4 && !improved; lambda *= 0.5) {
        improved = try_step(step, lambda);
      }
    }
    if (!improved) {
      // Levenberg-Marquardt: (J'J + mu diag(J'J)) step = -J'r, mu increasing.
      const Eigen::Matrix3d h = e.j.transpose() * e.j;
      const Eigen::Vector3d g = e.j.transpose() * e.r;
      Eigen::Vector3d d = h.diagonal().cwiseMax(1e-12 * std::max(1.0, h.diagonal().maxCoeff()));
      for (double mu = 1e-4; mu < 1e8 && !improved; mu *= 10.0) {
        Eigen::Matrix3d hm = h;
        hm.diagonal() += mu * d;
        const Eigen::Vector3d step = hm.ldlt().solve(-g);
        improved = try_step(step, 1.0);
      }
    }
    if (!improved) break;
  }
  return {p, e.r, e.norm, it, std::move(e.counter)};
}

}  // namespace

Eigen::Vector3d residual_scales(const Aircraft& ac, double speed_m_s) {
  const double g = units::kStandardGravity;
  const AircraftParams& p = ac.params;
  return {1.0 / g, speed_m_s / g, p.iyy_kg_m2 / (p.mass_kg * g * p.mean_chord_m)};
}

double thrust_scale(const Aircraft& ac) {
  return ac.params.mass_kg * units::kStandardGravity / ac.params.engines;
}

void state_and_input(const TrimProblem& prob, const Eigen::Vector3d& p, StateVectord& x,
                     InputVectord& u) {
  x(StateIndex::kPitchRate) = prob.pitch_rate_rad_s;
  x(StateIndex::kSpeed) = prob.speed_m_s;
  x(StateIndex::kAltitude) = prob.altitude_m;
  u(InputIndex::kThrust) = p(2) * prob.thrust_scale_n;
  if (prob.alpha_free) {
    x(StateIndex::kAlpha) = p(0);
    x(StateIndex::kPitch) = p(0) + prob.gamma_rad;
    const bool elevator_fixed = prob.fixed == FixedEffector::kElevator;
    u(InputIndex::kElevator) = elevator_fixed ? prob.fixed_value_rad : p(1);
    u(InputIndex::kStabilizer) = elevator_fixed ? p(1) : prob.fixed_value_rad;
  } else if (prob.q_free) {
    x(StateIndex::kAlpha) = prob.alpha_rad;
    x(StateIndex::kPitch) = prob.alpha_rad + prob.gamma_rad;
    x(StateIndex::kPitchRate) = p(1);
    u(InputIndex::kElevator) = p(0);
    u(InputIndex::kStabilizer) = prob.fixed_value_rad;
  } else {
    x(StateIndex::kAlpha) = prob.alpha_rad;
    x(StateIndex::kPitch) = prob.alpha_rad + prob.gamma_rad;
    u(InputIndex::kElevator) = p(0);
    u(InputIndex::kStabilizer) = p(1);
  }
}

Eigen::Vector3d unknowns_of(const TrimProblem& prob, double alpha_rad, const Input& u) {
  const double t = u.thrust_n / prob.thrust_scale_n;
  if (prob.q_free) return {u.elevator_rad, prob.pitch_rate_rad_s, t};
  if (!prob.alpha_free) return {u.elevator_rad, u.stabilizer_rad, t};
  const double free = prob.fixed == FixedEffector::kElevator ? u.stabilizer_rad : u.elevator_rad;
  return {alpha_rad, free, t};
}

SolveOutcome solve(const Aircraft& ac, const AeroOptions& aero, const TrimProblem& prob,
                   const GuessList& guesses, const TrimOptions& options) {
  SolveOutcome best;
  best.norm = std::numeric_limits<double>::infinity();
  const int max_starts = std::min(guesses.size, options.max_restarts + 1);
  for (int k = 0; k < max_starts; ++k) {
    const NewtonOutcome o = newton(ac, aero, prob, guesses.items[static_cast<size_t>(k)], options);
    best.starts = k + 1;
    if (k == 0 || o.norm < best.norm) {
      best.p = o.p;
      best.r = o.r;
      best.norm = o.norm;
      best.iterations = o.iterations;
      best.counter = o.counter;
      best.counted = true;
    }
    if (o.norm <= options.tolerance) break;
  }
  best.converged = std::isfinite(best.norm) && best.norm <= options.tolerance;
  return best;
}

PhysicsEstimate physics_estimate(const Aircraft& ac, double speed_m_s, double altitude_m,
                                 double gamma_rad, double load_factor) {
  const AircraftParams& p = ac.params;
  const AtmosphereState<double> atm = isa(altitude_m);
  const double qs = 0.5 * atm.density_kg_m3 * speed_m_s * speed_m_s * p.wing_area_m2;
  const double mach = speed_m_s / atm.speed_of_sound_m_s;
  const double weight = p.mass_kg * units::kStandardGravity;
  const double cl_req = load_factor * weight / qs;
  // Invert CL_basic(alpha_w, M) = CL_req by scanning the alpha range.
  const double lo = ac.limits.alpha_min_rad, hi = ac.limits.alpha_max_rad;
  // The model's static lift with the controls at zero (the Hanke 747:
  // CL_basic(alpha_w, M)).
  auto condition = [&](double alpha) {
    return AeroCondition<double>{alpha, 0.0, speed_m_s, altitude_m, mach, 0.0, 0.0, atm.density_kg_m3};
  };
  auto cl_at = [&](double alpha) { return ac.aero->lift_estimate(p, condition(alpha)); };
  // A coarse scan for the first bracket, then regula falsi (Illinois) in it:
  // about 8 lift evaluations instead of a fine scan's 20-60.
  double alpha = 0.5 * (lo + hi);
  bool found = false;
  const int n = 12;
  double a0 = lo, c0 = cl_at(lo) - cl_req;
  for (int i = 1; i <= n && !found; ++i) {
    const double a1 = lo + (hi - lo) * i / n;
    const double c1 = cl_at(a1) - cl_req;
    if (c0 * c1 <= 0.0 && c1 != c0) {
      double al = a0, cl_lo = c0, ah = a1, cl_hi = c1;
      int side = 0;
      for (int it = 0; it < 4; ++it) {
        const double am = al - cl_lo * (ah - al) / (cl_hi - cl_lo);
        const double cm = cl_at(am) - cl_req;
        if (cm * cl_lo > 0.0) {
          al = am;
          cl_lo = cm;
          if (side == -1) cl_hi *= 0.5;
          side = -1;
        } else {
          ah = am;
          cl_hi = cm;
          if (side == 1) cl_lo *= 0.5;
          side = 1;
        }
        if (cl_hi == cl_lo) break;
      }
      alpha = al - cl_lo * (ah - al) / (cl_hi - cl_lo);
      if (!std::isfinite(alpha)) alpha = 0.5 * (al + ah);
      found = true;
    }
    a0 = a1;
    c0 = c1;
  }
  if (!found) alpha = cl_req < cl_at(lo) ? lo : hi - 2.0 * units::kDegToRad;
  const double cd = ac.aero->drag_estimate(p, condition(alpha), cl_req, load_factor);
  const double thrust_total = qs * cd + weight * std::sin(gamma_rad);
  // thrust per engine / (weight per engine) = total thrust / weight
  return {alpha, thrust_total / weight};
}

double load_factor_estimate(const Aircraft& ac, double alpha_rad, double speed_m_s, double altitude_m) {
  const AtmosphereState<double> atm = isa(altitude_m);
  const double qs = 0.5 * atm.density_kg_m3 * speed_m_s * speed_m_s * ac.params.wing_area_m2;
  const double mach = speed_m_s / atm.speed_of_sound_m_s;
  const double cl = ac.aero->lift_estimate(
      ac.params, AeroCondition<double>{alpha_rad, 0.0, speed_m_s, altitude_m, mach, 0.0, 0.0, atm.density_kg_m3});
  return cl * qs / (ac.params.mass_kg * units::kStandardGravity);
}

TrimResult finish_result(const Aircraft& ac, const AeroOptions& aero, const TrimProblem& prob,
                         const SolveOutcome& o, TrimMode mode, bool with_message) {
  TrimResult result;
  result.mode = mode;
  StateVectord x;
  InputVectord u;
  state_and_input(prob, o.p, x, u);
  result.state = State::from_vector(x);
  result.controls = Input::from_vector(u);
  result.residual = o.r;
  result.residual_norm = o.norm;
  result.iterations = o.iterations;
  result.starts = o.starts;
  result.converged = o.converged;
  result.gamma_rad = prob.gamma_rad;
  result.climb_rate_m_s = prob.speed_m_s * std::sin(prob.gamma_rad);
  result.load_factor = pull_up_load_factor(prob.q_free ? o.p(1) : prob.pitch_rate_rad_s, prob.speed_m_s,
                                           prob.gamma_rad);
  if (prob.alpha_free) result.fixed_effector = prob.fixed;
  if (o.counted) {  // the solver's own evaluation at the solution: the same lookups
    result.clamped_lookups = o.counter.clamped;
    result.first_outside = o.counter.first;
  } else if (x.allFinite() && u.allFinite()) {
    LookupCounter counter;
    (void)longitudinal_derivatives<double>(ac, aero, x, u, &counter);
    result.clamped_lookups = counter.clamped;
    result.first_outside = counter.first;
  }
  check_trim_limits(ac, result);
  if (!with_message) return result;
  if (!result.converged) {
    const bool pinned = prob.alpha_free && (o.p(0) <= prob.alpha_lo_rad || o.p(0) >= prob.alpha_hi_rad);
    if (!std::isfinite(o.norm)) {
      result.message = fmt::format("did not converge: residual not finite after {} starts", o.starts);
    } else if (pinned) {
      result.message = fmt::format(
          "did not converge: residual {:.3e} g after {} starts, alpha pinned at the end of the "
          "data range ({:.2f} deg): no trim with alpha in [{:.2f}, {:.2f}] deg",
          o.norm, o.starts, o.p(0) * kRadToDeg, prob.alpha_lo_rad * kRadToDeg,
          prob.alpha_hi_rad * kRadToDeg);
    } else {
      result.message = fmt::format("did not converge: residual {:.3e} g after {} starts", o.norm, o.starts);
    }
  } else if (!result.acceptable) {
    result.message = fmt::format("converged outside the limits ({} violated)", result.violations.size());
  } else {
    result.message = "converged inside all limits";
  }
  return result;
}

}  // namespace aerolpv::trim_internal
