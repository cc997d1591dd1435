// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/scheduling_grid.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/model/state.h"

namespace aerolpv {

AxisPosition locate_on_axis(const std::vector<double>& axis, double x) {
  AxisPosition p;
  const size_t n = axis.size();
  if (n <= 1) {
    p.below = n == 1 && x < axis[0];
    p.above = n == 1 && x > axis[0];
    return p;
  }
  if (!(x > axis.front())) {  // also NaN
    p.lower = 0;
    p.upper = 1;
    p.t = 0.0;
    p.below = x < axis.front() || std::isnan(x);
    return p;
  }
  if (x >= axis.back()) {
    p.lower = n - 2;
    p.upper = n - 1;
    p.t = 1.0;
    p.above = x > axis.back();
    return p;
  }
  const auto it = std::upper_bound(axis.begin(), axis.end(), x);
  p.upper = static_cast<size_t>(it - axis.begin());
  p.lower = p.upper - 1;
  p.t = (x - axis[p.lower]) / (axis[p.upper] - axis[p.lower]);
  return p;
}

std::array<size_t, 3> SchedulingGrid::subscripts(size_t p) const {
  const size_t na = alpha_rad.size(), nv = speed_m_s.size();
  return {p % na, (p / na) % nv, p / (na * nv)};
}

Eigen::Vector3d SchedulingGrid::point(size_t p) const {
  const std::array<size_t, 3> s = subscripts(p);
  return {alpha_rad[s[0]], speed_m_s[s[1]], altitude_m[s[2]]};
}

bool SchedulingGrid::contains(const Eigen::Vector3d& z) const {
  return z(SchedulingIndex::kAlpha) >= alpha_rad.front() && z(SchedulingIndex::kAlpha) <= alpha_rad.back() && z(SchedulingIndex::kSpeed) >= speed_m_s.front() &&
         z(SchedulingIndex::kSpeed) <= speed_m_s.back() && z(SchedulingIndex::kAltitude) >= altitude_m.front() && z(SchedulingIndex::kAltitude) <= altitude_m.back();
}

GridCell locate_cell(const std::vector<double>& alpha_rad, const std::vector<double>& speed_m_s,
                     const std::vector<double>& altitude_m, const Eigen::Vector3d& z) {
  const AxisPosition pa = locate_on_axis(alpha_rad, z(SchedulingIndex::kAlpha));
  const AxisPosition pv = locate_on_axis(speed_m_s, z(SchedulingIndex::kSpeed));
  const AxisPosition ph = locate_on_axis(altitude_m, z(SchedulingIndex::kAltitude));
  const auto index = [&](size_t i, size_t j, size_t k) {
    return i + alpha_rad.size() * (j + speed_m_s.size() * k);
  };
  GridCell cell;
  const AxisPosition* pos[3] = {&pa, &pv, &ph};
  const char* names[3] = {"alpha", "speed", "altitude"};
  for (int d = 0; d < 3; ++d) {
    if (pos[d]->below || pos[d]->above) {
      cell.clamped = true;
      cell.clamped_axis = fmt::format("{} {} the grid", names[d], pos[d]->below ? "below" : "above");
      break;
    }
  }
  for (int c = 0; c < 8; ++c) {
    double w = 1.0;
    size_t sub[3];
    for (int d = 0; d < 3; ++d) {
      const bool up = ((c >> d) & 1) != 0;
      w *= up ? pos[d]->t : 1.0 - pos[d]->t;
      sub[d] = up ? pos[d]->upper : pos[d]->lower;
    }
    if (!(w > 0.0)) continue;
    cell.index[static_cast<size_t>(cell.count)] = index(sub[0], sub[1], sub[2]);
    cell.weight[static_cast<size_t>(cell.count)] = w;
    ++cell.count;
  }
  return cell;
}

void SchedulingGrid::Validate(std::string_view owner) const {
  const std::vector<double>* axes[3] = {&alpha_rad, &speed_m_s, &altitude_m};
  const char* names[3] = {"alpha_rad", "speed_m_s", "altitude_m"};
  for (int d = 0; d < 3; ++d) {
    const std::vector<double>& a = *axes[d];
    if (a.empty()) throw InputError(fmt::format("{}.{} is empty: give at least one grid value", owner, names[d]));
    for (size_t i = 0; i < a.size(); ++i) {
      if (!std::isfinite(a[i])) {
        throw InputError(fmt::format("{}.{}[{}] = {} is not a finite number", owner, names[d], i, a[i]));
      }
      if (i > 0 && !(a[i] > a[i - 1])) {
        throw InputError(fmt::format("{}.{} must be strictly increasing: [{}] = {} follows [{}] = {}", owner,
                                     names[d], i, a[i], i - 1, a[i - 1]));
      }
    }
  }
}

std::vector<double> linspace_step(double first, double last, double step) {
  std::vector<double> out;
  if (!(step > 0.0) || !(last >= first)) return {first};
  const double n = std::floor((last - first) / step + 1e-9);
  for (long i = 0; i <= static_cast<long>(n); ++i) out.push_back(first + static_cast<double>(i) * step);
  return out;
}

std::vector<double> with_value_inserted(std::vector<double> values, double x) {
  const double scale = std::max(1.0, std::abs(x));
  for (double& v : values) {
    if (std::abs(v - x) <= 1e-9 * scale) {
      v = x;  // snap the breakpoint onto x exactly
      return values;
    }
  }
  values.insert(std::upper_bound(values.begin(), values.end(), x), x);
  return values;
}

}  // namespace aerolpv
