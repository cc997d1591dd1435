// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/sim/signals.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "test_utilities/temp_dir.h"

namespace aerolpv {
namespace {

using ::testing::HasSubstr;

constexpr double kEps = 1e-9;
constexpr double kDeg = units::kDegToRad;

// ---------------------------------------------------------------- shapes

TEST(SignalShapes, StepIsRightContinuous) {
  const Signal s = Signal::Step(2.0, 0.5);
  EXPECT_EQ(s.kind(), Signal::Kind::kStep);
  EXPECT_EQ(s.value(2.0 - kEps), 0.0);
  EXPECT_EQ(s.value(2.0), 0.5);
  EXPECT_EQ(s.value(2.0 + kEps), 0.5);
  EXPECT_EQ(s.value(1e9), 0.5);
  EXPECT_EQ(s.left_value(2.0), 0.0);
  EXPECT_EQ(s.left_value(2.0 + kEps), 0.5);
  EXPECT_EQ(s.breakpoints(), std::vector<double>{2.0});
  EXPECT_TRUE(s.piecewise_constant());
}

TEST(SignalShapes, PulsesBothSidesOfEveryEdge) {
  const Signal s = Signal::Pulses({{2.0, 5.0, 0.5}, {12.0, 15.0, -0.5}});
  for (const double t : {0.0, 2.0 - kEps, 5.0, 5.0 + kEps, 12.0 - kEps, 15.0, 20.0}) {
    EXPECT_EQ(s.value(t), 0.0) << t;
  }
  for (const double t : {2.0, 2.0 + kEps, 5.0 - kEps}) EXPECT_EQ(s.value(t), 0.5) << t;
  for (const double t : {12.0, 12.0 + kEps, 15.0 - kEps}) EXPECT_EQ(s.value(t), -0.5) << t;
  EXPECT_EQ(s.left_value(2.0), 0.0);
  EXPECT_EQ(s.left_value(5.0), 0.5);
  EXPECT_EQ(s.left_value(12.0), 0.0);
  EXPECT_EQ(s.left_value(15.0), -0.5);
  EXPECT_EQ(s.breakpoints(), (std::vector<double>{2.0, 5.0, 12.0, 15.0}));
}

TEST(SignalShapes, OverlappingPulsesAdd) {
  const Signal s = Signal::Pulses({{1.0, 4.0, 1.0}, {2.0, 3.0, 2.0}});
  EXPECT_EQ(s.value(1.5), 1.0);
  EXPECT_EQ(s.value(2.5), 3.0);
  EXPECT_EQ(s.value(3.5), 1.0);
  EXPECT_EQ(s.breakpoints(), (std::vector<double>{1.0, 2.0, 3.0, 4.0}));
}

TEST(SignalShapes, DoubletBothSidesOfEveryEdge) {
  const Signal s = Signal::Doublet(2.0, 8.0, 5.0);
  EXPECT_EQ(s.kind(), Signal::Kind::kDoublet);
  EXPECT_EQ(s.value(2.0 - kEps), 0.0);
  EXPECT_EQ(s.value(2.0), 5.0);
  EXPECT_EQ(s.value(10.0 - kEps), 5.0);
  EXPECT_EQ(s.value(10.0), -5.0);
  EXPECT_EQ(s.value(18.0 - kEps), -5.0);
  EXPECT_EQ(s.value(18.0), 0.0);
  EXPECT_EQ(s.left_value(10.0), 5.0);
  EXPECT_EQ(s.left_value(18.0), -5.0);
  EXPECT_EQ(s.breakpoints(), (std::vector<double>{2.0, 10.0, 18.0}));
}

TEST(SignalShapes, SeriesInterpolatesAndHoldsEnds) {
  const Signal s = Signal::Series({1.0, 2.0, 4.0}, {10.0, 20.0, 0.0});
  EXPECT_FALSE(s.piecewise_constant());
  EXPECT_EQ(s.value(0.0), 10.0);
  EXPECT_EQ(s.value(1.0), 10.0);
  EXPECT_DOUBLE_EQ(s.value(1.5), 15.0);
  EXPECT_EQ(s.value(2.0), 20.0);
  EXPECT_DOUBLE_EQ(s.value(3.0), 10.0);
  EXPECT_EQ(s.value(4.0), 0.0);
  EXPECT_EQ(s.value(100.0), 0.0);
  EXPECT_DOUBLE_EQ(s.left_value(3.0), 10.0);
  EXPECT_EQ(s.breakpoints(), (std::vector<double>{1.0, 2.0, 4.0}));
  const Signal one = Signal::Series({3.0}, {7.0});
  EXPECT_EQ(one.value(0.0), 7.0);
  EXPECT_EQ(one.value(9.0), 7.0);
}

TEST(SignalShapes, FactoriesRejectBadValues) {
  const double nan = std::nan("");
  EXPECT_THROW(Signal::Step(nan, 1.0), InputError);
  EXPECT_THROW(Signal::Step(1.0, INFINITY), InputError);
  EXPECT_THROW(Signal::Pulses({}), InputError);
  EXPECT_THROW(Signal::Pulses({{2.0, 2.0, 1.0}}), InputError);
  EXPECT_THROW(Signal::Pulses({{2.0, 1.0, 1.0}}), InputError);
  EXPECT_THROW(Signal::Pulses({{0.0, 1.0, nan}}), InputError);
  EXPECT_THROW(Signal::Doublet(0.0, 0.0, 1.0), InputError);
  EXPECT_THROW(Signal::Doublet(0.0, -1.0, 1.0), InputError);
  EXPECT_THROW(Signal::Series({}, {}), InputError);
  EXPECT_THROW(Signal::Series({0.0, 1.0}, {1.0}), InputError);
  EXPECT_THROW(Signal::Series({0.0, 0.0}, {1.0, 2.0}), InputError);
  EXPECT_THROW(Signal::Series({0.0, 1.0}, {1.0, nan}), InputError);
}

TEST(SignalInputSignals, IncrementUsesChannelsAndDiscontinuitiesAreSortedUnique) {
  InputSignals in;
  in.elevator.push_back(Signal::Step(2.0, 0.1));
  in.elevator.push_back(Signal::Step(4.0, 0.2));
  in.stabilizer.push_back(Signal::Doublet(2.0, 1.0, 0.3));
  in.thrust.push_back(Signal::Pulses({{0.0, 1.0, 1000.0}, {5.0, 70.0, 500.0}}));
  const InputVectord u = in.increment_at(3.5);
  EXPECT_DOUBLE_EQ(u(InputIndex::kElevator), 0.1);
  EXPECT_DOUBLE_EQ(u(InputIndex::kStabilizer), -0.3);
  EXPECT_DOUBLE_EQ(u(InputIndex::kThrust), 0.0);
  const InputVectord u4 = in.increment_at(4.0);
  EXPECT_DOUBLE_EQ(u4(InputIndex::kElevator), 0.3);
  EXPECT_DOUBLE_EQ(u4(InputIndex::kStabilizer), 0.0);
  const InputVectord u4l = in.increment_left_of(4.0);
  EXPECT_DOUBLE_EQ(u4l(InputIndex::kElevator), 0.1);
  EXPECT_DOUBLE_EQ(u4l(InputIndex::kStabilizer), -0.3);
  // 0 and 70 are not strictly inside (0, 60).
  EXPECT_EQ(in.discontinuities(0.0, 60.0), (std::vector<double>{1.0, 2.0, 3.0, 4.0, 5.0}));
  EXPECT_EQ(in.discontinuities(2.0, 4.0), std::vector<double>{3.0});
  EXPECT_TRUE(in.piecewise_constant());
  EXPECT_FALSE(in.empty());
  EXPECT_TRUE(InputSignals{}.empty());
}

// ---------------------------------------------------------------- grammar

InputSignals parse(const std::vector<std::string>& specs) { return parse_input_specs(specs, "."); }

TEST(SignalGrammar, ParsesStepInDegrees) {
  const InputSignals in = parse({"elevator=step:2:-0.5"});
  ASSERT_EQ(in.elevator.size(), 1u);
  EXPECT_TRUE(in.stabilizer.empty());
  EXPECT_EQ(in.elevator[0].value(2.0 - kEps), 0.0);
  EXPECT_DOUBLE_EQ(in.elevator[0].value(2.0), -0.5 * kDeg);
  EXPECT_EQ(in.elevator[0].description(), "elevator=step:2:-0.5");
}

TEST(SignalGrammar, ParsesPulsesWithSignedAmplitudes) {
  const InputSignals in = parse({"stabilizer=pulses:2-5:+0.5,12-15:-0.5"});
  ASSERT_EQ(in.stabilizer.size(), 1u);
  const Signal& s = in.stabilizer[0];
  EXPECT_DOUBLE_EQ(s.value(2.0), 0.5 * kDeg);
  EXPECT_EQ(s.value(5.0), 0.0);
  EXPECT_DOUBLE_EQ(s.value(12.0), -0.5 * kDeg);
  EXPECT_DOUBLE_EQ(s.left_value(15.0), -0.5 * kDeg);
  EXPECT_EQ(s.value(15.0), 0.0);
  EXPECT_EQ(in.discontinuities(0, 60), (std::vector<double>{2.0, 5.0, 12.0, 15.0}));
}

TEST(SignalGrammar, ParsesDoublet) {
  const InputSignals in = parse({"stabilizer=doublet:2:8:5"});
  const Signal& s = in.stabilizer.at(0);
  EXPECT_DOUBLE_EQ(s.value(2.0), 5.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.value(9.99), 5.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.value(10.0), -5.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.value(17.99), -5.0 * kDeg);
  EXPECT_EQ(s.value(18.0), 0.0);
}

TEST(SignalGrammar, ParsesPaperStrongDoubletAsPulses) {
  // Marcos & Balas: +5 deg on 2-10 s, -5 deg on 20-28 s.
  const InputSignals in = parse({"stabilizer=pulses:2-10:+5,20-28:-5"});
  const Signal& s = in.stabilizer.at(0);
  EXPECT_EQ(s.value(1.99), 0.0);
  EXPECT_DOUBLE_EQ(s.value(2.0), 5.0 * kDeg);
  EXPECT_EQ(s.value(10.0), 0.0);
  EXPECT_EQ(s.value(19.99), 0.0);
  EXPECT_DOUBLE_EQ(s.value(20.0), -5.0 * kDeg);
  EXPECT_EQ(s.value(28.0), 0.0);
}

TEST(SignalGrammar, ThrustIsInNewtonPerEngine) {
  const InputSignals in = parse({"thrust=step:2:40000"});
  EXPECT_DOUBLE_EQ(in.increment_at(3.0)(InputIndex::kThrust), 40000.0);
  EXPECT_DOUBLE_EQ(in.increment_at(3.0)(InputIndex::kElevator), 0.0);
}

TEST(SignalGrammar, SeveralSpecsForOneChannelAdd) {
  const InputSignals in =
      parse({"elevator=step:2:1", "elevator=pulses:3-4:2", "stabilizer=step:1:-1"});
  EXPECT_EQ(in.elevator.size(), 2u);
  EXPECT_DOUBLE_EQ(in.increment_at(3.5)(InputIndex::kElevator), 3.0 * kDeg);
  EXPECT_DOUBLE_EQ(in.increment_at(4.5)(InputIndex::kElevator), 1.0 * kDeg);
  EXPECT_DOUBLE_EQ(in.increment_at(4.5)(InputIndex::kStabilizer), -1.0 * kDeg);
}

TEST(SignalGrammar, PulseTimesMayUseExponentsAndNegativeStart) {
  const InputSignals in = parse({"elevator=pulses:1e-1-2e0:1,-1-0.05:2"});
  const Signal& s = in.elevator.at(0);
  EXPECT_EQ(s.breakpoints(), (std::vector<double>{-1.0, 0.05, 0.1, 2.0}));
  EXPECT_DOUBLE_EQ(s.value(0.0), 2.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.value(0.1), 1.0 * kDeg);
}

// Expects `spec` to throw E and the message to quote the spec and `token`.
template <class E>
void expect_spec_error(const std::string& spec, const std::string& token,
                       const std::filesystem::path& base = ".") {
  try {
    parse_input_specs({spec}, base);
    ADD_FAILURE() << "no error for '" << spec << "'";
  } catch (const E& e) {
    const std::string msg = e.what();
    EXPECT_THAT(msg, HasSubstr(token)) << spec;
    EXPECT_THAT(msg, HasSubstr("'" + spec + "'")) << spec;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type for '" << spec << "': " << e.what();
  }
}

TEST(SignalGrammar, ErrorsQuoteTheOffendingToken) {
  expect_spec_error<InputError>("rudder=step:2:1", "unknown channel 'rudder'");
  expect_spec_error<InputError>("Elevator=step:2:1", "'Elevator'");
  expect_spec_error<InputError>("elevator", "CHANNEL=KIND");
  expect_spec_error<InputError>("elevator=ramp:1:2", "unknown signal kind 'ramp'");
  expect_spec_error<InputError>("elevator=", "unknown signal kind ''");
  expect_spec_error<InputError>("elevator=step:2:abc", "malformed number 'abc'");
  expect_spec_error<InputError>("elevator=step:2s:1", "malformed number '2s'");
  expect_spec_error<InputError>("elevator=step:2:++1", "malformed number '++1'");
  expect_spec_error<InputError>("elevator=step:2:+-1", "malformed number '+-1'");
  expect_spec_error<InputError>("elevator=step: :1", "empty number");
  expect_spec_error<InputError>("elevator=step:2:nan", "'nan' is not a finite number");
  expect_spec_error<InputError>("elevator=step:inf:1", "'inf' is not a finite number");
  expect_spec_error<InputError>("elevator=step:2:-infinity", "'-infinity'");
  expect_spec_error<InputError>("elevator=step:2:1e999", "'1e999'");
  expect_spec_error<InputError>("elevator=step:2", "expected 2");
  expect_spec_error<InputError>("elevator=step", "expected 2");
  expect_spec_error<InputError>("elevator=step:2:1:3", "'2:1:3'");
  expect_spec_error<InputError>("stabilizer=doublet:2:8", "expected 3");
  expect_spec_error<InputError>("stabilizer=doublet:2:0:5", "half-width '0'");
  expect_spec_error<InputError>("stabilizer=doublet:2:-8:5", "half-width '-8'");
  expect_spec_error<InputError>("stabilizer=doublet:2:8:x5", "malformed number 'x5'");
  expect_spec_error<InputError>("stabilizer=pulses:5-2:1", "pulse '5-2:1'");
  expect_spec_error<InputError>("stabilizer=pulses:5-5:1", "need T1 > T0");
  expect_spec_error<InputError>("stabilizer=pulses:2-5:1,8-7:1", "pulse '8-7:1'");
  expect_spec_error<InputError>("stabilizer=pulses:2:1", "time range '2'");
  expect_spec_error<InputError>("stabilizer=pulses:2-5", "pulse '2-5'");
  expect_spec_error<InputError>("stabilizer=pulses:2-5:1,", "pulse ''");
  expect_spec_error<InputError>("stabilizer=pulses:", "no pulses");
  expect_spec_error<InputError>("stabilizer=pulses:2-nan:1", "'nan'");
  expect_spec_error<InputError>("stabilizer=pulses:2-x:1", "malformed number 'x'");
  expect_spec_error<InputError>("elevator=csv:", "no file");
  expect_spec_error<DataError>("elevator=csv:no_such_file.csv", "no_such_file.csv");
}

// ---------------------------------------------------------------- CSV

class SignalCsv : public ::testing::Test {
 protected:

  std::filesystem::path Write(const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

  // Expects read_signal_csv to throw DataError naming the file and `line_token`.
  void ExpectCsvError(const std::string& text, const std::string& line_token,
                      const std::string& detail) {
    const std::filesystem::path p = Write("bad.csv", text);
    try {
      read_signal_csv(p);
      ADD_FAILURE() << "no error for\n" << text;
    } catch (const DataError& e) {
      const std::string msg = e.what();
      EXPECT_THAT(msg, HasSubstr(p.string()));
      EXPECT_THAT(msg, HasSubstr(line_token));
      EXPECT_THAT(msg, HasSubstr(detail));
    }
  }

  const aerolpv::testing::TempDir tmp_{"signal_test"};  // unique, removed after the test
  const std::filesystem::path dir_ = tmp_.path();
};

TEST_F(SignalCsv, ReadsSeriesWithCommentsAndInterpolates) {
  const auto p = Write("elev.csv",
                       "# elevator schedule\n"
                       "time_s,value\n"
                       "\n"
                       "0,0\r\n"
                       "# a comment between rows\n"
                       "1.0, 2.0\n"
                       "3,-2\n");
  const Signal s = read_signal_csv(p);
  EXPECT_EQ(s.kind(), Signal::Kind::kSeries);
  EXPECT_EQ(s.series_time_s(), (std::vector<double>{0.0, 1.0, 3.0}));
  EXPECT_DOUBLE_EQ(s.value(0.5), 1.0);
  EXPECT_DOUBLE_EQ(s.value(2.0), 0.0);
  EXPECT_DOUBLE_EQ(s.value(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(s.value(10.0), -2.0);
  EXPECT_EQ(s.breakpoints(), (std::vector<double>{0.0, 1.0, 3.0}));
}

TEST_F(SignalCsv, GrammarLoadsRelativeToBaseDirInDegrees) {
  Write("series.csv", "time_s,value\n0,0\n2,4\n");
  const InputSignals in = parse_input_specs({"elevator=csv:series.csv"}, dir_);
  ASSERT_EQ(in.elevator.size(), 1u);
  EXPECT_DOUBLE_EQ(in.increment_at(1.0)(InputIndex::kElevator), 2.0 * kDeg);
  EXPECT_FALSE(in.piecewise_constant());
  const InputSignals thrust = parse_input_specs({"thrust=csv:" + (dir_ / "series.csv").string()}, "/");
  EXPECT_DOUBLE_EQ(thrust.increment_at(1.0)(InputIndex::kThrust), 2.0);
  expect_spec_error<DataError>("elevator=csv:missing.csv", (dir_ / "missing.csv").string(), dir_);
}

TEST_F(SignalCsv, ErrorsNameFileAndLine) {
  ExpectCsvError("0,1\n1,2\n", "line 1", "header 'time_s,value'");
  ExpectCsvError("# c\ntime,value\n0,1\n", "line 2", "header");
  ExpectCsvError("time_s,value\n0,1\n1,2,3\n", "line 3", "2 columns");
  ExpectCsvError("time_s,value\n0,1\n1\n", "line 3", "2 columns");
  ExpectCsvError("time_s,value\n0,1\n2,2\n2,3\n", "line 4", "strictly increase");
  ExpectCsvError("time_s,value\n0,1\n2,2\n1,3\n", "line 4", "strictly increase");
  ExpectCsvError("time_s,value\n0,nan\n", "line 2", "'nan' is not a finite number");
  ExpectCsvError("time_s,value\ninf,1\n", "line 2", "'inf'");
  ExpectCsvError("time_s,value\n0,1x\n", "line 2", "malformed number '1x'");
  ExpectCsvError("time_s,value\n# nothing\n", "", "no data rows");
  ExpectCsvError("", "", "empty");
  try {
    read_signal_csv(dir_ / "absent.csv");
    ADD_FAILURE() << "no error";
  } catch (const DataError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("absent.csv"));
  }
}

}  // namespace
}  // namespace aerolpv
