/// @file
/// The display table's JSON (model/display_units.h).

#include "aerolpv/model/display_units.h"

#include <string>

#include "aerolpv/core/json_number.h"

namespace aerolpv {

nlohmann::json state_display_json(const StateVectord& x) {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < kNumStates; ++i) {
    const DisplayQuantity& d = kStateDisplay[static_cast<size_t>(i)];
    j[std::string(d.name)] = json_number(x(i) * d.from_si);
  }
  return j;
}

nlohmann::json input_display_json(const InputVectord& u) {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < kNumInputs; ++i) {
    const DisplayQuantity& d = kInputDisplay[static_cast<size_t>(i)];
    j[std::string(d.name)] = json_number(u(i) * d.from_si);
  }
  return j;
}

}  // namespace aerolpv
