// SPDX-License-Identifier: Apache-2.0
/// @file
/// Export of the gridded quasi-LPV models: the Jacobian grid
/// (qlpv/gridded_lpv_model.h), the State Transformation model evaluated on a
/// grid (qlpv/state_transformation_model.h) and the Function Substitution
/// decomposition (qlpv/function_substitution_model.h), as MATLAB `.mat`
/// (io/mat_export.h), JSON or CSV, written atomically (io/atomic_file.h).
///
/// ## One container for the three models
///
/// Every export is an `LpvExport`: the grid vectors, at every grid point the
/// state-space data of the model in deviation variables,
///
/// \f[
///   \dot x = A(z)\,(x - x_{eq}(z)) + B(z)\,(u - u_{eq}(z))\;[+\;\dot x_{eq}(z)],
/// \f]
///
/// the trim offsets `x_eq`, `u_eq`, the acceptable-trim `mask`, the state /
/// input / scheduling names and units, and model-specific fields (the
/// partitioned eq. (7) blocks, the decomposition coefficients `f_i`, ...).
/// What `A`, `B`, `x_eq`, `u_eq` and `mask` mean per model:
///
/// | model           | A, B                                        | x_eq, u_eq                     | mask                         |
/// |-----------------|---------------------------------------------|--------------------------------|------------------------------|
/// | `jacobian-grid` | df/dx, df/du at the trim of the grid point  | trim of the point              | trim acceptable              |
/// | `state`         | eq. (7) in x: z-columns 0, w-columns [A12; A22], B = [B1; B2] | trim of the point | trim acceptable           |
/// | `function`      | [f_1 a_q f_2 a_theta f_3](z), B(z)          | the one trim point (constant)  | every LP of the point solved |
///
/// Units are SI (rad, rad/s, m/s, rad, m; rad, rad, N per engine) in every
/// matrix and offset; the grid is given both in degrees (`alpha_deg`, for
/// users and LPVTools) and radians (`alpha_rad`).
///
/// ## Index order
///
/// Points are numbered with alpha fastest, `p = i + n_alpha (j + n_speed k)`
/// (scheduling_grid.h). In MATLAB this is exactly the column-major layout of
/// an array `nx x nx x N_alpha x N_V x N_h`; in JSON the arrays are nested
/// `[alpha][speed][altitude][row][col]` (numpy shape `(Na, Nv, Nh, 5, 5)`).
/// See docs/export.md for the layouts and an LPVTools snippet.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/state.h"

namespace aerolpv {

/// File formats of an export.
enum class LpvExportFormat {
  kMat5,   ///< MATLAB v5 `.mat` (compressed; readable by MATLAB, Octave, scipy.io.loadmat)
  kMat73,  ///< MATLAB v7.3 `.mat` (HDF5; MATLAB, h5py)
  kJson,   ///< JSON (small grids; nested arrays)
  kCsv,    ///< CSV, one row per grid point, `#` header lines with the metadata
};

template <>
struct EnumNames<LpvExportFormat> {
  static constexpr std::string_view kWhat = "export format";
  static constexpr std::array<std::pair<LpvExportFormat, std::string_view>, 4> kNames{{
      {LpvExportFormat::kMat5, "mat"}, {LpvExportFormat::kMat73, "mat73"}, {LpvExportFormat::kJson, "json"},
      {LpvExportFormat::kCsv, "csv"}}};
  static constexpr std::array<std::pair<LpvExportFormat, std::string_view>, 3> kAliases{{
      {LpvExportFormat::kMat5, "mat5"}, {LpvExportFormat::kMat5, "v5"}, {LpvExportFormat::kMat73, "v7.3"}}};
};

/// `mat`, `mat73`, `json`, `csv`.
std::string_view to_string(LpvExportFormat format);
/// Parses `mat` (also `mat5`, `v5`), `mat73` (also `v7.3`), `json`, `csv`.
/// @throws InputError listing the allowed names.
LpvExportFormat parse_lpv_export_format(std::string_view name);
/// The format of a file name's extension: `.mat` (v5), `.json`, `.csv`.
/// @throws InputError for another extension.
LpvExportFormat lpv_export_format_for_path(const std::filesystem::path& path);

/// A model-specific array of an export.
struct LpvExportField {
  std::string name;         ///< a MATLAB-valid identifier (e.g. `a12`, `f`, `eps`)
  std::vector<int> shape;   ///< per point (or of the constant): {} scalar, {n} vector, {r, c} matrix
  bool per_point = true;    ///< one value per grid point (else a constant)
  bool logical = false;     ///< 0/1 flags (MATLAB logical, JSON booleans)
  /// Values: per_point ? points x element : element; elements of a matrix in
  /// column-major order (MATLAB's), so `data[e + n_elem * p]`.
  std::vector<double> data;
  std::string unit;         ///< e.g. "SI (per rad, per m/s, per m)"
  std::string description;

  /// Number of elements of one value (product of `shape`, 1 for a scalar).
  size_t element_count() const;
};

/// The data of one exported quasi-LPV model (see the file comment).
struct LpvExport {
  std::string model;        ///< `jacobian-grid`, `state` or `function`
  std::string description;  ///< one paragraph: what A, B, x_eq, u_eq, mask mean here
  std::string aircraft;     ///< the aircraft name
  std::string aero;         ///< `reduced` or `complete`
  std::vector<double> alpha_rad, speed_m_s, altitude_m;  ///< the grid, strictly increasing
  std::vector<StateMatrix> a;       ///< per point (flat index, alpha fastest)
  std::vector<InputMatrix> b;
  std::vector<StateVectord> x_eq;
  std::vector<InputVectord> u_eq;
  std::vector<uint8_t> mask;        ///< 1: the point is usable (see the file comment)
  std::vector<LpvExportField> fields;

  size_t size() const { return alpha_rad.size() * speed_m_s.size() * altitude_m.size(); }
  /// Adds a per-point (`size()` elements of `shape`) or constant field filled
  /// with NaN and returns its index in `fields` (references into `fields` are
  /// invalidated by the next add). How model builders (qlpv/model_export.h)
  /// fill the schema.
  size_t add_field(std::string field_name, std::vector<int> shape, bool per_point, std::string unit,
                   std::string field_description, bool logical = false);
  size_t index(size_t i, size_t j, size_t k) const {
    return i + alpha_rad.size() * (j + speed_m_s.size() * k);
  }
  /// The field called `name`, or nullptr.
  const LpvExportField* field(std::string_view name) const;
  /// Number of points with mask 1.
  size_t num_usable() const;

  /// @throws InputError if an axis is empty, not finite or not increasing, a
  /// per-point array does not have size() entries, a field's data does not
  /// match its shape, or a name is not a valid identifier.
  void Validate() const;

  /// The JSON form (see docs/export.md): metadata, names and units, the grid,
  /// nested arrays `[alpha][speed][altitude][...]`, and `fields`, an array of
  /// objects {name, shape, per_point, logical, unit, description, data} in
  /// order. Non-finite numbers are written as null.
  nlohmann::json to_json() const;
  /// Reads the JSON form back (nulls become NaN).
  /// @throws DataError naming the missing or malformed key.
  static LpvExport from_json(const nlohmann::json& j);
};

/// Reads an export written as JSON (regular files up to 64 MiB).
/// @throws DataError naming the file and the malformed key or value.
LpvExport read_lpv_export_json(const std::filesystem::path& path);

/// Reads an export by its extension: `.mat` (read_lpv_mat) or `.json`.
/// @throws InputError for another extension, DataError for bad contents.
LpvExport read_lpv_export(const std::filesystem::path& path);

struct LpvExportSummary {
  std::string model;
  std::string format;
  std::filesystem::path path;
  size_t points = 0;
  size_t usable = 0;
  std::uintmax_t bytes = 0;
  double build_time_s = 0.0;  ///< building the model data (export_model only)
  double write_time_s = 0.0;
  std::string BriefReport() const;
  nlohmann::json to_json() const;
};

/// Writes `data` to `path` in `format`, atomically (temporary file + rename:
/// never a partial file). JSON is limited to kMaxJsonExportPoints points.
/// @throws InputError for invalid data or a JSON export that is too large,
///   OutputError if the file cannot be written.
LpvExportSummary write_lpv_export(const LpvExport& data, LpvExportFormat format,
                                  const std::filesystem::path& path);

/// Most grid points a JSON export may have (use .mat or CSV beyond).
inline constexpr size_t kMaxJsonExportPoints = 200'000;

/// Writes the CSV form (see docs/export.md) to `out`.
void write_lpv_csv(const LpvExport& data, std::ostream& out);

}  // namespace aerolpv
