// SPDX-License-Identifier: Apache-2.0
/// @file
/// An LPV synthesis described in a JSON file, for `aerolpv lpv-synthesize`
/// and `aerolpv.read_synthesis_problem`: the plant (a file or inline), rate
/// bounds, the weights and their interconnection by signal name (MATLAB's
/// `connect`), the channels, the controller kind, the Lyapunov bases and the
/// options. The format, with the rotation example, is in docs/lpv.md:
///
/// \code{.json}
/// {
///   "plant": {"file": "rotation_plant.json", "rates": {"rho": [-5, 5]}},
///   "blocks": [
///     {"name": "Wn1", "transfer_function": {"num": [10, 100], "den": [1, 1000]},
///      "inputs": ["dn1"], "outputs": ["n1"]},
///     {"name": "Wu", "gain": [[0.00357, 0], [0, 0.00357]], "inputs": ["u1", "u2"], "outputs": ["eu1", "eu2"]}
///   ],
///   "sums": [{"output": "y1", "terms": [["v1", 1], ["n1", 1]]}],
///   "inputs": ["df", "dn1", "u1", "u2"], "outputs": ["eu1", "eu2", "y1"],
///   "channels": {"disturbances": ["df", "dn1"], "controls": ["u1", "u2"],
///                "errors": ["eu1", "eu2"], "measurements": ["y1"]},
///   "controller": "output_feedback",
///   "x_basis": ["1", "cos(rho)", "sin(rho)"],
///   "options": {"backoff": 0.02}
/// }
/// \endcode
///
/// Without `blocks`/`sums`/`inputs`/`outputs` the plant is the generalized
/// plant itself. A block is `transfer_function` (SISO, descending powers of
/// s), `gain` (a number for SISO or a matrix) or `state_space` (`A`, `B`,
/// `C`, `D`). Relative file names are relative to the problem file. Every
/// error names the file and the entry.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/lpv/gridded_lpv_system.h"
#include "aerolpv/lpv/lpv_synthesis.h"

namespace aerolpv::lpv {

enum class ControllerKind { kOutputFeedback, kStateFeedback };
/// `output_feedback`, `state_feedback`.
std::string_view to_string(ControllerKind kind);

struct SynthesisProblem {
  std::string name;                    ///< the file name, for reports
  GriddedLpvSystem plant;              ///< the weighted generalized plant
  SynthesisChannels channels;
  ControllerKind controller = ControllerKind::kOutputFeedback;
  std::vector<std::string> x_basis, y_basis;  ///< basis texts (lpv/basis.h)
  SynthesisOptions options;            ///< with the bases parsed in
};

}  // namespace aerolpv::lpv
namespace aerolpv {
template <>
struct EnumNames<lpv::ControllerKind> {
  static constexpr std::string_view kWhat = "controller kind";
  static constexpr std::array<std::pair<lpv::ControllerKind, std::string_view>, 2> kNames{{
      {lpv::ControllerKind::kStateFeedback, "state_feedback"},
      {lpv::ControllerKind::kOutputFeedback, "output_feedback"}}};
};
}  // namespace aerolpv
namespace aerolpv::lpv {

/// @throws InputError naming `context` and the entry.
SynthesisProblem synthesis_problem_from_json(const nlohmann::json& j, const std::filesystem::path& base_dir,
                                             const std::string& context);
/// @throws DataError / InputError naming the file.
SynthesisProblem read_synthesis_problem(const std::filesystem::path& path);

/// Runs the synthesis the problem asks for.
SynthesisResult solve_synthesis_problem(const SynthesisProblem& problem);

}  // namespace aerolpv::lpv
