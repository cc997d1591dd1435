// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/lti/state_space.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "aerolpv/core/error.h"
#include "aerolpv/lti/hinf_norm.h"

namespace aerolpv::lti {
namespace {

using Complex = std::complex<double>;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;

const double kFrequencies[] = {0.0, 0.05, 0.7, 3.0, 25.0, 900.0};

/// Polynomial in descending powers evaluated at s (Horner).
Complex polyval(const std::vector<double>& c, Complex s) {
  Complex v = 0.0;
  for (const double x : c) v = v * s + x;
  return v;
}

StateSpace random_system(int n, int m, int p, unsigned seed, const std::string& tag) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  auto random = [&](int r, int c) {
    MatrixXd x(r, c);
    for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = normal(rng);
    return x;
  };
  MatrixXd A = random(n, n) - 3.0 * MatrixXd::Identity(n, n);
  std::vector<std::string> states, inputs, outputs;
  for (int i = 0; i < n; ++i) states.push_back(tag + "_x" + std::to_string(i + 1));
  for (int i = 0; i < m; ++i) inputs.push_back(tag + "_u" + std::to_string(i + 1));
  for (int i = 0; i < p; ++i) outputs.push_back(tag + "_y" + std::to_string(i + 1));
  return make_state_space(A, random(n, m), random(p, n), random(p, m), states, inputs, outputs);
}

void expect_close(const MatrixXcd& a, const MatrixXcd& b, double tol = 1e-11) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  EXPECT_LE((a - b).norm(), tol * std::max(1.0, b.norm())) << "got\n" << a << "\nexpected\n" << b;
}

template <typename F>
void expect_throw_with(F&& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no InputError (expected one containing '" << text << "')";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos)
        << "message '" << e.what() << "' lacks '" << text << "'";
  }
}

TEST(LtiStateSpace, TransferFunctionRealisationMatchesPolynomialRatio) {
  const std::vector<std::pair<std::vector<double>, std::vector<double>>> cases = {
      {{1.0}, {1.0, 2.0}},
      {{2.0, 3.0}, {1.0, 4.0, 5.0}},
      {{1.0, 2.0, 3.0}, {2.0, 3.0, 4.0}},       // non-strictly proper, non-monic
      {{0.0, 0.0, 1.0, -1.0}, {1.0, 1.0, 6.0}},  // leading zeros in num
      {{10.0, 100.0}, {1.0, 1000.0}},           // rotation weight 10(s+10)/(s+1000)
      {{20.0}, {1.0, 0.2}},                     // rotation weight 20/(s+0.2)
      {{-3.0, 0.0, 1.0, 2.0}, {0.5, 1.0, 2.0, 3.0}},
      {{5.0}, {2.0}}};                          // static
  for (const auto& [num, den] : cases) {
    const StateSpace sys = transfer_function(num, den, "e", "z");
    EXPECT_EQ(sys.num_states(), static_cast<int>(den.size()) - 1);
    for (const double w : kFrequencies) {
      const Complex s(0.0, w);
      const Complex ref = polyval(num, s) / polyval(den, s);
      const Complex got = frequency_response(sys, w)(0, 0);
      EXPECT_LE(std::abs(got - ref), 1e-12 * std::abs(ref) + 1e-15) << "w " << w;
    }
  }
  const StateSpace w = transfer_function({10.0, 100.0}, {1.0, 1000.0}, "e", "z");
  EXPECT_EQ(w.state_names, std::vector<std::string>{"z_x1"});
  EXPECT_EQ(w.input_names, std::vector<std::string>{"e"});
  EXPECT_EQ(transfer_function({1.0}, {1.0, 1.0, 1.0}, "a", "b", "wq").state_names,
            (std::vector<std::string>{"wq1", "wq2"}));
  // Weight 10(s+10)/(s+1000): gain 0.1 at DC, 10 at high frequency.
  EXPECT_NEAR(std::abs(frequency_response(w, 0.0)(0, 0)), 0.1, 1e-15);
  EXPECT_NEAR(std::abs(frequency_response(w, 1e9)(0, 0)), 10.0, 1e-5);
}

TEST(LtiStateSpace, FirstAndSecondOrderWeights) {
  const StateSpace a = first_order(2.0, 6.0, 0.5, "u", "y");
  const StateSpace b = second_order(1.0, 0.4, 9.0, 0.6, 4.0, "u", "y");
  for (const double w : kFrequencies) {
    const Complex s(0.0, w);
    EXPECT_LE(std::abs(frequency_response(a, w)(0, 0) - (2.0 * s + 6.0) / (s + 0.5)), 1e-12);
    EXPECT_LE(std::abs(frequency_response(b, w)(0, 0) -
                       (s * s + 0.4 * s + 9.0) / (s * s + 0.6 * s + 4.0)),
              1e-12);
  }
}

TEST(LtiStateSpace, TransferFunctionErrors) {
  expect_throw_with([] { transfer_function({1.0}, {0.0, 1.0}, "u", "y"); }, "den[0] = 0");
  expect_throw_with([] { transfer_function({1.0, 2.0, 3.0}, {1.0, 1.0}, "u", "y"); },
                    "improper");
  expect_throw_with([] { transfer_function({1.0, std::nan("")}, {1.0, 1.0}, "u", "y"); },
                    "num[1] = nan");
  expect_throw_with([] { transfer_function({1.0}, {1.0, INFINITY}, "u", "y"); }, "den[1] = inf");
  expect_throw_with([] { transfer_function({}, {1.0}, "u", "y"); }, "num has 0");
  expect_throw_with([] { transfer_function({1.0}, {1.0}, "u", ""); }, "output_names[0] is empty");
}

TEST(LtiStateSpace, ValidateNamesTheField) {
  const StateSpace good = random_system(2, 1, 1, 1, "g");
  auto broken = [&](auto edit) {
    StateSpace s = good;
    edit(s);
    return s;
  };
  expect_throw_with([&] { broken([](StateSpace& s) { s.A.resize(2, 3); }).validate("ctx"); },
                    "ctx: A is 2x3");
  expect_throw_with([&] { broken([](StateSpace& s) { s.B.resize(3, 1); }).validate("ctx"); },
                    "ctx: B is 3x1");
  expect_throw_with([&] { broken([](StateSpace& s) { s.C.resize(1, 3); }).validate("ctx"); },
                    "ctx: C is 1x3");
  expect_throw_with([&] { broken([](StateSpace& s) { s.D.resize(2, 1); }).validate("ctx"); },
                    "ctx: D is 2x1");
  expect_throw_with(
      [&] { broken([](StateSpace& s) { s.C(0, 1) = std::nan(""); }).validate("ctx"); },
      "ctx: C(0, 1) = nan");
  expect_throw_with(
      [&] { broken([](StateSpace& s) { s.A(1, 0) = INFINITY; }).validate("ctx"); },
      "A(1, 0) = inf");
  expect_throw_with(
      [&] { broken([](StateSpace& s) { s.state_names.pop_back(); }).validate("ctx"); },
      "state_names has 1 entries but the system has 2");
  expect_throw_with(
      [&] { broken([](StateSpace& s) { s.state_names[1] = "g_x1"; }).validate("ctx"); },
      "state_names has 'g_x1' twice");
  expect_throw_with([&] { broken([](StateSpace& s) { s.input_names[0] = ""; }).validate("ctx"); },
                    "input_names[0] is empty");
  EXPECT_NO_THROW(good.validate("ctx"));
}

TEST(LtiStateSpace, DefaultNamesAndIndices) {
  const StateSpace s = make_state_space(MatrixXd::Identity(2, 2), MatrixXd::Ones(2, 3),
                                        MatrixXd::Ones(1, 2), MatrixXd::Zero(1, 3));
  EXPECT_EQ(s.state_names, (std::vector<std::string>{"x1", "x2"}));
  EXPECT_EQ(s.input_names, (std::vector<std::string>{"u1", "u2", "u3"}));
  EXPECT_EQ(s.output_names, (std::vector<std::string>{"y1"}));
  EXPECT_EQ(s.input_index("u3"), 2);
  EXPECT_EQ(s.state_index("x2"), 1);
  EXPECT_EQ(s.output_index("y1"), 0);
  expect_throw_with([&] { s.input_index("v"); }, "known inputs: u1, u2, u3");
  const StateSpace k = static_gain(MatrixXd::Constant(2, 1, 3.0), {"e"}, {"a", "b"});
  EXPECT_EQ(k.num_states(), 0);
  EXPECT_EQ(k.output_names, (std::vector<std::string>{"a", "b"}));
  expect_close(frequency_response(k, 1.0), MatrixXcd::Constant(2, 1, 3.0));
  EXPECT_EQ(with_state_prefix(s, "p.").state_names, (std::vector<std::string>{"p.x1", "p.x2"}));
}

TEST(LtiStateSpace, SeriesParallelAppendMatchPartsResponses) {
  const StateSpace g1 = random_system(3, 2, 3, 2, "a");
  const StateSpace g2 = random_system(2, 3, 2, 3, "b");
  const StateSpace g3 = random_system(2, 2, 3, 4, "c");
  const StateSpace s = series(g1, g2), p = parallel(g1, g3), a = append(g1, g2);
  EXPECT_EQ(s.input_names, g1.input_names);
  EXPECT_EQ(s.output_names, g2.output_names);
  EXPECT_EQ(s.num_states(), 5);
  EXPECT_EQ(p.output_names, g1.output_names);
  EXPECT_EQ(a.num_inputs(), 5);
  for (const double w : kFrequencies) {
    const MatrixXcd G1 = frequency_response(g1, w), G2 = frequency_response(g2, w),
                    G3 = frequency_response(g3, w);
    expect_close(frequency_response(s, w), G2 * G1);
    expect_close(frequency_response(p, w), G1 + G3);
    MatrixXcd blk = MatrixXcd::Zero(5, 5);
    blk.topLeftCorner(3, 2) = G1;
    blk.bottomRightCorner(2, 3) = G2;
    expect_close(frequency_response(a, w), blk);
  }
  expect_throw_with([&] { series(g1, g3); }, "series: first has 3 outputs but second has 2 inputs");
  expect_throw_with([&] { parallel(g1, g2); }, "parallel: a has 2 inputs");
  expect_throw_with([&] { parallel(g1, g1); }, "state 'a_x1' appears in both systems");
  expect_throw_with([&] { append(g1, with_state_prefix(g1, "q")); }, "input 'a_u1'");
}

TEST(LtiStateSpace, FeedbackMatchesClosedLoopFormula) {
  const StateSpace g = random_system(3, 2, 2, 5, "g");  // D != 0: feedthrough loop
  const StateSpace k = random_system(2, 2, 2, 6, "k");
  for (const double sign : {-1.0, 1.0, -0.5}) {
    const StateSpace cl = feedback(g, k, sign);
    EXPECT_EQ(cl.input_names, g.input_names);
    EXPECT_EQ(cl.output_names, g.output_names);
    EXPECT_EQ(cl.num_states(), 5);
    for (const double w : kFrequencies) {
      const MatrixXcd G = frequency_response(g, w), K = frequency_response(k, w);
      const MatrixXcd ref = (MatrixXcd::Identity(2, 2) - sign * G * K).partialPivLu().solve(G);
      expect_close(frequency_response(cl, w), ref, 1e-10);
    }
  }
  const StateSpace one = static_gain(MatrixXd::Ones(1, 1), {"u"}, {"y"});
  const StateSpace back = static_gain(MatrixXd::Ones(1, 1), {"y"}, {"v"});
  expect_throw_with([&] { feedback(one, back, 1.0); }, "not well posed");
  EXPECT_NEAR(feedback(one, back, -1.0).D(0, 0), 0.5, 1e-15);
  expect_throw_with([&] { feedback(g, random_system(1, 3, 2, 7, "z")); },
                    "the controller needs 2 inputs and 2 outputs, but it has 3 and 2");
}

TEST(LtiStateSpace, ConnectWeightedInterconnection) {
  // sysic-style generalized plant: e = r - y, z1 = We e, z2 = Wu u,
  // with a plant that has feedthrough; inputs [r, u], outputs [z1, z2, e].
  const StateSpace plant = transfer_function({0.5, 1.0, 4.0}, {1.0, 1.2, 2.0}, "u", "y", "G");
  const StateSpace we = transfer_function({10.0, 100.0}, {1.0, 1000.0}, "e", "z1");
  const StateSpace wu = transfer_function({20.0}, {1.0, 0.2}, "u", "z2");
  const StateSpace p =
      connect({plant, we, wu}, {{"e", {{"r", 1.0}, {"y", -1.0}}}}, {"r", "u"}, {"z1", "z2", "e"});
  EXPECT_EQ(p.num_states(), 4);
  EXPECT_EQ(p.input_names, (std::vector<std::string>{"r", "u"}));
  for (const double w : kFrequencies) {
    const Complex G = frequency_response(plant, w)(0, 0), We = frequency_response(we, w)(0, 0),
                  Wu = frequency_response(wu, w)(0, 0);
    MatrixXcd ref(3, 2);
    ref << We, -We * G, 0.0, Wu, 1.0, -G;
    expect_close(frequency_response(p, w), ref);
  }
}

TEST(LtiStateSpace, ConnectSolvesAlgebraicLoops) {
  // Feedback loop through two summations (one feeding the other), with
  // feedthrough in both plant and controller; external input also an output.
  const StateSpace g = random_system(3, 1, 1, 8, "g");
  const StateSpace k = random_system(2, 1, 1, 9, "k");
  StateSpace gn = g, kn = k;
  gn.input_names = {"u"};
  gn.output_names = {"y"};
  kn.input_names = {"e"};
  kn.output_names = {"c"};
  const StateSpace cl = connect({gn, kn},
                                {{"e", {{"d", 1.0}, {"y", -1.0}}}, {"u", {{"c", 1.0}, {"r", 1.0}}},
                                 {"d", {{"e", 0.25}, {"r", 0.5}}}},
                                {"r"}, {"y", "r"});
  for (const double w : kFrequencies) {
    // d = 0.25 e + 0.5 r, e = d - y  =>  e = (0.5 r - y) / 0.75; u = K e + r; y = G u.
    const Complex G = frequency_response(g, w)(0, 0), K = frequency_response(k, w)(0, 0);
    const Complex y = G * (1.0 + K * 0.5 / 0.75) / (1.0 + G * K / 0.75);
    MatrixXcd ref(2, 1);
    ref << y, 1.0;
    expect_close(frequency_response(cl, w), ref, 1e-10);
  }
}

TEST(LtiStateSpace, ConnectErrorsNameTheSignal) {
  const StateSpace g = transfer_function({1.0}, {1.0, 1.0}, "u", "y", "g");
  const StateSpace h = transfer_function({2.0}, {1.0, 3.0}, "v", "y", "h");
  expect_throw_with([&] { connect({g}, {}, {"r"}, {"y"}); },
                    "connect: blocks[0] input 'u' is driven by no signal (known signals: r, y)");
  expect_throw_with([&] { connect({g}, {}, {"u"}, {"w"}); }, "output 'w' is driven by no signal");
  expect_throw_with([&] { connect({g}, {{"s", {{"q", 1.0}}}}, {"u"}, {"y"}); },
                    "summation 's' term 'q' is driven by no signal");
  expect_throw_with([&] { connect({g, h}, {}, {"u", "v"}, {"y"}); },
                    "signal 'y' is driven twice: by blocks[0] output and by blocks[1] output");
  expect_throw_with([&] { connect({g}, {{"u", {{"y", 1.0}}}}, {"u"}, {"y"}); },
                    "signal 'u' is driven twice");
  const StateSpace g2 = transfer_function({1.0}, {1.0, 2.0}, "y", "z", "g");
  expect_throw_with([&] { connect({g, g2}, {}, {"u"}, {"z"}); },
                    "state 'g1' appears in blocks[0] and blocks[1]");
  // e = r + y with y = e: I - M D is singular.
  const StateSpace one = static_gain(MatrixXd::Ones(1, 1), {"e"}, {"y"});
  expect_throw_with([&] { connect({one}, {{"e", {{"r", 1.0}, {"y", 1.0}}}}, {"r"}, {"y"}); },
                    "algebraic loop through blocks[0] input 'e', summation 'e' is not well posed");
}

TEST(LtiStateSpace, ConnectWithoutLoopUnknowns) {
  // No block inputs and no summations: the outputs are a block's outputs
  // and an external input passed through.
  const StateSpace source = make_state_space(-MatrixXd::Identity(1, 1), MatrixXd(1, 0),
                                             MatrixXd::Ones(1, 1), MatrixXd(1, 0), {"s"}, {},
                                             {"y"});
  const StateSpace c = connect({source}, {}, {"r"}, {"y", "r"});
  EXPECT_EQ(c.num_states(), 1);
  expect_close(c.C.cast<Complex>(), MatrixXd((MatrixXd(2, 1) << 1.0, 0.0).finished()).cast<Complex>());
  expect_close(c.D.cast<Complex>(), MatrixXd((MatrixXd(2, 1) << 0.0, 1.0).finished()).cast<Complex>());
}

TEST(LtiStateSpace, SelectReordersInputsAndOutputs) {
  const StateSpace g = random_system(3, 3, 2, 10, "g");
  const StateSpace s = select(g, {"g_u3", "g_u1"}, {"g_y2"});
  EXPECT_EQ(s.input_names, (std::vector<std::string>{"g_u3", "g_u1"}));
  for (const double w : kFrequencies) {
    const MatrixXcd G = frequency_response(g, w);
    MatrixXcd ref(1, 2);
    ref << G(1, 2), G(1, 0);
    expect_close(frequency_response(s, w), ref);
  }
  expect_throw_with([&] { select(g, {"nope"}, {}); }, "select: no input named 'nope'");
  expect_throw_with([&] { select(g, {"g_u1", "g_u1"}, {}); }, "input_names has 'g_u1' twice");
}

}  // namespace
}  // namespace aerolpv::lti
