// SPDX-License-Identifier: Apache-2.0
/// @file
/// The display table's JSON (model/display_units.h).

#include "aerolpv/model/display_units.h"

#include <string>

#include "aerolpv/core/json_number.h"

namespace aerolpv {

namespace {

/// `{name: value * from_si}` for each entry of `table`.
template <int N>
nlohmann::json shown(const Eigen::Matrix<double, N, 1>& v, const std::array<DisplayQuantity, N>& table) {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < N; ++i) {
    const DisplayQuantity& d = table[static_cast<size_t>(i)];
    j[std::string(d.name)] = json_number(v(i) * d.from_si);
  }
  return j;
}

}  // namespace

nlohmann::json state_display_json(const StateVectord& x) { return shown<kNumStates>(x, kStateDisplay); }

nlohmann::json input_display_json(const InputVectord& u) { return shown<kNumInputs>(u, kInputDisplay); }

}  // namespace aerolpv
