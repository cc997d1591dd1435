// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/io/mat_file.h"

#include <atomic>
#include <cstring>
#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include <matio.h>
#include <unistd.h>

#include "aerolpv/core/error.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/io/mat_v5_structure.h"

namespace aerolpv {
// Named, not anonymous: the Impl structs below hold these types (an
// anonymous namespace would give them internal linkage, -Wsubobject-linkage).
namespace mat_detail {

namespace fs = std::filesystem;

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
        // n == 0: no data pointer, and memcpy's arguments must not be null.
        if (n > 0) std::memcpy(out.data(), d, n * sizeof(double));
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

  std::vector<double> doubles(const char* name, std::vector<size_t>* dims) {
    size_t n = 0;
    {
      MatVar v(read(name));
      dims->assign(v.var->dims, v.var->dims + v.var->rank);
      n = elements(v.var);
    }
    return doubles(name, n);
  }

  bool has(const char* name) {
    matvar_t* v = Mat_VarReadInfo(mat_, name);
    if (!v) return false;
    Mat_VarFree(v);
    return true;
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


}  // namespace mat_detail

using namespace mat_detail;

struct MatFileWriter::Impl {
  fs::path target;
  StagingFile staging;
  MatFile file;
  std::unique_ptr<Writer> writer;
};

MatFileWriter::MatFileWriter(const fs::path& target, const std::string& header, MatVersion version)
    : impl_(std::make_unique<Impl>()) {
  check_writable(target);
  impl_->target = target;
  impl_->file.mat = Mat_CreateVer(impl_->staging.path().c_str(), header.c_str(),
                                  version == MatVersion::kV73 ? MAT_FT_MAT73 : MAT_FT_MAT5);
  if (!impl_->file.mat) {
    throw OutputError(fmt::format("matio could not create a {} file for {} (staging file {})",
                                  version == MatVersion::kV73 ? "v7.3" : "v5", target.string(),
                                  impl_->staging.path().string()));
  }
  impl_->writer = std::make_unique<Writer>(impl_->file.mat, target, true);
}

MatFileWriter::~MatFileWriter() = default;

void MatFileWriter::doubles(const std::string& name, std::vector<size_t> dims, std::vector<double> data) {
  impl_->writer->doubles(name, std::move(dims), std::move(data));
}
void MatFileWriter::logicals(const std::string& name, std::vector<size_t> dims, std::vector<uint8_t> data) {
  impl_->writer->logicals(name, std::move(dims), std::move(data));
}
void MatFileWriter::text(const std::string& name, const std::string& s) { impl_->writer->text(name, s); }
void MatFileWriter::cellstr(const std::string& name, const std::vector<std::string>& items) {
  impl_->writer->cellstr(name, items);
}

void MatFileWriter::commit() {
  impl_->file.close();
  std::ifstream in(impl_->staging.path(), std::ios::binary);
  if (!in) throw OutputError(fmt::format("cannot read back the staging file {}", impl_->staging.path().string()));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  AtomicFile out(impl_->target, true);
  out.stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.commit();
}

struct MatFileReader::Impl {
  MatFile file;
  std::unique_ptr<Reader> reader;
};

MatFileReader::MatFileReader(const fs::path& path, const std::string& what) : impl_(std::make_unique<Impl>()) {
  // Only a regular file of bounded size (a FIFO would block matio).
  std::error_code ec;
  if (!fs::exists(path, ec)) throw DataError(fmt::format("{}: cannot open (it does not exist)", path.string()));
  if (!fs::is_regular_file(path, ec)) {
    throw DataError(fmt::format("{}: not a regular file; {} must be a regular file", path.string(), what));
  }
  if (fs::file_size(path, ec) > (1ull << 30)) {
    throw DataError(fmt::format("{}: larger than the 1 GiB allowed for {}", path.string(), what));
  }
  // matio trusts a variable's declared sizes: check them first.
  check_mat_v5_structure(path);
  impl_->file.mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (!impl_->file.mat) throw DataError(fmt::format("{}: cannot open as a .mat file", path.string()));
  impl_->reader = std::make_unique<Reader>(impl_->file.mat, path);
}

MatFileReader::~MatFileReader() = default;

std::vector<double> MatFileReader::doubles(const char* name, size_t count) { return impl_->reader->doubles(name, count); }
std::vector<double> MatFileReader::doubles(const char* name, std::vector<size_t>* dims) {
  return impl_->reader->doubles(name, dims);
}
std::string MatFileReader::text(const char* name) { return impl_->reader->text(name); }
std::vector<std::string> MatFileReader::cellstr(const char* name) { return impl_->reader->cellstr(name); }
std::vector<double> MatFileReader::axis(const char* name) { return impl_->reader->axis(name); }
bool MatFileReader::has(const char* name) { return impl_->reader->has(name); }

}  // namespace aerolpv
