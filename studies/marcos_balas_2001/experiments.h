// SPDX-License-Identifier: Apache-2.0
/// @file
/// What the reproduction of Marcos & Balas (2001) is made of: the experiment
/// ids in report order and the three quasi-LPV model slots of Figs. 3-8 and
/// Table 3 (State Transformation, Jacobian, Function Substitution), each with
/// the paper's name for it, its title and its figures, and the make_model()
/// name run in each slot (ReproductionModels, `aerolpv reproduce --models`).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "aerolpv/core/enum_names.h"

namespace aerolpv {

/// The experiment ids in report order.
inline constexpr std::array<std::string_view, 10> kExperimentIds = {
    "fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "table3", "table4"};

/// The three quasi-LPV models the paper compares.
enum class ModelSlot { kStateTransformation, kJacobian, kFunctionSubstitution };

template <>
struct EnumNames<ModelSlot> {
  static constexpr std::string_view kWhat = "model slot";
  static constexpr std::array<std::pair<ModelSlot, std::string_view>, 3> kNames{{
      {ModelSlot::kStateTransformation, "state_transformation"}, {ModelSlot::kJacobian, "jacobian"},
      {ModelSlot::kFunctionSubstitution, "function_substitution"}}};
};

/// The slots in the paper's order (Figs. 3-4, 5-6, 7-8; the rows of Table 3).
inline constexpr std::array<ModelSlot, 3> kModelSlots = {
    ModelSlot::kStateTransformation, ModelSlot::kJacobian, ModelSlot::kFunctionSubstitution};

/// How the paper shows a slot.
struct ModelSlotInfo {
  std::string_view title;        ///< e.g. `State Transformation`
  std::string_view paper_model;  ///< its rows in the paper's Table 3: `state`, `jacobian`, `function1`
  int deflection1_figure = 0;    ///< its figure for deflection 1 (3, 5, 7); the next one is the strong doublet's
};

constexpr ModelSlotInfo slot_info(ModelSlot slot) {
  switch (slot) {
    case ModelSlot::kStateTransformation: return {"State Transformation", "state", 3};
    case ModelSlot::kJacobian: return {"Jacobian", "jacobian", 5};
    case ModelSlot::kFunctionSubstitution: break;
  }
  return {"Function Substitution", "function1", 7};
}

/// The make_model() names run in the three slots. Any name; one that cannot
/// be built makes its rows fail (used in tests).
struct ReproductionModels {
  std::string state_transformation = "state";
  std::string jacobian = "jacobian";
  std::string function_substitution = "function";

  const std::string& name(ModelSlot slot) const {
    switch (slot) {
      case ModelSlot::kStateTransformation: return state_transformation;
      case ModelSlot::kJacobian: return jacobian;
      case ModelSlot::kFunctionSubstitution: break;
    }
    return function_substitution;
  }
  std::string& name(ModelSlot slot) { return const_cast<std::string&>(std::as_const(*this).name(slot)); }

  /// The names in slot order (the order of `--models a,b,c` and of results.json's `models`).
  std::vector<std::string> in_slot_order() const { return {state_transformation, jacobian, function_substitution}; }
  /// From names in slot order. @throws InputError unless there are exactly three.
  static ReproductionModels from_slot_order(const std::vector<std::string>& names);
};

}  // namespace aerolpv
