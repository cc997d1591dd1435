// SPDX-License-Identifier: Apache-2.0
/// @file
/// An expression graph: named variables, constants, arithmetic, elementary
/// functions, comparisons and 1-, 2- and 3-D tables, evaluated on any scalar
/// type (double for values, Eigen AutoDiffScalar for exact Jacobians) by the
/// same code. It knows no aircraft: an aircraft file's functions are compiled
/// into one (aircraft/jsbsim), and the model evaluates it.
///
/// The graph is immutable once built (GraphBuilder, graph_builder.h); its
/// nodes are stored children first, so one pass in index order evaluates
/// them. Evaluation writes into a caller-owned workspace (one value per node),
/// so one Graph serves every thread.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "aerolpv/core/scalar.h"
#include "aerolpv/tables/table.h"
#include "aerolpv/tables/table3d.h"

namespace aerolpv::expr {

/// What a node computes. n-ary operations take two or more arguments.
enum class Op : std::uint8_t {
  kConstant,      ///< its value
  kVariable,      ///< the caller's variable `index`
  kSum,           ///< a0 + a1 + ... (n-ary)
  kDifference,    ///< a0 - a1 - ... (n-ary)
  kProduct,       ///< a0 a1 ... (n-ary)
  kQuotient,      ///< a0 / a1
  kNegate,        ///< -a0
  kPow,           ///< a0 ^ a1
  kAbs,
  kSqrt,
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kAtan2,         ///< atan2(a0, a1)
  kExp,
  kLog,           ///< natural logarithm
  kMin,           ///< n-ary, by value (the derivative of the argument chosen)
  kMax,           ///< n-ary, by value
  kAverage,       ///< (a0 + ... ) / n
  kLess,          ///< 1 if a0 < a1 else 0 (derivative zero); likewise below
  kLessEqual,
  kGreater,
  kGreaterEqual,
  kEqual,
  kNotEqual,
  kAnd,           ///< 1 if every argument is nonzero
  kOr,            ///< 1 if any argument is nonzero
  kNot,           ///< 1 if a0 is zero
  kIfThen,        ///< a1 if a0 is nonzero else a2
  kSign,          ///< -1, 0 or 1 (derivative zero)
  kFloor,         ///< derivative zero
  kCeil,
  kTable1,        ///< tables1d[index](a0)
  kTable2,        ///< tables2d[index](a0 = row, a1 = column)
  kTable3,        ///< tables3d[index](a0 = row, a1 = column, a2 = layer)
};

/// The operation's name as it is printed in messages.
std::string_view op_name(Op op);

/// One node: an operation, its arguments (indices of earlier nodes) and, for
/// constants, variables and tables, its value or index.
struct Node {
  Op op = Op::kConstant;
  std::uint32_t first_arg = 0;  ///< into Graph::args()
  std::uint32_t num_args = 0;
  double value = 0.0;           ///< kConstant
  int index = -1;               ///< kVariable: variable index; kTable*: table index
};

/// Where evaluation reads variables and reports table lookups.
struct EvalOptions {
  LookupCounter* counter = nullptr;            ///< clamped lookups and breakpoint hits
  Interpolation interpolation = Interpolation::kLinear;
};

/// A schedule (Graph::schedule) prepared for evaluation: its constant nodes,
/// written without the per-node dispatch, and the other nodes in order.
/// Evaluating it gives every node the value the plain schedule gives.
struct Schedule {
  std::vector<int> constants;          ///< constant nodes of the schedule
  std::vector<double> constant_values; ///< their values
  std::vector<int> nodes;              ///< the other nodes, increasing
};

/// The immutable expression graph. Build one with GraphBuilder.
class Graph {
 public:
  Graph() = default;

  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_variables() const { return static_cast<int>(variable_names_.size()); }
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<std::uint32_t>& args() const { return args_; }
  const std::vector<std::string>& variable_names() const { return variable_names_; }
  /// The variable's index, or -1.
  int find_variable(std::string_view name) const;
  /// The node that is output `name`, or -1.
  int find_output(std::string_view name) const;
  const std::vector<std::pair<std::string, int>>& outputs() const { return outputs_; }
  /// Whether node `node` depends on variable `variable` (through any path).
  bool depends_on(int node, int variable) const;

  /// Evaluates every node in index order: `values[i]` is node i. `variables`
  /// holds one value per variable (variable_names order).
  template <class T>
  void evaluate(std::span<const T> variables, std::span<T> values, const EvalOptions& options = {}) const {
    for (int i = 0; i < num_nodes(); ++i) eval_node<T>(i, variables, values, options);
  }

  /// Evaluates only the nodes listed in `schedule` (increasing indices; the
  /// nodes they read must be evaluated already). See GraphBuilder::schedule.
  template <class T>
  void evaluate(std::span<const T> variables, std::span<T> values, std::span<const int> schedule,
                const EvalOptions& options = {}) const {
    for (int i : schedule) eval_node<T>(i, variables, values, options);
  }

  /// Evaluates a prepared schedule (prepare()): its constants, then its
  /// other nodes in order.
  template <class T>
  void evaluate(std::span<const T> variables, std::span<T> values, const Schedule& schedule,
                const EvalOptions& options = {}) const {
    for (size_t k = 0; k < schedule.constants.size(); ++k) {
      values[static_cast<size_t>(schedule.constants[k])] = make_constant<T>(schedule.constant_values[k]);
    }
    evaluate<T>(variables, values, std::span<const int>(schedule.nodes), options);
  }

  /// The nodes `roots` need (themselves included), in increasing index order,
  /// leaving out those `skip` marks as already evaluated (may be empty).
  std::vector<int> schedule(std::span<const int> roots, const std::vector<bool>& skip = {}) const;
  /// `schedule` split into its constants and the rest (Schedule).
  Schedule prepare(std::span<const int> schedule) const;

 private:
  friend class GraphBuilder;

  /// Evaluates node i into v[i] (in place: no returned temporary to copy).
  template <class T>
  [[gnu::always_inline]] inline void eval_node(int i, std::span<const T> vars, std::span<T> v,
                                               const EvalOptions& o) const;

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> args_;
  std::vector<std::string> variable_names_;
  std::vector<std::pair<std::string, int>> outputs_;
  std::vector<Table1D> tables1d_;
  std::vector<Table2D> tables2d_;
  std::vector<Table3D> tables3d_;
  /// depends_[node * num_variables + variable]
  std::vector<bool> depends_;
};

namespace detail {

/// The constant `c` with the derivative vector shape of `x` (zero
/// derivatives): comparisons, sign, floor and ceil are piecewise constant.
template <class T>
T constant_like(const T& x, double c) {
  if constexpr (std::is_same_v<T, double>) {
    (void)x;
    return c;
  } else {
    return T(x * 0.0 + c);
  }
}

}  // namespace detail

template <class T>
inline void Graph::eval_node(int i, std::span<const T> vars, std::span<T> v, const EvalOptions& o) const {
  using std::abs;
  using std::acos;
  using std::asin;
  using std::atan;
  using std::atan2;
  using std::cos;
  using std::exp;
  using std::log;
  using std::pow;
  using std::sin;
  using std::sqrt;
  using std::tan;
  const Node& n = nodes_[static_cast<size_t>(i)];
  auto a = [&](std::uint32_t k) -> const T& { return v[args_[n.first_arg + k]]; };
  T& out = v[static_cast<size_t>(i)];
  auto val = [&](std::uint32_t k) { return value_of(a(k)); };
  auto flag = [&](bool b) { return detail::constant_like(a(0), b ? 1.0 : 0.0); };
  switch (n.op) {
    case Op::kConstant:
      out = make_constant<T>(n.value);
      return;
    case Op::kVariable:
      out = vars[static_cast<size_t>(n.index)];
      return;
    case Op::kSum: {
      T r = a(0);
      for (std::uint32_t k = 1; k < n.num_args; ++k) r = T(r + a(k));
      out = r;
      return;
    }
    case Op::kDifference: {
      T r = a(0);
      for (std::uint32_t k = 1; k < n.num_args; ++k) r = T(r - a(k));
      out = r;
      return;
    }
    case Op::kProduct: {
      T r = a(0);
      for (std::uint32_t k = 1; k < n.num_args; ++k) r = T(r * a(k));
      out = r;
      return;
    }
    case Op::kQuotient:
      out = T(a(0) / a(1));
      return;
    case Op::kNegate:
      out = T(-a(0));
      return;
    case Op::kPow:
      if (nodes_[args_[n.first_arg + 1]].op == Op::kConstant) {
        out = T(pow(a(0), val(1)));
        return;
      }
      out = T(exp(a(1) * log(a(0))));
      return;
    case Op::kAbs:
      out = val(0) < 0.0 ? T(-a(0)) : a(0);
      return;
    case Op::kSqrt:
      out = T(sqrt(a(0)));
      return;
    case Op::kSin:
      out = T(sin(a(0)));
      return;
    case Op::kCos:
      out = T(cos(a(0)));
      return;
    case Op::kTan:
      out = T(tan(a(0)));
      return;
    case Op::kAsin:
      out = T(asin(a(0)));
      return;
    case Op::kAcos:
      out = T(acos(a(0)));
      return;
    case Op::kAtan:
      out = T(atan(a(0)));
      return;
    case Op::kAtan2:
      out = T(atan2(a(0), a(1)));
      return;
    case Op::kExp:
      out = T(exp(a(0)));
      return;
    case Op::kLog:
      out = T(log(a(0)));
      return;
    case Op::kMin:
    case Op::kMax: {
      std::uint32_t best = 0;
      for (std::uint32_t k = 1; k < n.num_args; ++k) {
        const bool better = n.op == Op::kMin ? val(k) < val(best) : val(k) > val(best);
        if (better) best = k;
      }
      out = a(best);
      return;
    }
    case Op::kAverage: {
      T r = a(0);
      for (std::uint32_t k = 1; k < n.num_args; ++k) r = T(r + a(k));
      out = T(r / static_cast<double>(n.num_args));
      return;
    }
    case Op::kLess:
      out = flag(val(0) < val(1));
      return;
    case Op::kLessEqual:
      out = flag(val(0) <= val(1));
      return;
    case Op::kGreater:
      out = flag(val(0) > val(1));
      return;
    case Op::kGreaterEqual:
      out = flag(val(0) >= val(1));
      return;
    case Op::kEqual:
      out = flag(val(0) == val(1));
      return;
    case Op::kNotEqual:
      out = flag(val(0) != val(1));
      return;
    case Op::kAnd: {
      bool all = true;
      for (std::uint32_t k = 0; k < n.num_args; ++k) all = all && val(k) != 0.0;
      out = flag(all);
      return;
    }
    case Op::kOr: {
      bool any = false;
      for (std::uint32_t k = 0; k < n.num_args; ++k) any = any || val(k) != 0.0;
      out = flag(any);
      return;
    }
    case Op::kNot:
      out = flag(val(0) == 0.0);
      return;
    case Op::kIfThen:
      out = val(0) != 0.0 ? a(1) : a(2);
      return;
    case Op::kSign:
      out = detail::constant_like(a(0), static_cast<double>((val(0) > 0.0) - (val(0) < 0.0)));
      return;
    case Op::kFloor:
      out = detail::constant_like(a(0), std::floor(val(0)));
      return;
    case Op::kCeil:
      out = detail::constant_like(a(0), std::ceil(val(0)));
      return;
    case Op::kTable1:
      out = tables1d_[static_cast<size_t>(n.index)](a(0), o.counter, o.interpolation);
      return;
    case Op::kTable2:
      out = tables2d_[static_cast<size_t>(n.index)](a(0), a(1), o.counter, o.interpolation);
      return;
    case Op::kTable3:
      out = tables3d_[static_cast<size_t>(n.index)](a(0), a(1), a(2), o.counter, o.interpolation);
      return;
  }
  out = make_constant<T>(std::nan(""));  // unreachable: every Op is handled above
}

}  // namespace aerolpv::expr
