#include "aerolpv/io/mat_export.h"

#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <matio.h>
#include <unistd.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/version.h"

namespace aerolpv {
namespace {

namespace fs = std::filesystem;
using units::kRadToDeg;

/// A staging file for matio (which writes by file name), removed on scope exit.
class StagingFile {
 public:
  StagingFile() {
    static std::atomic<int> counter{0};
    std::error_code ec;
    fs::path dir = fs::temp_directory_path(ec);
    if (ec) dir = ".";
    path_ = dir / fmt::format("aerolpv-mat-{}-{}-{}.mat", ::getpid(), counter++,
                              reinterpret_cast<std::uintptr_t>(this));
  }
  ~StagingFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  StagingFile(const StagingFile&) = delete;
  StagingFile& operator=(const StagingFile&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// Owns a mat_t.
struct MatFile {
  mat_t* mat = nullptr;
  ~MatFile() {
    if (mat) Mat_Close(mat);
  }
  void close() {
    if (mat && Mat_Close(mat) != 0) {
      mat = nullptr;
      throw OutputError("matio could not close the .mat file");
    }
    mat = nullptr;
  }
};

/// Owns a matvar_t.
struct MatVar {
  matvar_t* var = nullptr;
  explicit MatVar(matvar_t* v = nullptr) : var(v) {}
  ~MatVar() {
    if (var) Mat_VarFree(var);
  }
  MatVar(const MatVar&) = delete;
  MatVar& operator=(const MatVar&) = delete;
};

class Writer {
 public:
  Writer(mat_t* mat, const fs::path& target, bool compress)
      : mat_(mat), target_(target), compression_(compress ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE) {}

  void doubles(const std::string& name, std::vector<size_t> dims, std::vector<double> data) {
    MatVar v(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, static_cast<int>(dims.size()), dims.data(),
                           data.data(), 0));
    write(name, v.var);
  }

  void logicals(const std::string& name, std::vector<size_t> dims, std::vector<uint8_t> data) {
    MatVar v(Mat_VarCreate(name.c_str(), MAT_C_UINT8, MAT_T_UINT8, static_cast<int>(dims.size()), dims.data(),
                           data.data(), MAT_F_LOGICAL));
    write(name, v.var);
  }

  void text(const std::string& name, const std::string& s) {
    MatVar v(make_char(name.c_str(), s));
    write(name, v.var);
  }

  void cellstr(const std::string& name, const std::vector<std::string>& items) {
    size_t dims[2] = {1, items.size()};
    MatVar cell(Mat_VarCreate(name.c_str(), MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
    if (!cell.var) throw OutputError(fmt::format("matio could not create '{}' in {}", name, target_.string()));
    for (size_t i = 0; i < items.size(); ++i) {
      matvar_t* c = make_char(nullptr, items[i]);
      if (!c) throw OutputError(fmt::format("matio could not create '{}' in {}", name, target_.string()));
      Mat_VarSetCell(cell.var, static_cast<int>(i), c);  // the cell owns it
    }
    write(name, cell.var);
  }

 private:
  static matvar_t* make_char(const char* name, const std::string& s) {
    size_t dims[2] = {s.empty() ? size_t{0} : size_t{1}, s.size()};
    std::string copy = s;
    // UTF-8, not UINT8: matio 1.5.23 misreads compressed cells of UINT8 text.
    return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims, copy.empty() ? nullptr : copy.data(), 0);
  }

  void write(const std::string& name, matvar_t* v) {
    if (!v) throw OutputError(fmt::format("matio could not create variable '{}' for {}", name, target_.string()));
    if (Mat_VarWrite(mat_, v, compression_) != 0) {
      throw OutputError(fmt::format("matio could not write variable '{}' to {}", name, target_.string()));
    }
  }

  mat_t* mat_;
  fs::path target_;
  matio_compression compression_;
};

template <class M>
std::vector<double> flatten_column_major(const std::vector<M>& v) {
  std::vector<double> out;
  out.reserve(v.size() * static_cast<size_t>(M::SizeAtCompileTime));
  for (const M& m : v) out.insert(out.end(), m.data(), m.data() + m.size());  // column-major
  return out;
}

std::vector<std::string> names(const auto& arr) {
  std::vector<std::string> out;
  for (auto s : arr) out.emplace_back(s);
  return out;
}

std::string kind_of(const LpvExportField& f) {
  std::string shape = "scalar";
  if (f.shape.size() == 1) shape = std::to_string(f.shape[0]);
  if (f.shape.size() == 2) shape = fmt::format("{}x{}", f.shape[0], f.shape[1]);
  return fmt::format("{}:{}{}", f.per_point ? "per_point" : "constant", shape, f.logical ? ":logical" : "");
}

// ---------------------------------------------------------------- reading

class Reader {
 public:
  Reader(mat_t* mat, const fs::path& path) : mat_(mat), path_(path) {}

  /// The numeric data of `name` as doubles, with `count` elements expected.
  std::vector<double> doubles(const char* name, size_t count) {
    MatVar v(read(name));
    const size_t n = elements(v.var);
    if (n != count) {
      throw DataError(fmt::format("{}: variable '{}' has {} elements, expected {}", path_.string(), name, n, count));
    }
    std::vector<double> out(n);
    const void* d = v.var->data;
    if (n > 0 && !d) throw DataError(fmt::format("{}: variable '{}' has no data", path_.string(), name));
    switch (v.var->class_type) {
      case MAT_C_DOUBLE:
        require_data(v.var, MAT_T_DOUBLE, n, sizeof(double), name);
        std::memcpy(out.data(), d, n * sizeof(double));
        break;
      case MAT_C_UINT8:
        require_data(v.var, MAT_T_UINT8, n, sizeof(uint8_t), name);
        for (size_t i = 0; i < n; ++i) out[i] = static_cast<const uint8_t*>(d)[i];
        break;
      case MAT_C_INT32:
        require_data(v.var, MAT_T_INT32, n, sizeof(int32_t), name);
        for (size_t i = 0; i < n; ++i) out[i] = static_cast<const int32_t*>(d)[i];
        break;
      default:
        throw DataError(fmt::format("{}: variable '{}' is not numeric (double or logical)", path_.string(), name));
    }
    return out;
  }

  std::string text(const char* name) {
    MatVar v(read(name));
    return char_of(v.var, name);
  }

  std::vector<std::string> cellstr(const char* name) {
    MatVar v(read(name));
    if (v.var->class_type != MAT_C_CELL) {
      throw DataError(fmt::format("{}: variable '{}' is not a cell array", path_.string(), name));
    }
    std::vector<std::string> out;
    const size_t n = elements(v.var);
    for (size_t i = 0; i < n; ++i) {
      matvar_t* c = Mat_VarGetCell(v.var, static_cast<int>(i));
      if (!c) throw DataError(fmt::format("{}: variable '{}' has an empty cell {}", path_.string(), name, i));
      out.push_back(char_of(c, name));
    }
    return out;
  }

  std::vector<double> axis(const char* name) {
    MatVar v(read(name));
    const size_t n = elements(v.var);
    if (v.var->class_type != MAT_C_DOUBLE || n == 0) {
      throw DataError(fmt::format("{}: variable '{}' must be a non-empty double vector", path_.string(), name));
    }
    require_data(v.var, MAT_T_DOUBLE, n, sizeof(double), name);
    const auto* d = static_cast<const double*>(v.var->data);
    return {d, d + n};
  }

 private:
  matvar_t* read(const char* name) {
    matvar_t* v = Mat_VarRead(mat_, name);
    if (!v) throw DataError(fmt::format("{}: variable '{}' is missing", path_.string(), name));
    return v;
  }

  /// The data buffer of `v` holds `n` elements of `type` (`size` bytes
  /// each): matio fills `data_type` and `nbytes` from the file, so a crafted
  /// header cannot make the reader run past the buffer.
  void require_data(const matvar_t* v, matio_types type, size_t n, size_t size, const char* name) const {
    if (n == 0) return;
    if (!v->data || v->data_type != type || v->nbytes / size < n) {
      throw DataError(fmt::format("{}: variable '{}' has {} bytes of type {} for {} elements of {} bytes",
                                  path_.string(), name, v->nbytes, static_cast<int>(v->data_type), n, size));
    }
  }

  static size_t elements(const matvar_t* v) {
    size_t n = 1;
    for (int i = 0; i < v->rank; ++i) n *= v->dims[i];
    return n;
  }

  std::string char_of(matvar_t* v, const char* name) {
    if (v->class_type != MAT_C_CHAR) {
      throw DataError(fmt::format("{}: variable '{}' is not text", path_.string(), name));
    }
    const size_t n = elements(v);
    std::string out;
    if (n == 0 || !v->data) return out;
    if (v->data_type == MAT_T_UINT16 || v->data_type == MAT_T_UTF16) {
      require_data(v, v->data_type, n, sizeof(uint16_t), name);
      const auto* d = static_cast<const uint16_t*>(v->data);
      for (size_t i = 0; i < n; ++i) out.push_back(static_cast<char>(d[i] & 0x7f));
    } else if (v->data_type == MAT_T_UINT8 || v->data_type == MAT_T_INT8 || v->data_type == MAT_T_UTF8) {
      require_data(v, v->data_type, n, sizeof(char), name);
      const auto* d = static_cast<const char*>(v->data);
      out.assign(d, d + n);
    } else {
      throw DataError(fmt::format("{}: variable '{}' is text of an unknown encoding (matio type {})",
                                  path_.string(), name, static_cast<int>(v->data_type)));
    }
    return out;
  }

  mat_t* mat_;
  fs::path path_;
};

}  // namespace

void write_lpv_mat(const LpvExport& e, const fs::path& path, MatVersion version) {
  e.Validate();
  check_writable(path);
  const StagingFile staging;
  const std::string header =
      fmt::format("MATLAB 5.0 MAT-file, written by aerolpv {}: {} quasi-LPV model", kVersion, e.model);
  MatFile file;
  file.mat = Mat_CreateVer(staging.path().c_str(), header.c_str(),
                           version == MatVersion::kV73 ? MAT_FT_MAT73 : MAT_FT_MAT5);
  if (!file.mat) {
    throw OutputError(fmt::format("matio could not create a {} file for {} (staging file {})",
                                  version == MatVersion::kV73 ? "v7.3" : "v5", path.string(),
                                  staging.path().string()));
  }
  Writer w(file.mat, path, true);
  const size_t na = e.alpha_rad.size(), nv = e.speed_m_s.size(), nh = e.altitude_m.size();
  const size_t nx = kNumStates, nu = kNumInputs;

  w.doubles("A", {nx, nx, na, nv, nh}, flatten_column_major(e.a));
  w.doubles("B", {nx, nu, na, nv, nh}, flatten_column_major(e.b));
  w.doubles("x_eq", {nx, na, nv, nh}, flatten_column_major(e.x_eq));
  w.doubles("u_eq", {nu, na, nv, nh}, flatten_column_major(e.u_eq));
  w.logicals("mask", {na, nv, nh}, e.mask);
  std::vector<double> alpha_deg;
  for (double a : e.alpha_rad) alpha_deg.push_back(a * kRadToDeg);
  w.doubles("alpha_deg", {na, 1}, alpha_deg);
  w.doubles("alpha_rad", {na, 1}, e.alpha_rad);
  w.doubles("speed_m_s", {nv, 1}, e.speed_m_s);
  w.doubles("altitude_m", {nh, 1}, e.altitude_m);
  w.cellstr("state_names", names(kStateNames));
  w.cellstr("state_units", names(kStateUnits));
  w.cellstr("input_names", names(kInputNames));
  w.cellstr("input_units", names(kInputUnits));
  w.cellstr("scheduling_names", {"alpha", "speed", "altitude"});
  w.cellstr("scheduling_units", {"deg", "m/s", "m"});
  w.text("model", e.model);
  w.text("description", e.description);
  w.text("aircraft", e.aircraft);
  w.text("aero", e.aero);
  w.text("aerolpv_version", std::string(kVersion));
  w.text("index_order",
         "A(:,:,i,j,k) at alpha_deg(i), speed_m_s(j), altitude_m(k); per-point fields likewise "
         "(trailing dimensions are the grid)");
  std::vector<std::string> fnames, funits, fdesc, fkinds;
  for (const auto& f : e.fields) {
    fnames.push_back(f.name);
    funits.push_back(f.unit);
    fdesc.push_back(f.description);
    fkinds.push_back(kind_of(f));
  }
  w.cellstr("field_names", fnames);
  w.cellstr("field_units", funits);
  w.cellstr("field_descriptions", fdesc);
  w.cellstr("field_kinds", fkinds);
  for (const auto& f : e.fields) {
    std::vector<size_t> dims;
    for (int s : f.shape) dims.push_back(static_cast<size_t>(s));
    if (f.per_point) {
      dims.insert(dims.end(), {na, nv, nh});
    } else if (dims.empty()) {
      dims = {1, 1};
    } else if (dims.size() == 1) {
      dims.push_back(1);
    }
    if (f.logical) {
      std::vector<uint8_t> flags(f.data.size());
      for (size_t i = 0; i < f.data.size(); ++i) flags[i] = f.data[i] != 0.0 ? 1 : 0;
      w.logicals(f.name, dims, flags);
    } else {
      w.doubles(f.name, dims, f.data);
    }
  }
  file.close();

  // Atomically into place.
  std::ifstream in(staging.path(), std::ios::binary);
  if (!in) throw OutputError(fmt::format("cannot read back the staging file {}", staging.path().string()));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  AtomicFile out(path, true);
  out.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.commit();
}

LpvExport read_lpv_mat(const fs::path& path) {
  // Only a regular file of bounded size (a FIFO would block matio).
  std::error_code ec;
  if (!fs::exists(path, ec)) throw DataError(fmt::format("{}: cannot open (it does not exist)", path.string()));
  if (!fs::is_regular_file(path, ec)) {
    throw DataError(fmt::format("{}: not a regular file; an export must be a regular file", path.string()));
  }
  if (fs::file_size(path, ec) > (1ull << 30)) {
    throw DataError(fmt::format("{}: larger than the 1 GiB allowed for an export", path.string()));
  }
  MatFile file;
  file.mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (!file.mat) throw DataError(fmt::format("{}: cannot open as a .mat file", path.string()));
  Reader r(file.mat, path);
  LpvExport e;
  e.model = r.text("model");
  e.description = r.text("description");
  e.aircraft = r.text("aircraft");
  e.aero = r.text("aero");
  e.alpha_rad = r.axis("alpha_rad");
  e.speed_m_s = r.axis("speed_m_s");
  e.altitude_m = r.axis("altitude_m");
  const size_t n = e.size();
  const size_t nx = kNumStates, nu = kNumInputs;
  auto unflatten = [n](const std::vector<double>& d, auto proto) {
    using M = decltype(proto);
    std::vector<M> out(n);
    const auto ne = static_cast<size_t>(M::SizeAtCompileTime);
    for (size_t p = 0; p < n; ++p) out[p] = Eigen::Map<const M>(d.data() + ne * p);
    return out;
  };
  e.a = unflatten(r.doubles("A", nx * nx * n), StateMatrix());
  e.b = unflatten(r.doubles("B", nx * nu * n), InputMatrix());
  e.x_eq = unflatten(r.doubles("x_eq", nx * n), StateVectord());
  e.u_eq = unflatten(r.doubles("u_eq", nu * n), InputVectord());
  for (double m : r.doubles("mask", n)) e.mask.push_back(m != 0.0 ? 1 : 0);
  const auto fnames = r.cellstr("field_names");
  const auto funits = r.cellstr("field_units");
  const auto fdesc = r.cellstr("field_descriptions");
  const auto fkinds = r.cellstr("field_kinds");
  if (funits.size() != fnames.size() || fdesc.size() != fnames.size() || fkinds.size() != fnames.size()) {
    throw DataError(fmt::format("{}: field_names, field_units, field_descriptions, field_kinds differ in length",
                                path.string()));
  }
  for (size_t i = 0; i < fnames.size(); ++i) {
    LpvExportField f;
    f.name = fnames[i];
    f.unit = funits[i];
    f.description = fdesc[i];
    // "per_point:5x3[:logical]" / "constant:scalar"
    const std::string& k = fkinds[i];
    const size_t c1 = k.find(':');
    if (c1 == std::string::npos) throw DataError(fmt::format("{}: field_kinds '{}' is malformed", path.string(), k));
    f.per_point = k.substr(0, c1) == "per_point";
    std::string rest = k.substr(c1 + 1);
    const size_t c2 = rest.find(':');
    f.logical = c2 != std::string::npos && rest.substr(c2 + 1) == "logical";
    const std::string shape = rest.substr(0, c2);
    if (shape != "scalar") {
      const size_t x = shape.find('x');
      try {
        f.shape.push_back(std::stoi(shape.substr(0, x)));
        if (x != std::string::npos) f.shape.push_back(std::stoi(shape.substr(x + 1)));
      } catch (const std::exception&) {
        throw DataError(fmt::format("{}: field_kinds '{}' is malformed", path.string(), k));
      }
    }
    f.data = r.doubles(f.name.c_str(), f.element_count() * (f.per_point ? n : 1));
    e.fields.push_back(std::move(f));
  }
  try {
    e.Validate();
  } catch (const InputError& err) {
    throw DataError(fmt::format("{}: {}", path.string(), err.what()));
  }
  return e;
}

}  // namespace aerolpv
