// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/expr/graph.h"

#include <algorithm>

namespace aerolpv::expr {

std::string_view op_name(Op op) {
  switch (op) {
    case Op::kConstant: return "value";
    case Op::kVariable: return "property";
    case Op::kSum: return "sum";
    case Op::kDifference: return "difference";
    case Op::kProduct: return "product";
    case Op::kQuotient: return "quotient";
    case Op::kNegate: return "negation";
    case Op::kPow: return "pow";
    case Op::kAbs: return "abs";
    case Op::kSqrt: return "sqrt";
    case Op::kSin: return "sin";
    case Op::kCos: return "cos";
    case Op::kTan: return "tan";
    case Op::kAsin: return "asin";
    case Op::kAcos: return "acos";
    case Op::kAtan: return "atan";
    case Op::kAtan2: return "atan2";
    case Op::kExp: return "exp";
    case Op::kLog: return "ln";
    case Op::kMin: return "min";
    case Op::kMax: return "max";
    case Op::kAverage: return "avg";
    case Op::kLess: return "lt";
    case Op::kLessEqual: return "le";
    case Op::kGreater: return "gt";
    case Op::kGreaterEqual: return "ge";
    case Op::kEqual: return "eq";
    case Op::kNotEqual: return "nq";
    case Op::kAnd: return "and";
    case Op::kOr: return "or";
    case Op::kNot: return "not";
    case Op::kIfThen: return "ifthen";
    case Op::kSign: return "sign";
    case Op::kFloor: return "floor";
    case Op::kCeil: return "ceil";
    case Op::kTable1: return "table (1-D)";
    case Op::kTable2: return "table (2-D)";
    case Op::kTable3: return "table (3-D)";
  }
  return "?";
}

int Graph::find_variable(std::string_view name) const {
  const auto it = std::find(variable_names_.begin(), variable_names_.end(), name);
  return it == variable_names_.end() ? -1 : static_cast<int>(it - variable_names_.begin());
}

int Graph::find_output(std::string_view name) const {
  for (const auto& [n, node] : outputs_) {
    if (n == name) return node;
  }
  return -1;
}

bool Graph::depends_on(int node, int variable) const {
  if (node < 0 || node >= num_nodes() || variable < 0 || variable >= num_variables()) return false;
  return depends_[static_cast<size_t>(node) * static_cast<size_t>(num_variables()) + static_cast<size_t>(variable)];
}

std::vector<int> Graph::schedule(std::span<const int> roots, const std::vector<bool>& skip) const {
  std::vector<bool> need(nodes_.size(), false);
  for (int r : roots) {
    if (r >= 0 && r < num_nodes()) need[static_cast<size_t>(r)] = true;
  }
  // Children have smaller indices: one backward pass marks every dependency.
  for (int i = num_nodes() - 1; i >= 0; --i) {
    if (!need[static_cast<size_t>(i)]) continue;
    if (!skip.empty() && skip[static_cast<size_t>(i)]) continue;
    const Node& n = nodes_[static_cast<size_t>(i)];
    for (std::uint32_t k = 0; k < n.num_args; ++k) need[args_[n.first_arg + k]] = true;
  }
  std::vector<int> out;
  for (int i = 0; i < num_nodes(); ++i) {
    if (need[static_cast<size_t>(i)] && (skip.empty() || !skip[static_cast<size_t>(i)])) out.push_back(i);
  }
  return out;
}

Schedule Graph::prepare(std::span<const int> schedule) const {
  Schedule s;
  for (int i : schedule) {
    const Node& n = nodes_[static_cast<size_t>(i)];
    if (n.op == Op::kConstant) {
      s.constants.push_back(i);
      s.constant_values.push_back(n.value);
    } else {
      s.nodes.push_back(i);
    }
  }
  return s;
}

}  // namespace aerolpv::expr
