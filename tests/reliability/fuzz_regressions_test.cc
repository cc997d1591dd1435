// Inputs found or tried by the libFuzzer targets (tests/fuzz/), kept inline:
// each must give the documented aerolpv::Error (or succeed), never a crash,
// a hang or another exception type. docs/reliability.md has the fuzz runs.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/core/error.h"
#include "aerolpv/sim/signals.h"
#include "aerolpv/tables/table_csv.h"
#include "aerolpv/trim/grid_range.h"
#include "reliability/cli_process.h"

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

}  // namespace
}  // namespace aerolpv
