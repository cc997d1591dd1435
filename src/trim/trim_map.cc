// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/trim/trim_map.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <ostream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/core/json_number.h"

namespace aerolpv {
namespace {

using units::kRadToDeg;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr size_t kMaxPoints = 10'000'000;

void check_axis(std::string_view name, const std::vector<double>& v) {
  if (v.empty()) throw InputError(fmt::format("TrimMapOptions.{} is empty: the grid needs at least one value", name));
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw InputError(fmt::format("TrimMapOptions.{}[{}] = {} is not a finite number", name, i, v[i]));
    }
    if (i > 0 && !(v[i] > v[i - 1])) {
      throw InputError(fmt::format("TrimMapOptions.{} must be strictly increasing: [{}] = {} follows {}",
                                   name, i, v[i], v[i - 1]));
    }
  }
}

/// The axis value closest to x.
size_t nearest_index(const std::vector<double>& axis, double x) {
  size_t best = 0;
  for (size_t i = 1; i < axis.size(); ++i) {
    if (std::abs(axis[i] - x) < std::abs(axis[best] - x)) best = i;
  }
  return best;
}

TrimMapReason reason_of_limit(const std::string& limit) {
  if (limit.rfind("elevator", 0) == 0) return TrimMapReason::kElevatorLimit;
  if (limit.rfind("stabilizer", 0) == 0) return TrimMapReason::kStabilizerLimit;
  if (limit == "thrust_max") return TrimMapReason::kThrustMax;
  if (limit == "thrust_idle") return TrimMapReason::kThrustIdle;
  return TrimMapReason::kAlphaRange;
}

std::string num_or_empty(double v, const char* fmt_spec) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(fmt_spec), v) : std::string();
}

}  // namespace

std::string_view to_string(TrimMapReason reason) { return enum_name(reason); }

TrimMapReason primary_reason(const Aircraft& ac, const TrimResult& r) {
  if (!r.converged) return TrimMapReason::kNotConverged;
  if (r.violations.empty()) return TrimMapReason::kAcceptable;
  const AircraftLimits& l = ac.limits;
  TrimMapReason best = TrimMapReason::kNotConverged;
  double best_rel = -1.0;
  for (const TrimLimitViolation& v : r.violations) {
    const TrimMapReason reason = reason_of_limit(v.limit);
    double width = 1.0;
    switch (reason) {
      case TrimMapReason::kElevatorLimit:
        width = (l.elevator_max_rad - l.elevator_min_rad) * kRadToDeg;
        break;
      case TrimMapReason::kStabilizerLimit:
        width = (l.stabilizer_max_rad - l.stabilizer_min_rad) * kRadToDeg;
        break;
      case TrimMapReason::kThrustMax:
      case TrimMapReason::kThrustIdle:
        width = r.thrust_max_n - r.thrust_idle_n;
        break;
      default:
        width = (l.alpha_max_rad - l.alpha_min_rad) * kRadToDeg;
        break;
    }
    const double rel = v.excess / std::max(width, 1e-12);
    if (rel > best_rel) {
      best_rel = rel;
      best = reason;
    }
  }
  return best;
}

void TrimMapOptions::Validate() const {
  check_axis("alpha_rad", alpha_rad);
  check_axis("speed_m_s", speed_m_s);
  check_axis("altitude_m", altitude_m);
  const double total = static_cast<double>(alpha_rad.size()) * static_cast<double>(speed_m_s.size()) *
                       static_cast<double>(altitude_m.size());
  if (total > static_cast<double>(kMaxPoints)) {
    throw InputError(fmt::format("the trim map grid has {} x {} x {} = {:.0f} points, more than the allowed {}",
                                 alpha_rad.size(), speed_m_s.size(), altitude_m.size(), total, kMaxPoints));
  }
  if (threads < 0 || threads > 1024) {
    throw InputError(fmt::format("TrimMapOptions.threads = {} is outside the allowed range [0, 1024] (0 = all)", threads));
  }
  trim.Validate();
  if (trim.initial_guess || trim.initial_alpha_rad) {
    throw InputError("TrimMapOptions.trim.initial_guess must be unset: the map warm-starts each point itself");
  }
}

TrimMapResult compute_trim_map(const Aircraft& ac, const AeroOptions& aero, const TrimMapOptions& options) {
  options.Validate();
  const AircraftLimits& l = ac.limits;
  for (size_t i = 0; i < options.altitude_m.size(); ++i) {
    require_in_range(fmt::format("TrimMapOptions.altitude_m[{}]", i), options.altitude_m[i], l.altitude_min_m,
                     l.altitude_max_m, "m");
  }
  for (size_t i = 0; i < options.alpha_rad.size(); ++i) {
    const double a = options.alpha_rad[i];
    if (a < l.alpha_min_rad || a > l.alpha_max_rad) {
      throw InputError(fmt::format("TrimMapOptions.alpha_rad[{}] = {:.6g} deg is outside the aero data range "
                                   "[{:.6g}, {:.6g}] deg",
                                   i, a * kRadToDeg, l.alpha_min_rad * kRadToDeg, l.alpha_max_rad * kRadToDeg));
    }
  }
  for (size_t i = 0; i < options.speed_m_s.size(); ++i) {
    require_positive(fmt::format("TrimMapOptions.speed_m_s[{}]", i), options.speed_m_s[i], "m/s");
  }

  const auto t0 = std::chrono::steady_clock::now();
  TrimMapResult map;
  map.alpha_rad = options.alpha_rad;
  map.speed_m_s = options.speed_m_s;
  map.altitude_m = options.altitude_m;
  const size_t na = map.alpha_rad.size(), nv = map.speed_m_s.size(), nh = map.altitude_m.size();
  const size_t total = na * nv * nh;
  map.points.resize(total);
  for (size_t ih = 0; ih < nh; ++ih) {
    for (size_t iv = 0; iv < nv; ++iv) {
      for (size_t ia = 0; ia < na; ++ia) {
        TrimMapPoint& p = map.points[map.index(ia, iv, ih)];
        p.alpha_rad = map.alpha_rad[ia];
        p.speed_m_s = map.speed_m_s[iv];
        p.altitude_m = map.altitude_m[ih];
        p.controls = {kNaN, kNaN, kNaN};
        p.residual_norm = kNaN;
      }
    }
  }

  int threads = options.threads;
#ifdef _OPENMP
  if (threads == 0) threads = omp_get_max_threads();
#else
  threads = 1;
#endif
  threads = std::max(1, threads);
  map.threads = threads;

  size_t done = 0;  // points finished, guarded by the progress critical section
  std::atomic<bool> stop{false};
  std::exception_ptr callback_error;
  const auto lines = static_cast<long long>(nh * nv);
  auto cancelled = [&] {
    return stop.load(std::memory_order_relaxed) || (options.cancel && options.cancel->load(std::memory_order_relaxed));
  };

#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long long line = 0; line < lines; ++line) {
    const size_t ih = static_cast<size_t>(line) / nv;
    const size_t iv = static_cast<size_t>(line) % nv;
    const double h = map.altitude_m[ih];
    const double speed = map.speed_m_s[iv];
    const double mach = speed / isa(h).speed_of_sound_m_s;
    const bool mach_ok = mach >= l.mach_min && mach <= l.mach_max;
    TrimOptions topt = options.trim;
    size_t finished = 0;
    for (size_t ia = 0; ia < na; ++ia) {
      if (cancelled()) break;
      TrimMapPoint& p = map.points[map.index(ia, iv, ih)];
      ++finished;
      if (!mach_ok) {
        p.reason = TrimMapReason::kMachRange;
        continue;
      }
      try {
        const TrimResult r = trim_scheduling_point(ac, aero, p.alpha_rad, speed, h, topt);
        p.converged = r.converged;
        p.acceptable = r.acceptable;
        p.reason = primary_reason(ac, r);
        p.controls = r.controls;
        p.residual_norm = r.residual_norm;
        p.iterations = r.iterations;
        p.violations = r.violations;
        if (options.warm_start && r.converged) topt.initial_guess = r.controls;
      } catch (const std::exception&) {
        // Unreachable after the checks above; recorded rather than thrown
        // out of the parallel region.
        p.reason = TrimMapReason::kNotConverged;
      }
    }
    if (options.progress && finished > 0) {
#pragma omp critical(aerolpv_trim_map_progress)
      {
        done += finished;  // inside the critical section: reports are monotone
        if (!callback_error) {
          try {
            options.progress(done, total);
          } catch (...) {
            callback_error = std::current_exception();
            stop.store(true);
          }
        }
      }
    }
  }
  if (callback_error) std::rethrow_exception(callback_error);

  for (const TrimMapPoint& p : map.points) {
    ++map.reason_counts[static_cast<size_t>(p.reason)];
    if (p.converged) ++map.converged;
    if (p.acceptable) ++map.acceptable;
  }
  map.cancelled = map.count(TrimMapReason::kNotComputed) > 0;
  map.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  map.message = map.cancelled
                    ? fmt::format("cancelled: {} of {} points computed", total - map.count(TrimMapReason::kNotComputed), total)
                    : fmt::format("{} points computed", total);
  return map;
}

const TrimMapPoint& TrimMapResult::nearest(double alpha, double speed, double altitude) const {
  if (points.empty()) throw InputError("TrimMapResult::nearest: the map is empty");
  return at(nearest_index(alpha_rad, alpha), nearest_index(speed_m_s, speed), nearest_index(altitude_m, altitude));
}

double TrimMapResult::acceptable_fraction() const {
  return points.empty() ? 0.0 : static_cast<double>(acceptable) / static_cast<double>(points.size());
}

double TrimMapResult::acceptable_fraction(size_t ih) const {
  const size_t per = alpha_rad.size() * speed_m_s.size();
  if (ih >= altitude_m.size() || per == 0) return 0.0;
  size_t n = 0;
  for (size_t k = ih * per; k < (ih + 1) * per; ++k) n += points[k].acceptable ? 1 : 0;
  return static_cast<double>(n) / static_cast<double>(per);
}

std::string TrimMapResult::BriefReport() const {
  return fmt::format("trim map {} x {} x {} (alpha x speed x altitude): {} acceptable ({:.2f} %), {} converged, "
                     "{} not converged, {} outside the Mach range{}; {:.2f} s on {} thread(s)",
                     alpha_rad.size(), speed_m_s.size(), altitude_m.size(), acceptable,
                     100.0 * acceptable_fraction(), converged, count(TrimMapReason::kNotConverged),
                     count(TrimMapReason::kMachRange), cancelled ? ", CANCELLED" : "", wall_time_s, threads);
}

std::string TrimMapResult::FullReport() const {
  std::ostringstream os;
  os << "Trim map report\n";
  os << fmt::format("  status            {}\n", message);
  auto axis = [&](const char* name, const std::vector<double>& v, double scale, const char* unit) {
    if (v.empty()) return;
    os << fmt::format("  {:<17} {} values, {:.4g} .. {:.4g} {}\n", name, v.size(), v.front() * scale,
                      v.back() * scale, unit);
  };
  axis("alpha", alpha_rad, kRadToDeg, "deg");
  axis("speed", speed_m_s, 1.0, "m/s");
  axis("altitude", altitude_m, 1.0, "m");
  os << fmt::format("  points            {}\n  converged         {}\n  acceptable        {} ({:.3f} %)\n",
                    points.size(), converged, acceptable, 100.0 * acceptable_fraction());
  for (int k = 0; k < kNumTrimMapReasons; ++k) {
    os << fmt::format("    {:<17} {}\n", to_string(static_cast<TrimMapReason>(k)), reason_counts[static_cast<size_t>(k)]);
  }
  for (size_t ih = 0; ih < altitude_m.size(); ++ih) {
    os << fmt::format("  at {:8.1f} m      {:.3f} % acceptable\n", altitude_m[ih], 100.0 * acceptable_fraction(ih));
  }
  os << fmt::format("  wall time         {:.3f} s on {} thread(s)\n", wall_time_s, threads);
  return os.str();
}

nlohmann::json TrimMapResult::to_json(bool with_points) const {
  const auto num = [](double v) { return json_number(v); };
  auto arr = [&](const std::vector<double>& v, double scale) {
    nlohmann::json a = nlohmann::json::array();
    for (double x : v) a.push_back(num(x * scale));
    return a;
  };
  nlohmann::json j;
  j["alpha_deg"] = arr(alpha_rad, kRadToDeg);
  j["speed_m_s"] = arr(speed_m_s, 1.0);
  j["altitude_m"] = arr(altitude_m, 1.0);
  j["points"] = points.size();
  j["converged"] = converged;
  j["acceptable"] = acceptable;
  j["acceptable_fraction"] = num(acceptable_fraction());
  nlohmann::json by_alt = nlohmann::json::array();
  for (size_t ih = 0; ih < altitude_m.size(); ++ih) {
    by_alt.push_back({{"altitude_m", num(altitude_m[ih])}, {"acceptable_fraction", num(acceptable_fraction(ih))}});
  }
  j["by_altitude"] = by_alt;
  nlohmann::json counts = nlohmann::json::object();
  for (int k = 0; k < kNumTrimMapReasons; ++k) {
    counts[std::string(to_string(static_cast<TrimMapReason>(k)))] = reason_counts[static_cast<size_t>(k)];
  }
  j["reason_counts"] = counts;
  j["threads"] = threads;
  j["wall_time_s"] = num(wall_time_s);
  j["cancelled"] = cancelled;
  j["message"] = message;
  if (with_points) {
    nlohmann::json pts = nlohmann::json::array();
    for (const TrimMapPoint& p : points) {
      nlohmann::json v = nlohmann::json::array();
      for (const TrimLimitViolation& x : p.violations) v.push_back(x.describe());
      pts.push_back({{"alpha_deg", num(p.alpha_rad * kRadToDeg)},
                     {"speed_m_s", num(p.speed_m_s)},
                     {"altitude_m", num(p.altitude_m)},
                     {"converged", p.converged},
                     {"acceptable", p.acceptable},
                     {"reason", std::string(to_string(p.reason))},
                     {"elevator_deg", num(p.controls.elevator_rad * kRadToDeg)},
                     {"stabilizer_deg", num(p.controls.stabilizer_rad * kRadToDeg)},
                     {"thrust_n", num(p.controls.thrust_n)},
                     {"residual_norm", num(p.residual_norm)},
                     {"iterations", p.iterations},
                     {"violations", v}});
    }
    j["point_list"] = pts;
  }
  return j;
}

void write_trim_map_csv(const TrimMapResult& map, std::ostream& out) {
  out << "alpha_deg,speed_m_s,altitude_m,converged,acceptable,reason,elevator_deg,stabilizer_deg,thrust_n,"
         "residual_norm,iterations,violations\n";
  std::string line;
  for (const TrimMapPoint& p : map.points) {
    std::string viol;
    for (size_t k = 0; k < p.violations.size(); ++k) {
      if (k > 0) viol += "; ";
      viol += p.violations[k].describe();
    }
    line = fmt::format("{},{},{},{},{},{},{},{},{},{},{},\"{}\"\n", num_or_empty(p.alpha_rad * kRadToDeg, "{:.10g}"),
                       num_or_empty(p.speed_m_s, "{:.10g}"), num_or_empty(p.altitude_m, "{:.10g}"),
                       p.converged ? 1 : 0, p.acceptable ? 1 : 0, to_string(p.reason),
                       num_or_empty(p.controls.elevator_rad * kRadToDeg, "{:.10g}"),
                       num_or_empty(p.controls.stabilizer_rad * kRadToDeg, "{:.10g}"),
                       num_or_empty(p.controls.thrust_n, "{:.10g}"), num_or_empty(p.residual_norm, "{:.3e}"),
                       p.iterations, viol);
    out << line;
  }
}

}  // namespace aerolpv
