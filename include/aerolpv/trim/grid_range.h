// SPDX-License-Identifier: Apache-2.0
/// @file
/// Parsing grid axes for the command line (`--alpha -2:12:0.1`,
/// `--speed 120:300:1`, `--altitude 7000` or `--altitude 7000,9000,10000`).
/// The numbers are returned in the unit they were written in; the caller
/// converts (e.g. alpha degrees to radians).
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace aerolpv {

/// Most points one range may produce.
inline constexpr std::size_t kMaxRangePoints = 1'000'000;

/// Parses `start:stop:step` into `start, start + step, ..., stop`: value i is
/// `start + i * step` (no accumulated rounding), and `stop` is included when
/// it lies on the grid within step / 1e9 (the last value is then exactly
/// `stop`). Also accepts a single number (`7000`: one point) and a
/// comma-separated list of numbers and ranges (`7000,9000,10000`,
/// `120:200:10,250`), which must be strictly increasing overall. Spaces
/// around numbers are allowed.
/// @throws InputError (quoting the text) for an empty text, a token that is
/// not a finite number, a step <= 0, start > stop, a list that is not
/// strictly increasing, or more than kMaxRangePoints points.
std::vector<double> parse_range(std::string_view text);

}  // namespace aerolpv
