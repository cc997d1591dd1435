// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/io/mat_v5_structure.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <zlib.h>

#include "aerolpv/core/error.h"

namespace aerolpv {
namespace {

namespace fs = std::filesystem;

// MAT 5 data types and array classes (MATLAB's "MAT-File Format", 2019).
constexpr std::uint32_t kMiInt8 = 1;
constexpr std::uint32_t kMiInt32 = 5;
constexpr std::uint32_t kMiUint32 = 6;
constexpr std::uint32_t kMiMatrix = 14;
constexpr std::uint32_t kMiCompressed = 15;
constexpr std::uint32_t kCellClass = 1;
constexpr std::uint32_t kStructClass = 2;
constexpr std::uint32_t kObjectClass = 3;
constexpr std::uint32_t kSparseClass = 5;
constexpr int kMaxDepth = 64;

std::uint32_t swap32(std::uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0xff00u) | ((v << 8) & 0xff0000u) | (v << 24);
}

/// A span of bytes: the file, or one inflated variable.
struct Bytes {
  const unsigned char* data;
  std::size_t size;
};

class Walker {
 public:
  Walker(const fs::path& path, bool swapped, std::size_t max_inflated)
      : path_(path), swapped_(swapped), max_inflated_(max_inflated) {}

  /// The top level: variables one after another from byte 128.
  void file(Bytes b) { elements(b, 128, true); }

 private:
  struct Tag {
    std::uint32_t type;
    std::uint32_t nbytes;
    bool small;  ///< the small data element format: data in the tag's second word
  };

  [[noreturn]] void fail(const std::string& what) const {
    throw DataError(fmt::format("{}: the variable at byte {} {}: not a well-formed MAT 5 file", path_.string(),
                                offset_, what));
  }

  std::uint32_t word(Bytes b, std::size_t at) const {
    std::uint32_t v;
    std::memcpy(&v, b.data + at, 4);
    return swapped_ ? swap32(v) : v;
  }

  Tag tag(Bytes b, std::size_t at) const {
    const std::uint32_t first = word(b, at);
    if ((first >> 16) != 0) return {first & 0xffffu, first >> 16, true};
    return {first, word(b, at + 4), false};
  }

  static std::size_t padded(std::size_t n) { return n + (8 - n % 8) % 8; }

  /// A sequence of data elements from byte `at`: the file's variables
  /// (`top`: an miCOMPRESSED element holds one, inflated) or an inflated
  /// variable. Trailing bytes shorter than a tag are ignored, as matio does.
  void elements(Bytes b, std::size_t at, bool top) {
    while (at + 8 <= b.size) {
      const Tag t = tag(b, at);
      if (top) offset_ = at;
      if (t.small) {
        at += 8;
        continue;
      }
      const std::size_t content = at + 8;
      if (t.nbytes > b.size - content) {
        fail(fmt::format("declares an element of {} bytes where {} remain", t.nbytes, b.size - content));
      }
      const Bytes body{b.data + content, t.nbytes};
      if (top && t.type == kMiCompressed) {
        const std::vector<unsigned char> inflated = inflate(body);
        elements(Bytes{inflated.data(), inflated.size()}, 0, false);
        at = content + t.nbytes;  // compressed elements are not padded
      } else {
        if (t.type == kMiMatrix) matrix(body, 0);
        at = content + padded(t.nbytes);
      }
    }
  }

  /// One subelement of a matrix at `at`: its tag, and the offset after it.
  struct Sub {
    Tag t;
    std::size_t data;  ///< offset of its data
    std::size_t next;  ///< offset of the next subelement
  };
  Sub sub(Bytes b, std::size_t at, const char* what) const {
    if (b.size < at || b.size - at < 8) fail(fmt::format("ends before its {}", what));
    const Tag t = tag(b, at);
    if (t.small) {
      if (t.nbytes > 4) fail(fmt::format("has a small {} of {} bytes", what, t.nbytes));
      return {t, at + 4, at + 8};
    }
    if (t.nbytes > b.size - at - 8) fail(fmt::format("has a {} of {} bytes in {}", what, t.nbytes, b.size - at - 8));
    return {t, at + 8, at + 8 + padded(t.nbytes)};
  }

  /// The content of one miMATRIX element.
  void matrix(Bytes b, int depth) {
    if (depth > kMaxDepth) fail(fmt::format("nests cells or structs more than {} deep", kMaxDepth));
    if (b.size == 0) return;  // an empty matrix (an empty cell)
    const Sub flags = sub(b, 0, "array flags");
    if (flags.t.type != kMiUint32 || flags.t.nbytes < 8) fail("has no array flags");
    const std::uint32_t cls = word(b, flags.data) & 0xffu;
    const Sub dims = sub(b, flags.next, "dimensions");
    if (dims.t.type != kMiInt32 || dims.t.nbytes < 8 || dims.t.nbytes % 4 != 0) fail("has no dimensions array");
    std::uint64_t count = 1;
    for (std::size_t k = 0; k < dims.t.nbytes / 4; ++k) {
      const std::int32_t d = static_cast<std::int32_t>(word(b, dims.data + 4 * k));
      if (d < 0) fail(fmt::format("has a negative dimension {}", d));
      if (d != 0 && count > std::numeric_limits<std::uint64_t>::max() / static_cast<std::uint64_t>(d)) {
        fail("declares more elements than 2^64");
      }
      count *= static_cast<std::uint64_t>(d);
    }
    const Sub name = sub(b, dims.next, "name");
    if (name.t.type != kMiInt8) fail("has no name");
    std::size_t at = name.next;
    const std::size_t rest = at <= b.size ? b.size - at : 0;
    if (cls == kCellClass) {
      // Every cell is an miMATRIX element of at least its 8-byte tag.
      if (count > rest / 8) fail(fmt::format("declares {} cells in {} bytes", count, rest));
      for (std::uint64_t k = 0; k < count; ++k) at = child(b, at, depth);
      return;
    }
    if (cls == kStructClass || cls == kObjectClass) {
      if (cls == kObjectClass) at = sub(b, at, "class name").next;
      const Sub length = sub(b, at, "field name length");
      const std::uint32_t field_length = word(b, length.data);
      const Sub names = sub(b, length.next, "field names");
      const std::uint64_t fields = field_length == 0 ? 0 : names.t.nbytes / field_length;
      at = names.next;
      const std::size_t left = at <= b.size ? b.size - at : 0;
      if (fields != 0 && count > left / 8 / fields) {
        fail(fmt::format("declares {} elements of {} fields in {} bytes", count, fields, left));
      }
      for (std::uint64_t k = 0; k < count * fields; ++k) at = child(b, at, depth);
      return;
    }
    // Sparse arrays (their sizes are their index arrays'), function handles
    // and opaque objects are left to matio; so is an empty array.
    const bool dense = cls == 4 || (cls >= 6 && cls <= 15);
    if (cls == kSparseClass || !dense || count == 0) return;
    // Numeric, logical and char: at least one byte per element (the
    // smallest storage type) in the real part.
    const Sub real = sub(b, at, "real part");
    if (count > real.t.nbytes) fail(fmt::format("declares {} elements in {} bytes of data", count, real.t.nbytes));
  }

  /// The child miMATRIX element of a cell or struct at `at`; the offset after it.
  std::size_t child(Bytes b, std::size_t at, int depth) {
    if (b.size < at || b.size - at < 8) fail("ends before its last cell");
    const Tag t = tag(b, at);
    if (t.small || t.type != kMiMatrix) fail(fmt::format("has a cell of data type {}, not a matrix", t.type));
    if (t.nbytes > b.size - at - 8) fail(fmt::format("has a cell of {} bytes in {}", t.nbytes, b.size - at - 8));
    matrix(Bytes{b.data + at + 8, t.nbytes}, depth + 1);
    return at + 8 + padded(t.nbytes);
  }

  std::vector<unsigned char> inflate(Bytes b) const {
    z_stream z{};
    if (inflateInit(&z) != Z_OK) fail("cannot be inflated (zlib)");
    std::vector<unsigned char> out;
    z.next_in = const_cast<unsigned char*>(b.data);  // zlib's API is not const-correct
    z.avail_in = static_cast<uInt>(b.size);
    unsigned char chunk[16384];
    int rc = Z_OK;
    while (rc == Z_OK) {
      z.next_out = chunk;
      z.avail_out = sizeof(chunk);
      rc = ::inflate(&z, Z_NO_FLUSH);
      // What inflated before an error counts too: matio reads a corrupt
      // stream as far as it inflates, without its checksum.
      out.insert(out.end(), chunk, chunk + (sizeof(chunk) - z.avail_out));
      if (rc != Z_OK && rc != Z_STREAM_END) break;
      if (out.size() > max_inflated_) {
        inflateEnd(&z);
        fail(fmt::format("inflates to more than {} bytes", max_inflated_));
      }
      if (z.avail_in == 0 && rc == Z_OK && z.avail_out != 0) break;  // truncated stream
    }
    inflateEnd(&z);
    // A truncated or corrupt stream is checked as far as it inflated: a
    // matrix that declares more bytes than that is refused.
    return out;
  }

  fs::path path_;
  bool swapped_;
  std::size_t max_inflated_;
  std::size_t offset_ = 128;
};

}  // namespace

void check_mat_v5_structure(const fs::path& path, std::size_t max_inflated_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(fmt::format("{}: cannot open", path.string()));
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 128) return;  // not MAT 5: matio decides
  const unsigned char* h = bytes.data();
  const bool native = h[126] == 'I' && h[127] == 'M';
  const bool swapped = h[126] == 'M' && h[127] == 'I';
  if (!native && !swapped) return;
  std::uint16_t version;
  std::memcpy(&version, h + 124, 2);
  if (swapped) version = static_cast<std::uint16_t>((version >> 8) | (version << 8));
  if (version != 0x0100) return;  // 0x0200: MAT 7.3 (HDF5)
  Walker(path, swapped, max_inflated_bytes).file(Bytes{bytes.data(), bytes.size()});
}

}  // namespace aerolpv
