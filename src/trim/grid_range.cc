// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/trim/grid_range.h"

#include <charconv>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv {
namespace {

std::string_view trim_spaces(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

double parse_number(std::string_view token, std::string_view what, std::string_view whole) {
  const std::string_view t = trim_spaces(token);
  std::string_view digits = t;
  if (!digits.empty() && digits.front() == '+') {
    digits.remove_prefix(1);
    // "+-1" and "++1" are not numbers (from_chars would take the "-1").
    if (!digits.empty() && (digits.front() == '+' || digits.front() == '-')) digits = {};
  }
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (t.empty() || ec != std::errc() || ptr != digits.data() + digits.size() || !std::isfinite(v)) {
    throw InputError(fmt::format("range '{}': {} '{}' is not a finite number (expected start:stop:step, "
                                 "e.g. -2:12:0.1, or a single number)",
                                 whole, what, t));
  }
  return v;
}

void append_item(std::string_view item, std::string_view whole, std::vector<double>& out) {
  const size_t c1 = item.find(':');
  if (c1 == std::string_view::npos) {
    out.push_back(parse_number(item, "value", whole));
    return;
  }
  const size_t c2 = item.find(':', c1 + 1);
  if (c2 == std::string_view::npos || item.find(':', c2 + 1) != std::string_view::npos) {
    throw InputError(fmt::format("range '{}': '{}' must be start:stop:step (three numbers)", whole, trim_spaces(item)));
  }
  const double start = parse_number(item.substr(0, c1), "start", whole);
  const double stop = parse_number(item.substr(c1 + 1, c2 - c1 - 1), "stop", whole);
  const double step = parse_number(item.substr(c2 + 1), "step", whole);
  if (!(step > 0.0)) throw InputError(fmt::format("range '{}': step = {} must be positive", whole, step));
  if (start > stop) {
    throw InputError(fmt::format("range '{}': start = {} is greater than stop = {}", whole, start, stop));
  }
  const double span = (stop - start) / step;
  if (!(span < static_cast<double>(kMaxRangePoints))) {
    throw InputError(fmt::format("range '{}' has more than {} points (step {} over [{}, {}])", whole,
                                 kMaxRangePoints, step, start, stop));
  }
  const auto n = static_cast<size_t>(std::floor(span + 1e-9)) + 1;
  if (out.size() + n > kMaxRangePoints) {
    throw InputError(fmt::format("range '{}' has more than {} points", whole, kMaxRangePoints));
  }
  for (size_t i = 0; i < n; ++i) out.push_back(start + static_cast<double>(i) * step);
  // Snap the last value to stop when it is stop within step / 1e9.
  if (std::abs(out.back() - stop) <= step * 1e-9) out.back() = stop;
}

}  // namespace

std::vector<double> parse_range(std::string_view text) {
  if (trim_spaces(text).empty()) {
    throw InputError("range '' is empty (expected start:stop:step, e.g. -2:12:0.1, or a single number)");
  }
  std::vector<double> out;
  size_t pos = 0;
  while (true) {
    const size_t comma = text.find(',', pos);
    const std::string_view item = text.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
    append_item(item, text, out);
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  for (size_t i = 1; i < out.size(); ++i) {
    if (!(out[i] > out[i - 1])) {
      throw InputError(fmt::format("range '{}' is not strictly increasing: {} follows {}", text, out[i], out[i - 1]));
    }
  }
  return out;
}

}  // namespace aerolpv
