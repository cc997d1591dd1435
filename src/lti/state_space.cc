// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/lti/state_space.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "aerolpv/core/error.h"

namespace aerolpv::lti {
namespace {

using Eigen::MatrixXd;
using Names = std::vector<std::string>;

/// Reciprocal condition (sigma_min / sigma_max) below which a loop matrix
/// `I - M D` counts as singular.
constexpr double kSingularRcond = 1e-12;

std::string join(const Names& names) { return fmt::format("{}", fmt::join(names, ", ")); }

void check_size(std::string_view context, std::string_view field, const MatrixXd& m,
                Eigen::Index rows, Eigen::Index cols, std::string_view why) {
  if (m.rows() != rows || m.cols() != cols) {
    throw InputError(fmt::format("{}: {} is {}x{} but must be {}x{} ({})", context, field,
                                 m.rows(), m.cols(), rows, cols, why));
  }
}

void check_finite(std::string_view context, std::string_view field, const MatrixXd& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!std::isfinite(m(i, j))) {
        throw InputError(fmt::format("{}: {}({}, {}) = {} is not finite", context, field, i, j,
                                     m(i, j)));
      }
    }
  }
}

void check_names(std::string_view context, std::string_view field, const Names& names,
                 Eigen::Index expected) {
  if (static_cast<Eigen::Index>(names.size()) != expected) {
    throw InputError(fmt::format("{}: {} has {} entries but the system has {}", context, field,
                                 names.size(), expected));
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) throw InputError(fmt::format("{}: {}[{}] is empty", context, field, i));
    for (std::size_t k = 0; k < i; ++k) {
      if (names[k] == names[i]) {
        throw InputError(fmt::format("{}: {} has '{}' twice (entries {} and {})", context, field,
                                     names[i], k, i));
      }
    }
  }
}

int find_name(std::string_view context, std::string_view kind, const Names& names,
              std::string_view name) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw InputError(
        fmt::format("{}: no {} named '{}' (known {}s: {})", context, kind, name, kind, join(names)));
  }
  return static_cast<int>(it - names.begin());
}

Names default_names(std::string_view prefix, Eigen::Index count) {
  Names names;
  for (Eigen::Index i = 1; i <= count; ++i) names.push_back(fmt::format("{}{}", prefix, i));
  return names;
}

Names concat(const Names& a, const Names& b) {
  Names out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

/// Throws unless the `field` names of `a` and `b` are disjoint.
void check_disjoint(std::string_view context, std::string_view field, const Names& a,
                    const Names& b) {
  for (const auto& name : b) {
    if (std::find(a.begin(), a.end(), name) != a.end()) {
      throw InputError(fmt::format("{}: {} '{}' appears in both systems{}", context, field, name,
                                   field == "state" ? " (rename with with_state_prefix)" : ""));
    }
  }
}

MatrixXd block_diag(const MatrixXd& a, const MatrixXd& b) {
  MatrixXd out = MatrixXd::Zero(a.rows() + b.rows(), a.cols() + b.cols());
  out.topLeftCorner(a.rows(), a.cols()) = a;
  out.bottomRightCorner(b.rows(), b.cols()) = b;
  return out;
}

MatrixXd vstack(const MatrixXd& a, const MatrixXd& b) {
  MatrixXd out(a.rows() + b.rows(), a.cols());
  out << a, b;
  return out;
}

MatrixXd hstack(const MatrixXd& a, const MatrixXd& b) {
  MatrixXd out(a.rows(), a.cols() + b.cols());
  out << a, b;
  return out;
}

/// sigma_min / sigma_max of a square matrix (1 for an empty one).
double reciprocal_condition(const MatrixXd& m) {
  if (m.size() == 0) return 1.0;
  const Eigen::JacobiSVD<MatrixXd> svd(m);
  const auto& s = svd.singularValues();
  return s(0) > 0.0 ? s(s.size() - 1) / s(0) : 0.0;
}

/// lu^-1 rhs; empty operands skip Eigen's solver (which dereferences their data).
MatrixXd solve(const Eigen::PartialPivLU<MatrixXd>& lu, const MatrixXd& rhs) {
  if (rhs.size() == 0) return MatrixXd(rhs.rows(), rhs.cols());
  return lu.solve(rhs);
}

StateSpace finish(StateSpace sys, std::string_view context) {
  sys.validate(context);
  return sys;
}

}  // namespace

void StateSpace::validate(std::string_view context) const {
  const Eigen::Index n = A.rows(), m = B.cols(), p = C.rows();
  check_size(context, "A", A, n, n, "A must be square");
  check_size(context, "B", B, n, m, "rows = number of states");
  check_size(context, "C", C, p, n, "columns = number of states");
  check_size(context, "D", D, p, m, "rows of C x columns of B");
  check_finite(context, "A", A);
  check_finite(context, "B", B);
  check_finite(context, "C", C);
  check_finite(context, "D", D);
  check_names(context, "state_names", state_names, n);
  check_names(context, "input_names", input_names, m);
  check_names(context, "output_names", output_names, p);
}

int StateSpace::input_index(std::string_view name) const {
  return find_name("StateSpace::input_index", "input", input_names, name);
}
int StateSpace::output_index(std::string_view name) const {
  return find_name("StateSpace::output_index", "output", output_names, name);
}
int StateSpace::state_index(std::string_view name) const {
  return find_name("StateSpace::state_index", "state", state_names, name);
}

StateSpace make_state_space(MatrixXd A, MatrixXd B, MatrixXd C, MatrixXd D, Names state_names,
                            Names input_names, Names output_names) {
  if (state_names.empty()) state_names = default_names("x", A.rows());
  if (input_names.empty()) input_names = default_names("u", B.cols());
  if (output_names.empty()) output_names = default_names("y", C.rows());
  return finish({std::move(A), std::move(B), std::move(C), std::move(D), std::move(state_names),
                 std::move(input_names), std::move(output_names)},
                "make_state_space");
}

StateSpace static_gain(MatrixXd D, Names input_names, Names output_names) {
  const Eigen::Index p = D.rows(), m = D.cols();
  if (input_names.empty()) input_names = default_names("u", m);
  if (output_names.empty()) output_names = default_names("y", p);
  return finish({MatrixXd(0, 0), MatrixXd(0, m), MatrixXd(p, 0), std::move(D), {},
                 std::move(input_names), std::move(output_names)},
                "static_gain");
}

StateSpace transfer_function(const std::vector<double>& num, const std::vector<double>& den,
                             std::string input_name, std::string output_name,
                             std::string state_prefix) {
  const std::string ctx = fmt::format("transfer_function({} -> {})", input_name, output_name);
  if (num.empty() || den.empty()) {
    throw InputError(fmt::format("{}: num has {} and den has {} coefficients (need at least one)",
                                 ctx, num.size(), den.size()));
  }
  for (std::size_t i = 0; i < num.size(); ++i) {
    if (!std::isfinite(num[i])) throw InputError(fmt::format("{}: num[{}] = {} is not finite", ctx, i, num[i]));
  }
  for (std::size_t i = 0; i < den.size(); ++i) {
    if (!std::isfinite(den[i])) throw InputError(fmt::format("{}: den[{}] = {} is not finite", ctx, i, den[i]));
  }
  if (den[0] == 0.0) {
    throw InputError(fmt::format("{}: den[0] = 0 but the leading coefficient must be non-zero", ctx));
  }
  // Leading zeros of num do not raise its degree.
  std::size_t first = 0;
  while (first + 1 < num.size() && num[first] == 0.0) ++first;
  const std::size_t num_len = num.size() - first;
  if (num_len > den.size()) {
    throw InputError(fmt::format("{}: num has degree {} but den has degree {} (improper)", ctx,
                                 num_len - 1, den.size() - 1));
  }
  const Eigen::Index n = static_cast<Eigen::Index>(den.size()) - 1;
  // b: num / den[0] padded to n + 1 coefficients; a: den / den[0].
  std::vector<double> b(den.size(), 0.0);
  for (std::size_t k = 0; k < num_len; ++k) b[den.size() - num_len + k] = num[first + k] / den[0];
  MatrixXd A = MatrixXd::Zero(n, n), B = MatrixXd::Zero(n, 1), C(1, n), D(1, 1);
  D(0, 0) = b[0];
  for (Eigen::Index i = 0; i < n; ++i) {
    const double a = den[i + 1] / den[0];
    A(0, i) = -a;
    C(0, i) = b[i + 1] - b[0] * a;
    if (i > 0) A(i, i - 1) = 1.0;
  }
  if (n > 0) B(0, 0) = 1.0;
  if (state_prefix.empty()) state_prefix = output_name + "_x";
  return finish({std::move(A), std::move(B), std::move(C), std::move(D),
                 default_names(state_prefix, n), {std::move(input_name)}, {std::move(output_name)}},
                ctx);
}

StateSpace first_order(double b1, double b0, double a0, std::string input_name,
                       std::string output_name) {
  return transfer_function({b1, b0}, {1.0, a0}, std::move(input_name), std::move(output_name));
}

StateSpace second_order(double b2, double b1, double b0, double a1, double a0,
                        std::string input_name, std::string output_name) {
  return transfer_function({b2, b1, b0}, {1.0, a1, a0}, std::move(input_name),
                           std::move(output_name));
}

StateSpace series(const StateSpace& first, const StateSpace& second) {
  first.validate("series: first");
  second.validate("series: second");
  if (first.num_outputs() != second.num_inputs()) {
    throw InputError(fmt::format("series: first has {} outputs but second has {} inputs",
                                 first.num_outputs(), second.num_inputs()));
  }
  check_disjoint("series", "state", first.state_names, second.state_names);
  StateSpace out;
  out.A = block_diag(first.A, second.A);
  out.A.bottomLeftCorner(second.num_states(), first.num_states()) = second.B * first.C;
  out.B = vstack(first.B, second.B * first.D);
  out.C = hstack(second.D * first.C, second.C);
  out.D = second.D * first.D;
  out.state_names = concat(first.state_names, second.state_names);
  out.input_names = first.input_names;
  out.output_names = second.output_names;
  return finish(std::move(out), "series");
}

StateSpace parallel(const StateSpace& a, const StateSpace& b) {
  a.validate("parallel: a");
  b.validate("parallel: b");
  if (a.num_inputs() != b.num_inputs() || a.num_outputs() != b.num_outputs()) {
    throw InputError(fmt::format(
        "parallel: a has {} inputs and {} outputs but b has {} inputs and {} outputs",
        a.num_inputs(), a.num_outputs(), b.num_inputs(), b.num_outputs()));
  }
  check_disjoint("parallel", "state", a.state_names, b.state_names);
  return finish({block_diag(a.A, b.A), vstack(a.B, b.B), hstack(a.C, b.C), a.D + b.D,
                 concat(a.state_names, b.state_names), a.input_names, a.output_names},
                "parallel");
}

StateSpace append(const StateSpace& a, const StateSpace& b) {
  a.validate("append: a");
  b.validate("append: b");
  check_disjoint("append", "state", a.state_names, b.state_names);
  check_disjoint("append", "input", a.input_names, b.input_names);
  check_disjoint("append", "output", a.output_names, b.output_names);
  return finish({block_diag(a.A, b.A), block_diag(a.B, b.B), block_diag(a.C, b.C),
                 block_diag(a.D, b.D), concat(a.state_names, b.state_names),
                 concat(a.input_names, b.input_names), concat(a.output_names, b.output_names)},
                "append");
}

StateSpace feedback(const StateSpace& plant, const StateSpace& controller, double sign) {
  plant.validate("feedback: plant");
  controller.validate("feedback: controller");
  if (!std::isfinite(sign)) throw InputError(fmt::format("feedback: sign = {} is not finite", sign));
  if (controller.num_inputs() != plant.num_outputs() ||
      controller.num_outputs() != plant.num_inputs()) {
    throw InputError(fmt::format(
        "feedback: plant has {} inputs and {} outputs, so the controller needs {} inputs and {} "
        "outputs, but it has {} and {}",
        plant.num_inputs(), plant.num_outputs(), plant.num_outputs(), plant.num_inputs(),
        controller.num_inputs(), controller.num_outputs()));
  }
  check_disjoint("feedback", "state", plant.state_names, controller.state_names);
  const MatrixXd &A1 = plant.A, &B1 = plant.B, &C1 = plant.C, &D1 = plant.D;
  const MatrixXd &A2 = controller.A, &B2 = controller.B, &C2 = controller.C, &D2 = controller.D;
  const Eigen::Index n1 = A1.rows(), m1 = B1.cols(), p1 = C1.rows();
  // y = C1 x1 + D1 u, u = r + s (C2 x2 + D2 y)  =>  E y = C1 x1 + s D1 C2 x2 + D1 r.
  const MatrixXd E = MatrixXd::Identity(p1, p1) - sign * D1 * D2;
  const double rcond = reciprocal_condition(E);
  if (!(rcond > kSingularRcond)) {
    throw InputError(fmt::format(
        "feedback: I - sign*D_plant*D_controller is singular (sign = {}, reciprocal condition "
        "{:.3g}): the algebraic loop is not well posed",
        sign, rcond));
  }
  Eigen::PartialPivLU<MatrixXd> lu;
  if (p1 > 0) lu.compute(E);
  const MatrixXd Yx = solve(lu, hstack(C1, sign * D1 * C2));  // y = Yx x + Yr r
  const MatrixXd Yr = solve(lu, D1);
  MatrixXd Ux = sign * D2 * Yx;  // u = Ux x + Ur r
  Ux.rightCols(A2.rows()) += sign * C2;
  const MatrixXd Ur = MatrixXd::Identity(m1, m1) + sign * D2 * Yr;
  StateSpace out;
  out.A = block_diag(A1, A2);
  out.A.topRows(n1) += B1 * Ux;
  out.A.bottomRows(A2.rows()) += B2 * Yx;
  out.B = vstack(B1 * Ur, B2 * Yr);
  out.C = Yx;
  out.D = Yr;
  out.state_names = concat(plant.state_names, controller.state_names);
  out.input_names = plant.input_names;
  out.output_names = plant.output_names;
  return finish(std::move(out), "feedback");
}

// connect: the blocks are stacked into one block-diagonal system with
// inputs u_b and outputs y_b = C x + D u_b. Summation outputs s are treated as
// identity blocks, so the "signals" are q = [y_b; s] = Cq x + Dq z with
// z = [u_b; s] and Dq = diag(D, I). Every block input and every summation
// output is a linear combination of signals and external inputs w,
// z = M q + N w, so (I - M Dq) z = M Cq x + N w, solved once for the loop.
StateSpace connect(const std::vector<StateSpace>& blocks, const std::vector<Summation>& sums,
                   const Names& inputs, const Names& outputs) {
  struct Source {
    bool external;     // w(index) if true, q(index) otherwise
    Eigen::Index index;
    std::string what;  // for error messages
  };
  std::map<std::string, Source, std::less<>> signals;
  auto add_signal = [&](const std::string& name, Source source) {
    if (name.empty()) throw InputError(fmt::format("connect: {} has an empty name", source.what));
    const auto [it, inserted] = signals.emplace(name, source);
    if (!inserted) {
      throw InputError(fmt::format("connect: signal '{}' is driven twice: by {} and by {}", name,
                                   it->second.what, source.what));
    }
  };
  Eigen::Index n = 0, mb = 0, ny = 0;
  std::map<std::string, std::size_t, std::less<>> state_owner;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const StateSpace& b = blocks[k];
    b.validate(fmt::format("connect: blocks[{}]", k));
    for (const auto& s : b.state_names) {
      const auto [it, inserted] = state_owner.emplace(s, k);
      if (!inserted) {
        throw InputError(fmt::format(
            "connect: state '{}' appears in blocks[{}] and blocks[{}] (rename with "
            "with_state_prefix)",
            s, it->second, k));
      }
    }
    for (Eigen::Index j = 0; j < b.num_outputs(); ++j) {
      add_signal(b.output_names[j], {false, ny + j, fmt::format("blocks[{}] output", k)});
    }
    n += b.num_states();
    mb += b.num_inputs();
    ny += b.num_outputs();
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    add_signal(inputs[i], {true, static_cast<Eigen::Index>(i), "an external input"});
  }
  const Eigen::Index ns = static_cast<Eigen::Index>(sums.size());
  for (Eigen::Index i = 0; i < ns; ++i) {
    add_signal(sums[i].output, {false, ny + i, fmt::format("summation '{}'", sums[i].output)});
  }
  auto lookup = [&](std::string_view name, std::string_view who) -> const Source& {
    const auto it = signals.find(name);
    if (it == signals.end()) {
      Names known;
      for (const auto& entry : signals) known.push_back(entry.first);
      throw InputError(fmt::format("connect: {} '{}' is driven by no signal (known signals: {})",
                                   who, name, join(known)));
    }
    return it->second;
  };

  const Eigen::Index nq = ny + ns, nz = mb + ns, nw = static_cast<Eigen::Index>(inputs.size());
  MatrixXd A = MatrixXd::Zero(n, n), B = MatrixXd::Zero(n, mb);
  MatrixXd Cq = MatrixXd::Zero(nq, n), Dq = MatrixXd::Zero(nq, nz);
  MatrixXd M = MatrixXd::Zero(nz, nq), N = MatrixXd::Zero(nz, nw);
  Names z_names, state_names;  // z_names: what drives each row of z (error messages)
  auto add_term = [&](Eigen::Index row, std::string_view name, double gain, std::string_view who) {
    const Source& source = lookup(name, who);
    (source.external ? N : M)(row, source.index) += gain;
  };
  Eigen::Index xo = 0, uo = 0, yo = 0;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const StateSpace& b = blocks[k];
    const Eigen::Index nk = b.num_states(), mk = b.num_inputs(), pk = b.num_outputs();
    A.block(xo, xo, nk, nk) = b.A;
    B.block(xo, uo, nk, mk) = b.B;
    Cq.block(yo, xo, pk, nk) = b.C;
    Dq.block(yo, uo, pk, mk) = b.D;
    for (Eigen::Index j = 0; j < mk; ++j) {
      const std::string who = fmt::format("blocks[{}] input", k);
      add_term(uo + j, b.input_names[j], 1.0, who);
      z_names.push_back(fmt::format("{} '{}'", who, b.input_names[j]));
    }
    state_names.insert(state_names.end(), b.state_names.begin(), b.state_names.end());
    xo += nk;
    uo += mk;
    yo += pk;
  }
  for (Eigen::Index i = 0; i < ns; ++i) {
    const Summation& sum = sums[i];
    if (sum.terms.empty()) {
      throw InputError(fmt::format("connect: summation '{}' has no terms", sum.output));
    }
    for (const auto& [name, gain] : sum.terms) {
      if (!std::isfinite(gain)) {
        throw InputError(fmt::format("connect: summation '{}' gain of '{}' = {} is not finite",
                                     sum.output, name, gain));
      }
      add_term(mb + i, name, gain, fmt::format("summation '{}' term", sum.output));
    }
    Dq(ny + i, mb + i) = 1.0;
    z_names.push_back(fmt::format("summation '{}'", sum.output));
  }

  const MatrixXd loop = MatrixXd::Identity(nz, nz) - M * Dq;
  if (nz > 0) {
    const Eigen::JacobiSVD<MatrixXd> svd(loop, Eigen::ComputeFullV);
    const auto& s = svd.singularValues();
    const double rcond = s(0) > 0.0 ? s(nz - 1) / s(0) : 0.0;
    if (!(rcond > kSingularRcond)) {
      const auto v = svd.matrixV().col(nz - 1);
      Names involved;
      for (Eigen::Index i = 0; i < nz; ++i) {
        if (std::abs(v(i)) > 1e-8 * v.cwiseAbs().maxCoeff()) involved.push_back(z_names[i]);
      }
      throw InputError(fmt::format(
          "connect: the algebraic loop through {} is not well posed (I - M D is singular, "
          "reciprocal condition {:.3g})",
          join(involved), rcond));
    }
  }
  Eigen::PartialPivLU<MatrixXd> lu;
  if (nz > 0) lu.compute(loop);
  const MatrixXd Zx = solve(lu, M * Cq), Zw = solve(lu, N);  // z = Zx x + Zw w
  const MatrixXd Qx = Cq + Dq * Zx, Qw = Dq * Zw;  // q = Qx x + Qw w

  StateSpace out;
  out.A = A + B * Zx.topRows(mb);
  out.B = B * Zw.topRows(mb);
  out.C = MatrixXd::Zero(static_cast<Eigen::Index>(outputs.size()), n);
  out.D = MatrixXd::Zero(static_cast<Eigen::Index>(outputs.size()), nw);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const Source& source = lookup(outputs[i], "output");
    const auto r = static_cast<Eigen::Index>(i);
    if (source.external) {
      out.D(r, source.index) = 1.0;
    } else {
      out.C.row(r) = Qx.row(source.index);
      out.D.row(r) = Qw.row(source.index);
    }
  }
  out.state_names = std::move(state_names);
  out.input_names = inputs;
  out.output_names = outputs;
  return finish(std::move(out), "connect");
}

StateSpace select(const StateSpace& sys, const Names& inputs, const Names& outputs) {
  sys.validate("select");
  StateSpace out;
  out.A = sys.A;
  out.B.resize(sys.A.rows(), static_cast<Eigen::Index>(inputs.size()));
  out.C.resize(static_cast<Eigen::Index>(outputs.size()), sys.A.rows());
  out.D.resize(out.C.rows(), out.B.cols());
  std::vector<int> cols;
  for (const auto& name : inputs) cols.push_back(find_name("select", "input", sys.input_names, name));
  for (Eigen::Index j = 0; j < out.B.cols(); ++j) out.B.col(j) = sys.B.col(cols[j]);
  for (Eigen::Index i = 0; i < out.C.rows(); ++i) {
    const int row = find_name("select", "output", sys.output_names, outputs[i]);
    out.C.row(i) = sys.C.row(row);
    for (Eigen::Index j = 0; j < out.D.cols(); ++j) out.D(i, j) = sys.D(row, cols[j]);
  }
  out.state_names = sys.state_names;
  out.input_names = inputs;
  out.output_names = outputs;
  return finish(std::move(out), "select");
}

StateSpace with_state_prefix(StateSpace sys, std::string_view prefix) {
  for (auto& name : sys.state_names) name = fmt::format("{}{}", prefix, name);
  return finish(std::move(sys), "with_state_prefix");
}

}  // namespace aerolpv::lti
