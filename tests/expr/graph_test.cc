// SPDX-License-Identifier: Apache-2.0
// The expression graph against hand-written formulas, its AD derivatives
// against central differences, the affine coefficient against the slope of
// the function, and the builder's refusals.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/scalar.h"
#include "aerolpv/expr/graph.h"
#include "aerolpv/expr/graph_builder.h"

namespace aerolpv::expr {
namespace {

Table1D cl_table() {
  return Table1D("cl_alpha", Axis{"alpha_rad", {-0.2, 0.0, 0.2, 0.4}}, {-1.0, 0.2, 1.5, 1.9});
}

/// The hand-written reference of the graph built by build_lift: the same
/// linear interpolation written out.
double cl_reference(double alpha) {
  const std::vector<double> x = {-0.2, 0.0, 0.2, 0.4}, y = {-1.0, 0.2, 1.5, 1.9};
  if (alpha <= x.front()) return y.front();
  if (alpha >= x.back()) return y.back();
  size_t i = 0;
  while (alpha > x[i + 1]) ++i;
  return y[i] + (y[i + 1] - y[i]) * (alpha - x[i]) / (x[i + 1] - x[i]);
}

struct Lift {
  Graph g;
  int alpha = -1, qbar = -1, alphadot = -1, q = -1;
};

/// L = qbar S (CL(alpha) + 3.1 * sin(alpha) * q + 2 * alphadot) + 7 exp(-alpha^2).
Lift build_lift() {
  GraphBuilder b;
  const int alpha = b.variable("alpha");
  const int qbar = b.variable("qbar");
  const int alphadot = b.variable("alphadot");
  const int q = b.variable("q");
  const int s = b.op(Op::kProduct, {b.constant(2.0), b.constant(50.0)});  // folded to 100
  const int cl = b.table1(cl_table(), alpha);
  const int pitch_term = b.op(Op::kProduct, {b.constant(3.1), b.op(Op::kSin, {alpha}), q});
  const int adot_term = b.op(Op::kProduct, {b.constant(2.0), alphadot});
  const int coef = b.op(Op::kSum, {cl, pitch_term, adot_term});
  const int gauss = b.op(Op::kProduct, {b.constant(7.0), b.op(Op::kExp, {b.op(Op::kNegate, {b.op(Op::kPow, {alpha, b.constant(2.0)})})})});
  const int lift = b.op(Op::kSum, {b.op(Op::kProduct, {qbar, s, coef}), gauss});
  const AffineCoefficient d = b.derivative(lift, alphadot);
  EXPECT_TRUE(d.affine);
  const int at0 = b.at_zero(lift, alphadot);
  Lift out;
  out.g = std::move(b).build({{"lift", lift}, {"dlift_dalphadot", d.node}, {"lift_at_zero", at0}});
  out.alpha = out.g.find_variable("alpha");
  out.qbar = out.g.find_variable("qbar");
  out.alphadot = out.g.find_variable("alphadot");
  out.q = out.g.find_variable("q");
  return out;
}

double lift_reference(double alpha, double qbar, double alphadot, double q) {
  return qbar * 100.0 * (cl_reference(alpha) + 3.1 * std::sin(alpha) * q + 2.0 * alphadot) +
         7.0 * std::exp(-alpha * alpha);
}

template <class T>
std::vector<T> eval(const Graph& g, const std::vector<T>& vars) {
  std::vector<T> values(static_cast<size_t>(g.num_nodes()));
  g.evaluate<T>(vars, values);
  return values;
}

TEST(ExpressionGraph, ValuesMatchTheFormulaWrittenByHand) {
  const Lift l = build_lift();
  for (double alpha : {-0.3, -0.2, -0.05, 0.0, 0.13, 0.2, 0.33, 0.5}) {
    for (double alphadot : {0.0, -0.04, 0.11}) {
      const double qbar = 8000.0, q = 0.02;
      std::vector<double> v(4);
      v[static_cast<size_t>(l.alpha)] = alpha;
      v[static_cast<size_t>(l.qbar)] = qbar;
      v[static_cast<size_t>(l.alphadot)] = alphadot;
      v[static_cast<size_t>(l.q)] = q;
      const std::vector<double> out = eval(l.g, v);
      const double ref = lift_reference(alpha, qbar, alphadot, q);
      EXPECT_NEAR(out[static_cast<size_t>(l.g.find_output("lift"))], ref, 1e-12 * std::abs(ref)) << alpha;
      // The affine split: L = L(alphadot = 0) + dL/dalphadot alphadot.
      EXPECT_NEAR(out[static_cast<size_t>(l.g.find_output("dlift_dalphadot"))], qbar * 100.0 * 2.0, 1e-9);
      EXPECT_NEAR(out[static_cast<size_t>(l.g.find_output("lift_at_zero"))], lift_reference(alpha, qbar, 0.0, q),
                  1e-12 * std::abs(ref));
    }
  }
}

TEST(ExpressionGraph, ConstantSubExpressionsAreFolded) {
  GraphBuilder b;
  const int x = b.variable("x");
  const int c = b.op(Op::kProduct, {b.constant(2.0), b.constant(50.0), b.op(Op::kCos, {b.constant(0.0)})});
  const int y = b.op(Op::kProduct, {c, x});
  const Graph g = std::move(b).build({{"y", y}});
  // x, the folded 100 and the product: the constants 2, 50, 0 and cos are gone.
  EXPECT_EQ(g.num_nodes(), 3);
  const std::vector<double> out = eval<double>(g, {1.5});
  EXPECT_EQ(out[static_cast<size_t>(g.find_output("y"))], 150.0);
}

TEST(ExpressionGraph, AutoDiffDerivativesMatchCentralDifferences) {
  const Lift l = build_lift();
  const int out = l.g.find_output("lift");
  // Away from the table's breakpoints, so the function is smooth there.
  const std::vector<double> x0 = [&] {
    std::vector<double> v(4);
    v[static_cast<size_t>(l.alpha)] = 0.07;
    v[static_cast<size_t>(l.qbar)] = 9000.0;
    v[static_cast<size_t>(l.alphadot)] = 0.03;
    v[static_cast<size_t>(l.q)] = -0.01;
    return v;
  }();
  std::vector<AutoDiffXd> xa(4);
  for (int k = 0; k < 4; ++k) xa[static_cast<size_t>(k)] = make_variable<AutoDiffXd>(x0[static_cast<size_t>(k)], 4, k);
  const std::vector<AutoDiffXd> va = eval(l.g, xa);
  EXPECT_EQ(va[static_cast<size_t>(out)].value(), eval(l.g, x0)[static_cast<size_t>(out)]);
  for (int k = 0; k < 4; ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(x0[static_cast<size_t>(k)]));
    std::vector<double> xp = x0, xm = x0;
    xp[static_cast<size_t>(k)] += h;
    xm[static_cast<size_t>(k)] -= h;
    const double fd = (eval(l.g, xp)[static_cast<size_t>(out)] - eval(l.g, xm)[static_cast<size_t>(out)]) / (2 * h);
    EXPECT_NEAR(va[static_cast<size_t>(out)].derivatives()(k), fd, 1e-6 * std::max(1.0, std::abs(fd))) << k;
  }
}

TEST(ExpressionGraph, NonAffineDependenceIsReportedWithItsOperation) {
  GraphBuilder b;
  const int a = b.variable("alphadot");
  const int x = b.variable("x");
  const int tab = b.table1(cl_table(), a);
  const AffineCoefficient d1 = b.derivative(b.op(Op::kSum, {x, tab}), a);
  EXPECT_FALSE(d1.affine);
  EXPECT_EQ(d1.blocking_op, Op::kTable1);
  const AffineCoefficient d2 = b.derivative(b.op(Op::kProduct, {a, x, a}), a);
  EXPECT_FALSE(d2.affine);
  EXPECT_EQ(d2.blocking_op, Op::kProduct);
  const AffineCoefficient d3 = b.derivative(b.op(Op::kQuotient, {x, a}), a);
  EXPECT_FALSE(d3.affine);
  // Independent of the variable: coefficient zero (no node).
  const AffineCoefficient d4 = b.derivative(b.op(Op::kSin, {x}), a);
  EXPECT_TRUE(d4.affine);
  EXPECT_EQ(d4.node, -1);
}

TEST(ExpressionGraph, DifferenceAndIfThenCoefficients) {
  GraphBuilder b;
  const int a = b.variable("a");
  const int x = b.variable("x");
  // f = x - 3 a - (if x > 1 then 5 a else -2 a)
  const int three_a = b.op(Op::kProduct, {b.constant(3.0), a});
  const int branch = b.op(Op::kIfThen, {b.op(Op::kGreater, {x, b.constant(1.0)}),
                                        b.op(Op::kProduct, {b.constant(5.0), a}),
                                        b.op(Op::kProduct, {b.constant(-2.0), a})});
  const int f = b.op(Op::kDifference, {x, three_a, branch});
  const AffineCoefficient d = b.derivative(f, a);
  ASSERT_TRUE(d.affine);
  const Graph g = std::move(b).build({{"f", f}, {"df", d.node}});
  const int xi = g.find_variable("x"), ai = g.find_variable("a");
  for (double xv : {0.5, 2.0}) {
    std::vector<double> v(2);
    v[static_cast<size_t>(xi)] = xv;
    v[static_cast<size_t>(ai)] = 0.7;
    const std::vector<double> out = eval(g, v);
    const double slope = xv > 1.0 ? -8.0 : -1.0;
    EXPECT_DOUBLE_EQ(out[static_cast<size_t>(g.find_output("df"))], slope);
    EXPECT_NEAR(out[static_cast<size_t>(g.find_output("f"))], xv + slope * 0.7, 1e-14);
  }
}

TEST(ExpressionGraph, MinMaxAbsFollowTheChosenArgumentsDerivative) {
  GraphBuilder b;
  const int x = b.variable("x");
  const int y = b.variable("y");
  const int m = b.op(Op::kMin, {b.op(Op::kProduct, {b.constant(2.0), x}), y});
  const int ab = b.op(Op::kAbs, {x});
  const Graph g = std::move(b).build({{"m", m}, {"abs", ab}});
  std::vector<AutoDiffXd> v = {make_variable<AutoDiffXd>(-1.0, 2, 0), make_variable<AutoDiffXd>(0.5, 2, 1)};
  const std::vector<AutoDiffXd> out = eval(g, v);
  const AutoDiffXd& mv = out[static_cast<size_t>(g.find_output("m"))];
  EXPECT_EQ(mv.value(), -2.0);
  EXPECT_EQ(mv.derivatives()(0), 2.0);
  EXPECT_EQ(mv.derivatives()(1), 0.0);
  const AutoDiffXd& av = out[static_cast<size_t>(g.find_output("abs"))];
  EXPECT_EQ(av.value(), 1.0);
  EXPECT_EQ(av.derivatives()(0), -1.0);
}

TEST(ExpressionGraph, ThreeDimensionalTableInterpolatesBetweenLayers) {
  const Table2D low("low", Axis{"r", {0.0, 1.0}}, Axis{"c", {0.0, 2.0}}, {0.0, 2.0, 1.0, 3.0});
  const Table2D high("high", Axis{"r", {0.0, 1.0}}, Axis{"c", {0.0, 2.0}}, {10.0, 12.0, 11.0, 13.0});
  const Table3D t("t3", Axis{"s", {0.0, 4.0}}, {low, high});
  LookupCounter counter;
  // On a layer: that layer's bilinear value; between: linear in s.
  EXPECT_DOUBLE_EQ(t(0.5, 1.0, 0.0, &counter), 0.5 + 1.0);
  EXPECT_DOUBLE_EQ(t(0.5, 1.0, 4.0, &counter), 10.5 + 1.0);
  EXPECT_DOUBLE_EQ(t(0.5, 1.0, 1.0, &counter), 1.5 + 0.25 * 10.0);
  EXPECT_EQ(counter.clamped, 0);
  EXPECT_DOUBLE_EQ(t(0.5, 1.0, 9.0, &counter), 11.5);  // held at the last layer
  EXPECT_EQ(counter.clamped, 1);
  EXPECT_EQ(counter.first_table, "t3");
}

TEST(ExpressionGraph, BuilderRefusesWrongArityAndForwardReferences) {
  GraphBuilder b;
  const int x = b.variable("x");
  EXPECT_THROW(b.op(Op::kQuotient, {x}), InputError);
  EXPECT_THROW(b.op(Op::kSin, {x, x}), InputError);
  EXPECT_THROW(b.op(Op::kSum, {}), InputError);
  EXPECT_THROW(b.op(Op::kSum, {x, 42}), InputError);
  EXPECT_THROW(b.op(Op::kTable1, {x}), InputError);
  EXPECT_THROW(std::move(b).build({{"y", 7}}), InputError);
}

TEST(ExpressionGraph, ScheduleEvaluatesOnlyWhatTheRootsNeedAfterTheFirstStage) {
  GraphBuilder b;
  const int x = b.variable("x");
  const int late = b.variable("late");
  const int early = b.op(Op::kSin, {x});
  const int combined = b.op(Op::kProduct, {early, late});
  const Graph g = std::move(b).build({{"early", early}, {"combined", combined}});
  const int e = g.find_output("early"), c = g.find_output("combined");
  const std::vector<int> first = g.schedule(std::vector<int>{e});
  std::vector<bool> done(static_cast<size_t>(g.num_nodes()), false);
  for (int i : first) done[static_cast<size_t>(i)] = true;
  const std::vector<int> second = g.schedule(std::vector<int>{c}, done);
  ASSERT_EQ(second.size(), 2u);  // the late variable and the product
  EXPECT_TRUE(g.depends_on(c, g.find_variable("late")));
  EXPECT_FALSE(g.depends_on(e, g.find_variable("late")));
  std::vector<double> vars(2), values(static_cast<size_t>(g.num_nodes()), std::nan(""));
  vars[static_cast<size_t>(g.find_variable("x"))] = 0.3;
  vars[static_cast<size_t>(g.find_variable("late"))] = 2.0;
  g.evaluate<double>(vars, values, first);
  g.evaluate<double>(vars, values, second);
  EXPECT_DOUBLE_EQ(values[static_cast<size_t>(c)], 2.0 * std::sin(0.3));
}

}  // namespace
}  // namespace aerolpv::expr
