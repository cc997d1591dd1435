// SPDX-License-Identifier: Apache-2.0
// Regression tests of the bugs found by the hardening work (sanitizers,
// fuzzing, property tests, bad-input runs; docs/reliability.md, "Bugs
// found"). Each failed on the code before its fix. The comments describe
// the bug as it was.
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/tables/table.h"
#include "aerolpv/tables/table_csv.h"
#include "aerolpv/trim/grid_range.h"
#include "reliability/cli_process.h"

namespace aerolpv::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Bug 1 (AddressSanitizer: heap-buffer-overflow, include/aerolpv/tables/table.h
// Axis::find): a NaN argument fails every comparison, std::upper_bound returns
// end(), the segment index is n - 1 and the lookup reads values_[n] (one past
// the end). NaN reaches the tables inside an integrator step whose stages
// went non-finite (DOPRI5 and RK4 only check after the whole step).
TEST(ReliabilityRegressions, TableLookupAtNaNStaysInBounds) {
  const Table1D t("t", Axis{"x", {0.0, 1.0, 2.0}}, {10.0, 20.0, 30.0});
  const double v = t(kNaN);
  EXPECT_TRUE(std::isnan(v)) << v;
  const Table2D t2("t2", Axis{"r", {0.0, 1.0, 2.0}}, Axis{"c", {0.0, 1.0}}, {1, 2, 3, 4, 5, 6});
  EXPECT_TRUE(std::isnan(t2(kNaN, 0.5)));
  EXPECT_TRUE(std::isnan(t2(0.5, kNaN)));
}

// Bug 1 through the CLI: RK4 evaluates its stages at a non-finite state
// before it checks (rk4.h, Step), so the absurd thrust below sends NaN to
// the tables (ASan: heap-buffer-overflow at table.h:64 from
// hanke_aero.h, the build-up). The run must end as non_finite_state, exit 1,
// with no sanitizer report (run by scripts/test_sanitizers.sh).
TEST(ReliabilityRegressions, AbsurdInputWithRk4EndsAsNonFiniteWithoutAnOutOfBoundsRead) {
  ScratchDir dir("absurd_rk4");
  const CliResult r = run_cli({"simulate", "--alpha", "2.29", "--speed", "203", "--altitude", "7000",
                               "--input", "thrust=step:1:1e300", "--integrator", "rk4", "--duration",
                               "10", "--out", "x.csv", "--json"},
                              dir.path());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err.find("AddressSanitizer"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "non_finite_state");
  EXPECT_FALSE(j["completed"].get<bool>());
}

// Bug 2 (rapidcheck, PropertyTable): y0 + (y1 - y0) * t is not y1 at t = 1,
// so the value at the last breakpoint and every lookup beyond it differ from
// the data (here 0 instead of 1e-17; -0.0099999999999999985 instead of
// -0.01), and it can leave [min, max] of the data by an ulp.
TEST(ReliabilityRegressions, TableLookupIsExactAtTheLastBreakpointAndBeyond) {
  const Table1D a("a", Axis{"x", {0.0, 1.0}}, {1.0, 1e-17});
  EXPECT_EQ(a(1.0), 1e-17);
  EXPECT_EQ(a(5.0), 1e-17);
  const Table1D b("b", Axis{"x", {0.0, 1.0}}, {0.02, -0.01});
  EXPECT_EQ(b(1.0), -0.01);
  const Table2D c("c", Axis{"r", {0.0, 1.0}}, Axis{"c", {0.0, 1.0}}, {-1000.0, -1e-20, -1.0, -1e-20});
  EXPECT_EQ(c(0.0, 1.0), -1e-20);
  EXPECT_EQ(c(1.0, 1.0), -1e-20);
}

// Bug 3 (review of the parsers, fixed in 9233a78): "+-1" was accepted as -1
// by the table CSV reader (src/tables/table_csv.cc parse_number) and by
// parse_range (src/trim/grid_range.cc parse_number), which skipped a '+' and
// then let std::from_chars read "-1". The --input grammar rejects it too.
TEST(ReliabilityRegressions, PlusMinusSignIsRejectedEverywhere) {
  EXPECT_THROW(parse_table1d_csv("mach,value\n+-1,1\n", "t.csv", "t", "mach"), DataError);
  EXPECT_THROW(parse_table1d_csv("mach,value\n0,+-1\n", "t.csv", "t", "mach"), DataError);
  EXPECT_THROW(parse_range("+-1"), InputError);
  EXPECT_THROW(parse_range("+-2:1:1"), InputError);
}

// With bug 2's fix the lookup takes b - a and x - x0 of table numbers; near
// the largest double those overflow (inf, then NaN at t = 0), so the CSV
// reader refuses magnitudes above 1e300 (kMaxTableMagnitude).
TEST(ReliabilityRegressions, TableNumbersBeyond1e300AreRejected) {
  EXPECT_THROW(parse_table1d_csv("mach,value\n0,1e301\n1,-1e301\n", "t.csv", "t", "mach"), DataError);
  EXPECT_THROW(parse_table1d_csv("mach,value\n-1e308,1\n1,0\n", "t.csv", "t", "mach"), DataError);
  EXPECT_NO_THROW(parse_table1d_csv("mach,value\n0,1e300\n1,-1e300\n", "t.csv", "t", "mach"));
  const Table1D t = parse_table1d_csv("mach,value\n0,1e300\n1,-1e300\n", "t.csv", "t", "mach");
  EXPECT_EQ(t(0.0), 1e300);
  EXPECT_EQ(t(1.0), -1e300);
  EXPECT_EQ(t(0.5), 0.0);
}

// Bug 4 (bad-input runs): `simulate --json` with an --out path that is not
// UTF-8 (legal on Linux) writes the CSV, then nlohmann::json::dump() throws
// type_error 316 and the CLI ends with "internal error" and exit code 3.
TEST(ReliabilityRegressions, SimulateJsonWithANonUtf8OutPath) {
  ScratchDir dir("utf8");
  const CliResult r = run_cli({"simulate", "--alpha", "2.29", "--speed", "203", "--altitude", "7000",
                               "--duration", "1", "--out", "bad\xff.csv", "--json"},
                              dir.path());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NO_THROW({
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j.is_object());
  }) << r.out;
}

// Bug 5 (bad-input runs): a table named in aircraft.json that is not a
// regular file is read without limit: /dev/zero ends in std::bad_alloc
// ("internal error", exit 3) or the OOM killer, a FIFO blocks forever, and
// SIGINT/SIGTERM do not stop it (the handler only sets the flag polled by
// the integrator loop).
TEST(ReliabilityRegressions, ATableThatIsAFifoIsRejected) {
  ScratchDir dir("fifo");
  const fs::path data = fs::path(AEROLPV_TEST_DATA_DIR) / "b747";
  fs::create_directories(dir / "b747");
  for (const char* sub : {"tables", "engine", "corrections"}) {
    fs::create_directory_symlink(data / sub, dir.path() / "b747" / sub);
  }
  ASSERT_EQ(::mkfifo((dir.path() / "b747" / "fifo").c_str(), 0600), 0);
  std::string json = slurp(data / "aircraft.json");
  const std::string from = "\"tables/CL_q_mach_alt.csv\"";
  json.replace(json.find(from), from.size(), "\"fifo\"");
  std::ofstream(dir.path() / "b747" / "aircraft.json") << json;
  const CliResult r = run_cli({"trim", "--alpha", "2.29", "--speed", "203", "--altitude", "7000",
                               "--data-dir", dir.path().string()},
                              dir.path(), {}, std::chrono::seconds(20));
  ASSERT_TRUE(r.finished) << "the loader blocked on a FIFO (killed after 20 s)";
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("fifo"), std::string::npos) << r.err;
}

// Bug 7 (bad-input runs): `trim-map --plot` builds a shell command from the
// --out and --plot paths in single quotes without escaping them
// (apps/aerolpv/cmd_trim_map.cc, std::system), so a quote in a file name
// runs the rest as shell code. Here the name would create INJECTED.
TEST(ReliabilityRegressions, TrimMapPlotPathIsNotPassedThroughAShell) {
  ScratchDir dir("inject");
  const std::string odd = "x';touch INJECTED;'.csv";
  const CliResult r = run_cli({"trim-map", "--alpha", "2:3:1", "--speed", "200:210:10", "--altitude", "7000", "--out",
                               odd, "--plot", "p.png", "--no-progress"},
                              dir.path());
  ASSERT_TRUE(r.finished);
  EXPECT_FALSE(fs::exists(dir / "INJECTED")) << "the output file name was run as a shell command";
  if (r.code != 0) {
    // Only a build without the Python package (the sanitizer build, where no
    // aerolpv.plot is installed either) may fail here, and then before the
    // sweep (exit 2, nothing written).
#ifdef AEROLPV_TEST_HAVE_PYTHON
    FAIL() << "exit " << r.code << ": " << r.err;
#endif
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("aerolpv.plot was not found"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / odd));
    return;
  }
  // The run reached plotting: the PNG was drawn from the file with the odd
  // name, which holds the header and the 2 x 2 grid points.
  const std::string png = slurp(dir / "p.png");
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  ASSERT_TRUE(fs::exists(dir / odd));
  std::istringstream csv(slurp(dir / odd));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("alpha_deg,speed_m_s,altitude_m,", 0), 0u) << line;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 4);
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{".stderr", ".stdout", "p.png", odd}));
}

// Bug 8 (determinism test): `trim-map --altitude 6000,9000` (the list form of
// grid_range.h) is rejected: cmd_trim_map.cc turns a value without ':' into
// "h:h:1", here "6000,9000:6000,9000:1". parse_range(h) alone accepts all forms.
TEST(ReliabilityRegressions, TrimMapAcceptsAnAltitudeList) {
  ScratchDir dir("altlist");
  const CliResult r = run_cli({"trim-map", "--alpha", "2:3:1", "--speed", "200:210:10", "--altitude",
                               "6000,9000", "--out", "x.csv", "--no-progress"},
                              dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  // The list gives the rows of the two single-altitude runs, in order: 2 x 2
  // points at 6000 m, then at 9000 m, each line as `--altitude H` writes it.
  auto data_lines = [](const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  };
  const std::vector<std::string> both = data_lines(slurp(dir / "x.csv"));
  ASSERT_EQ(both.size(), 9u);  // header + 8 points
  std::vector<std::string> expected;
  for (const char* h : {"6000", "9000"}) {
    const std::string out = std::string("h") + h + ".csv";
    const CliResult one = run_cli({"trim-map", "--alpha", "2:3:1", "--speed", "200:210:10", "--altitude", h, "--out",
                                   out, "--no-progress"},
                                  dir.path());
    ASSERT_EQ(one.code, 0) << one.err;
    std::vector<std::string> lines = data_lines(slurp(dir / out));
    ASSERT_EQ(lines.size(), 5u) << h;
    if (expected.empty()) expected.push_back(lines[0]);
    EXPECT_EQ(lines[0], expected[0]);
    expected.insert(expected.end(), lines.begin() + 1, lines.end());
  }
  EXPECT_EQ(both, expected);
  for (size_t k = 1; k < both.size(); ++k) {
    EXPECT_NE(both[k].find(k <= 4 ? ",6000," : ",9000,"), std::string::npos) << both[k];
  }
}

}  // namespace
}  // namespace aerolpv::test
