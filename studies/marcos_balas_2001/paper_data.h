// SPDX-License-Identifier: Apache-2.0
/// @file
/// The published numbers and experiment definitions of Marcos & Balas (2001),
/// read at run time from the data directory (`<data_dir>/paper/`):
///
///  - `marcos_balas_2001_table3.csv`: Table 3, the error index J_1..J_5 and
///    their sum per quasi-LPV model (`state`, `jacobian`, `function1..3`) and
///    deflection (`1`, `2`, `3`); cells lost in the paper's text are empty;
///  - `marcos_balas_2001_experiments.json`: the trim point, the Table 1
///    deflections (and the strong doublet, Fig. 1's step) in the `--input`
///    grammar of sim/signals.h, the Table 2 trim points, the duration and the
///    list of claims.
///
/// Nothing here is compiled in: the reproduction compares against whatever
/// these files say, so a corrected transcription changes the report, not the
/// code.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aerolpv {

/// One input experiment: an id (`1`, `2`, `3`, `strong`, `figure1`), a label
/// and the `--input` specs.
struct PaperDeflection {
  std::string id;
  std::string label;
  std::vector<std::string> inputs;
};

/// A trim point of the paper (Table 2), in user units.
struct PaperTrimPoint {
  std::string model;  ///< e.g. `function2`
  double alpha_deg = 0.0;
  double speed_m_s = 0.0;
  double altitude_m = 0.0;
};

/// One claim of the paper the reproduction checks.
struct PaperClaim {
  std::string id;
  std::string text;
};

/// One row of the paper's Table 3; a missing cell is std::nullopt.
struct PaperTable3Row {
  std::string model;       ///< `state`, `jacobian`, `function1`, `function2`, `function3`
  std::string deflection;  ///< `1`, `2`, `3`
  std::array<std::optional<double>, 5> j;  ///< J_1..J_5 (alpha, V, h, theta, q)
  std::optional<double> sum;
};

/// Everything read from `<data_dir>/paper/`.
struct PaperData {
  std::string source;  ///< the `_source` line of the experiments file
  PaperTrimPoint trim_point;                    ///< the paper's trim point (model field empty)
  std::vector<PaperDeflection> deflections;     ///< Table 1 (`1`, `2`, `3`) and `strong`, in file order
  PaperDeflection figure1;                      ///< Fig. 1's input
  std::vector<PaperTrimPoint> function_trim_points;  ///< Table 2
  double duration_s = 60.0;
  std::vector<PaperClaim> claims;
  std::vector<PaperTable3Row> table3;
  std::string table3_file;       ///< file name (relative to the paper dir) of Table 3
  std::string experiments_file;  ///< file name of the experiments

  /// The deflection with this id. @throws InputError listing the ids.
  const PaperDeflection& deflection(const std::string& id) const;
  /// The Table 3 row, or nullptr.
  const PaperTable3Row* table3_row(const std::string& model, const std::string& deflection) const;
};

/// Reads the two files from `paper_dir`.
/// @throws DataError naming the file (and line or field) of the first problem:
///   a missing file, malformed JSON, a missing field, a malformed number.
PaperData load_paper_data(const std::filesystem::path& paper_dir);

/// `default_data_dir() / "paper"` (see aircraft/aircraft_loader.h), or
/// `data_dir_override / "paper"` when the override is not empty.
std::filesystem::path default_paper_dir(const std::filesystem::path& data_dir_override = {});

}  // namespace aerolpv
