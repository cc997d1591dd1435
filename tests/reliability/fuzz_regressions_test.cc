// SPDX-License-Identifier: Apache-2.0
// Inputs found or tried by the libFuzzer targets (tests/fuzz/), kept inline:
// each must give the documented aerolpv::Error (or succeed), never a crash,
// a hang or another exception type. docs/reliability.md has the fuzz runs.
#include <sys/stat.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/core/error.h"
#include "aerolpv/io/lpv_export.h"
#include "aerolpv/io/mat_export.h"
#include "aerolpv/io/mat_v5_structure.h"
#include "aerolpv/sim/signals.h"
#include "aerolpv/tables/table_csv.h"
#include "aerolpv/trim/grid_range.h"
#include "reliability/cli_process.h"
#include "test_utilities/temp_dir.h"

namespace aerolpv {
namespace {

using test::ScratchDir;
namespace fs = std::filesystem;

TEST(ReliabilityFuzzRegressions, TableCsvEdgeCasesThrowDataError) {
  const std::vector<std::string> bad_1d = {
      "",
      "\n\n#only comments\n",
      "mach,value",
      "mach,value\n0.1",
      "mach,value\n0.1,",
      "mach,value\n,1",
      "mach,value\n0.1,1,2",
      "mach,value\n0.2,1\n0.1,2",
      "mach,value\n0.1,1\n0.1,2",
      "mach,value\nnan,1",
      "mach,value\n0.1,inf",
      "mach,value\n0.1,1e999",
      "mach,value\n0x1p3,1",
      "mach,value\n++1,1",
      "mach,value\n1 2,3",
      std::string("mach,value\n0.1,1\0", 17),
      "mach\\alt_ft,0\n0,1",
  };
  for (const std::string& text : bad_1d) {
    EXPECT_THROW(parse_table1d_csv(text, "t.csv", "t", "mach"), DataError) << '"' << text << '"';
  }
  const std::vector<std::string> bad_2d = {
      "mach\\alt_ft",
      "mach\\alt_ft,",
      "mach\\alt_ft,0,0\n0,1,2",
      "mach\\alt_ft,0,1\n0,1",
      "mach\\alt_ft,0,1\n0,1,2,3",
      "mach\\alt_ft,0,1\n1,1,2\n0,3,4",
      "mach\\alt_ft,0,1\n0,1,nan",
      "alt_ft\\mach,0,1\n0,1,2",
  };
  for (const std::string& text : bad_2d) {
    EXPECT_THROW(parse_table2d_csv(text, "t.csv", "t", "mach", "alt_ft"), DataError) << '"' << text << '"';
  }
}

TEST(ReliabilityFuzzRegressions, GridRangeEdgeCasesThrowInputError) {
  for (const char* text : {"", " ", ":", "::", "1:2", "1:2:3:4", "1:2:0", "1:2:-1", "2:1:1", "1:2:nan",
                           "0:1e300:1e-300", "-1e308:1e308:1e307", "0:1:1e-7", "1,1", "2,1", "1,",
                           ",1", "1e999", "0x10", "1:2:1,1.5", "--1"}) {
    EXPECT_THROW(parse_range(text), InputError) << '"' << text << '"';
  }
  EXPECT_EQ(parse_range("0:1:0.1").size(), 11u);
  EXPECT_EQ(parse_range("0:1:0.1").back(), 1.0);
  EXPECT_EQ(parse_range(" 120:200:10 , 250").size(), 10u);
}

TEST(ReliabilityFuzzRegressions, InputSpecEdgeCasesThrowInputOrDataError) {
  ScratchDir dir("fuzz_specs");
  for (const char* spec :
       {"", "=", "elevator", "elevator=", "elevator=step", "elevator=step:", "elevator=step:1",
        "elevator=step:1:", "elevator=step::1", "elevator=step:1:2:3", "elevator=step:nan:1",
        "elevator=step:1:inf", "elevator=step:1e999:1", "elevator=pulses:", "elevator=pulses:,",
        "elevator=pulses:1-:1", "elevator=pulses:-1:1", "elevator=pulses:2-1:1", "elevator=pulses:1-1:1",
        "elevator=pulses:1e-1:1", "elevator=pulses:1--2:1", "elevator=doublet:1:0:1",
        "elevator=doublet:1:-1:1", "elevator=csv:", "elevator=csv:missing.csv", "elevator=csv:.",
        "aileron=step:1:1", "elevator=ramp:1:1", "elevator=step:+-1:1", "elevator=step:++1:1"}) {
    try {
      parse_input_specs({spec}, dir.path());
      ADD_FAILURE() << "accepted: " << spec;
    } catch (const InputError&) {
    } catch (const DataError&) {
    }
  }
}

TEST(ReliabilityFuzzRegressions, SignalCsvEdgeCasesThrowDataError) {
  ScratchDir dir("fuzz_series");
  const std::vector<std::string> bad = {
      "", "#c\n", "time_s,value", "time_s,value\n", "time_s,value\n0", "time_s,value\n0,1,2",
      "time_s,value\n1,0\n0,1", "time_s,value\n0,0\n0,1", "time_s,value\nnan,0", "time_s,value\n0,inf",
      "value,time_s\n0,0", "time_s;value\n0;0",
  };
  for (const std::string& text : bad) {
    const fs::path file = dir / "s.csv";
    {
      std::ofstream(file, std::ios::binary) << text;
    }
    EXPECT_THROW(read_signal_csv(file), DataError) << '"' << text << '"';
  }
  EXPECT_THROW(read_signal_csv(dir.path()), DataError) << "a directory";
}

TEST(ReliabilityFuzzRegressions, AircraftJsonEdgeCasesThrowDataError) {
  ScratchDir dir("fuzz_aircraft");
  const fs::path data = fs::path(AEROLPV_TEST_DATA_DIR) / "b747";
  for (const char* sub : {"tables", "engine", "corrections"}) fs::create_directory_symlink(data / sub, dir / sub);
  const std::string good = test::slurp(data / "aircraft.json");
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  const std::vector<std::string> bad = {
      "", "{", "[]", "null", "{}", "\"x\"", "{\"geometry\":1}",
      replaced("\"wing_area_ft2\": 5500.0", "\"wing_area_ft2\": \"5500\""),
      replaced("\"wing_area_ft2\": 5500.0", "\"wing_area_ft2\": -1"),
      replaced("\"engines\": 4", "\"engines\": 0"),
      replaced("\"elevator_deg\": [-23.0, 15.0]", "\"elevator_deg\": [15.0, -23.0]"),
      replaced("\"elevator_deg\": [-23.0, 15.0]", "\"elevator_deg\": [-23.0]"),
      replaced("\"tables/CL_q_mach_alt.csv\"", "\"tables/missing.csv\""),
      replaced("\"tables/CL_q_mach_alt.csv\"", "\"tables\""),
      replaced("\"tables/CL_q_mach_alt.csv\"", "\"\""),
      replaced("\"tables/CL_q_mach_alt.csv\"", "\"tables/CL_q_cg_factor.csv\""),
      replaced("\"tables/CL_q_mach_alt.csv\"", "7"),
  };
  for (const std::string& text : bad) {
    std::ofstream(dir / "aircraft.json", std::ios::binary | std::ios::trunc) << text;
    EXPECT_THROW(load_aircraft(dir.path()), DataError) << text.substr(0, 80);
  }
  std::ofstream(dir / "aircraft.json", std::ios::binary | std::ios::trunc) << good;
  EXPECT_NO_THROW(load_aircraft(dir.path()));
}

// Found by fuzz_aircraft_json (scripts/fuzz_long.sh, after 171 s and 176,852
// runs): a number that overflows a double makes nlohmann::json::parse throw
// json::out_of_range (406), which read_json() in
// src/aircraft/aircraft_loader.cc does not catch (it catches only
// json::parse_error), so the CLI ends with "internal error" and exit code 3
// instead of a data error naming the file. Fix: catch json::exception there.
TEST(ReliabilityFuzzRegressions, AircraftJsonNumberOverflowIsADataError) {
  ScratchDir dir("fuzz_overflow");
  const fs::path data = fs::path(AEROLPV_TEST_DATA_DIR) / "b747";
  for (const char* sub : {"tables", "engine", "corrections"}) fs::create_directory_symlink(data / sub, dir / sub);
  // The fuzzer's input, reduced to the number that matters, and the plain case.
  for (const char* text :
       {"{\"geometry\": {\"moment_reference_mac\": "
        "0.25000000000000000000000000000000000000000000000E000000000000018446744073709551615}}",
        "{\"geometry\": {\"wing_area_ft2\": 1e400}}", "[1e400]", "-1e400"}) {
    std::ofstream(dir / "aircraft.json", std::ios::binary | std::ios::trunc) << text;
    EXPECT_THROW(load_aircraft(dir.path()), DataError) << text;
  }
}

// Found while writing fuzz_lpv_export_json (review of LpvExport::from_json):
// a value of the wrong JSON type made nlohmann throw type_error ("internal
// error"), a huge shape asked for its allocation before any check, and the
// Python reader read a FIFO without end. Each is now a DataError.
nlohmann::json small_export() {
  const fs::path seed =
      fs::path(AEROLPV_TEST_DATA_DIR).parent_path() / "tests/fuzz/corpus/lpv_export_json/jacobian_grid_2x1x1.json";
  std::ifstream in(seed);
  return nlohmann::json::parse(in);
}

TEST(ReliabilityFuzzRegressions, LpvExportJsonSeedReadsBack) {
  const LpvExport e = LpvExport::from_json(small_export());
  EXPECT_EQ(e.size(), 2u);
  EXPECT_EQ(e.model, "jacobian-grid");
}

TEST(ReliabilityFuzzRegressions, LpvExportJsonWrongTypesAreDataErrors) {
  nlohmann::json j = small_export();
  j["fields"][0]["per_point"] = "yes";
  EXPECT_THROW(LpvExport::from_json(j), DataError);
  j = small_export();
  j["fields"][0]["unit"] = 3;
  EXPECT_THROW(LpvExport::from_json(j), DataError);
  j = small_export();
  j["alpha_rad"] = "not an array";
  EXPECT_THROW(LpvExport::from_json(j), DataError);
}

TEST(ReliabilityFuzzRegressions, LpvExportJsonHugeShapeIsRefusedBeforeAllocating) {
  nlohmann::json j = small_export();
  j["fields"][0]["shape"] = {100000, 100000};
  EXPECT_THROW(LpvExport::from_json(j), DataError);
  j["fields"][0]["shape"] = {1'000'000'000'000LL};
  EXPECT_THROW(LpvExport::from_json(j), DataError);
}

// Found by fuzz_lpv_mat after a few seconds: matio trusts a variable's
// header and callocs ~27 GB; the allocation failed, matio reported the
// variable missing, and the reader threw DataError naming it. Since session
// 10 the structure check refuses the header before matio reads it.
TEST(ReliabilityFuzzRegressions, LpvMatWithAnImpossibleSizeIsADataError) {
  const fs::path file = fs::path(AEROLPV_TEST_FIXTURE_DIR) / "fuzz" / "lpv_mat_huge_calloc.mat";
  try {
    (void)read_lpv_mat(file);
    ADD_FAILURE() << "the crafted file was read";
  } catch (const DataError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not a well-formed MAT 5 file"), std::string::npos) << what;
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
  }
}

// Found by fuzz_lpv_mat (ASan: heap-buffer-overflow in Reader::char_of): a
// text variable whose header promises more characters than matio's buffer
// holds was copied past the buffer. The reader now checks data_type and
// nbytes against the element count for every variable.
TEST(ReliabilityFuzzRegressions, LpvMatTextLongerThanItsBufferIsADataError) {
  const fs::path file = fs::path(AEROLPV_TEST_FIXTURE_DIR) / "fuzz" / "lpv_mat_text_past_buffer.mat";
  EXPECT_THROW((void)read_lpv_mat(file), DataError);
}

/// Little-endian bytes of a 32-bit word.
void put32(std::string& s, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) s.push_back(static_cast<char>((v >> (8 * k)) & 0xffu));
}

/// An miMATRIX element of a 1 x `cells` cell array named "x" holding no cell
/// data, as MAT 5 lays it out (MATLAB's "MAT-File Format"): array flags
/// (class 1, cell), dimensions, a small-format name.
std::string cell_matrix_element(std::uint32_t cells) {
  std::string body;
  put32(body, 6);  // miUINT32, 8 bytes: the array flags
  put32(body, 8);
  put32(body, 1);  // mxCELL_CLASS
  put32(body, 0);
  put32(body, 5);  // miINT32, 8 bytes: the dimensions
  put32(body, 8);
  put32(body, 1);
  put32(body, cells);
  put32(body, (1u << 16) | 1u);  // small element: miINT8, 1 byte, "x"
  body += std::string("x\0\0\0", 4);
  std::string e;
  put32(e, 14);  // miMATRIX
  put32(e, static_cast<std::uint32_t>(body.size()));
  return e + body;
}

/// The 128-byte MAT 5 header (version 0x0100, little-endian 'IM').
std::string mat5_header() {
  std::string h = "MATLAB 5.0 MAT-file, crafted by aerolpv's tests";
  h.resize(124, ' ');
  h += std::string("\x00\x01", 2);
  h += "IM";
  return h;
}

/// `data` as a zlib stream of one stored (uncompressed) deflate block, with
/// its Adler-32: what an miCOMPRESSED element holds, without a compressor.
std::string zlib_stored(const std::string& data) {
  std::string z("\x78\x01", 2);
  z.push_back('\x01');  // final block, stored
  const auto len = static_cast<std::uint16_t>(data.size());
  z.push_back(static_cast<char>(len & 0xff));
  z.push_back(static_cast<char>(len >> 8));
  z.push_back(static_cast<char>(~len & 0xff));
  z.push_back(static_cast<char>((~len >> 8) & 0xff));
  z += data;
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : data) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  const std::uint32_t adler = (b << 16) | a;
  for (int k = 3; k >= 0; --k) z.push_back(static_cast<char>((adler >> (8 * k)) & 0xff));
  return z;
}

// Found by fuzz_lpv_mat with a random seed (session 9): a cell array whose
// header declares 16,777,219 cells in a few bytes made matio allocate and
// free as many (over 5 s under ASan). The structure check
// (io/mat_v5_structure.h) refuses it before matio reads it, plain or
// compressed; the same file declaring 0 cells passes the check.
TEST(ReliabilityFuzzRegressions, LpvMatCellArrayDeclaringMillionsOfCellsIsRefusedBeforeMatio) {
  const aerolpv::testing::TempDir dir("mat_cells");
  const std::string huge = cell_matrix_element(16777219u);
  const std::string compressed = zlib_stored(huge);
  std::string packed;
  put32(packed, 15);  // miCOMPRESSED
  put32(packed, static_cast<std::uint32_t>(compressed.size()));
  packed += compressed;
  for (const auto& [name, bytes] : {std::pair<std::string, std::string>{"plain.mat", mat5_header() + huge},
                                    std::pair<std::string, std::string>{"compressed.mat", mat5_header() + packed}}) {
    const fs::path file = dir.path() / name;
    std::ofstream(file, std::ios::binary) << bytes;
    try {
      (void)read_lpv_mat(file);
      ADD_FAILURE() << name << ": no error";
    } catch (const DataError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("declares 16777219 cells in 0 bytes"), std::string::npos) << name << ": " << what;
      EXPECT_NE(what.find(file.string()), std::string::npos) << what;
      EXPECT_NE(what.find("at byte 128"), std::string::npos) << what;
    }
  }
  const fs::path empty = dir.path() / "empty.mat";
  std::ofstream(empty, std::ios::binary) << mat5_header() + cell_matrix_element(0);
  EXPECT_NO_THROW(check_mat_v5_structure(empty));
}

// Found by fuzz_lpv_mat with a random seed after the check above (session
// 10): a compressed variable whose stream is corrupt after its first 384
// bytes declares an 84-million-cell array of 16.8 MB. matio reads a stream as
// far as it inflates, without its checksum, and timed out under ASan; the
// check now counts what inflated before the error and refuses the matrix.
TEST(ReliabilityFuzzRegressions, LpvMatCorruptStreamDeclaringMillionsOfCellsIsRefused) {
  const fs::path file = fs::path(AEROLPV_TEST_FIXTURE_DIR) / "fuzz" / "lpv_mat_corrupt_stream_many_cells.mat";
  try {
    check_mat_v5_structure(file);
    ADD_FAILURE() << "the crafted file passed the check";
  } catch (const DataError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("at byte 1039"), std::string::npos) << what;
    EXPECT_NE(what.find("16777592 bytes"), std::string::npos) << what;
  }
  EXPECT_THROW((void)read_lpv_mat(file), DataError);
}

TEST(ReliabilityFuzzRegressions, LpvExportReadersRefuseAFifo) {
  ScratchDir dir("export_fifo");
  for (const char* name : {"x.json", "x.mat"}) {
    ASSERT_EQ(::mkfifo((dir.path() / name).c_str(), 0600), 0);
    EXPECT_THROW(read_lpv_export(dir.path() / name), DataError) << name;
  }
  EXPECT_THROW(read_lpv_export(dir.path() / "x.txt"), InputError);
}

}  // namespace
}  // namespace aerolpv
