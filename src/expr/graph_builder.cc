// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/expr/graph_builder.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv::expr {
namespace {

/// Allowed argument counts: {min, max}; max 0 means unbounded.
std::pair<std::uint32_t, std::uint32_t> arity(Op op) {
  switch (op) {
    case Op::kSum:
    case Op::kDifference:
    case Op::kProduct:
    case Op::kMin:
    case Op::kMax:
    case Op::kAverage:
    case Op::kAnd:
    case Op::kOr:
      return {1, 0};
    case Op::kQuotient:
    case Op::kPow:
    case Op::kAtan2:
    case Op::kLess:
    case Op::kLessEqual:
    case Op::kGreater:
    case Op::kGreaterEqual:
    case Op::kEqual:
    case Op::kNotEqual:
    case Op::kTable2:
      return {2, 2};
    case Op::kIfThen:
    case Op::kTable3:
      return {3, 3};
    case Op::kConstant:
    case Op::kVariable:
      return {0, 0};
    default:
      return {1, 1};
  }
}

std::vector<int> merged(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

int GraphBuilder::add(Node n, const std::vector<int>& args) {
  n.first_arg = static_cast<std::uint32_t>(args_.size());
  n.num_args = static_cast<std::uint32_t>(args.size());
  std::vector<int> deps;
  for (int a : args) {
    if (a < 0 || a >= num_nodes()) {
      throw InputError(fmt::format("expression graph: argument {} of a {} is not an earlier node (0..{})", a,
                                   op_name(n.op), num_nodes() - 1));
    }
    args_.push_back(static_cast<std::uint32_t>(a));
    deps = merged(deps, deps_[static_cast<size_t>(a)]);
  }
  if (n.op == Op::kVariable) deps = {n.index};
  nodes_.push_back(n);
  deps_.push_back(std::move(deps));
  return num_nodes() - 1;
}

std::vector<int> GraphBuilder::args_of(int node) const {
  const Node& n = nodes_.at(static_cast<size_t>(node));
  std::vector<int> out;
  for (std::uint32_t k = 0; k < n.num_args; ++k) out.push_back(static_cast<int>(args_[n.first_arg + k]));
  return out;
}

int GraphBuilder::variable(std::string_view name) {
  for (size_t i = 0; i < variable_names_.size(); ++i) {
    if (variable_names_[i] == name) return variable_nodes_[i];
  }
  Node n;
  n.op = Op::kVariable;
  n.index = static_cast<int>(variable_names_.size());
  variable_names_.emplace_back(name);
  const int id = add(n, {});
  variable_nodes_.push_back(id);
  return id;
}

int GraphBuilder::constant(double value) {
  Node n;
  n.op = Op::kConstant;
  n.value = value;
  return add(n, {});
}

int GraphBuilder::op(Op op, std::vector<int> args) {
  const auto [lo, hi] = arity(op);
  if (op == Op::kConstant || op == Op::kVariable || op == Op::kTable1 || op == Op::kTable2 ||
      op == Op::kTable3) {
    throw InputError(fmt::format("expression graph: a {} is added with its own function, not op()", op_name(op)));
  }
  const auto count = static_cast<std::uint32_t>(args.size());
  if (count < lo || (hi != 0 && count > hi)) {
    throw InputError(fmt::format("expression graph: {} takes {} argument(s), got {}", op_name(op),
                                 hi == 0 ? fmt::format("{} or more", lo)
                                         : (lo == hi ? fmt::format("{}", lo) : fmt::format("{} to {}", lo, hi)),
                                 count));
  }
  Node n;
  n.op = op;
  return add(n, args);
}

int GraphBuilder::table1(Table1D table, int x) {
  Node n;
  n.op = Op::kTable1;
  n.index = static_cast<int>(tables1d_.size());
  tables1d_.push_back(std::move(table));
  return add(n, {x});
}

int GraphBuilder::table2(Table2D table, int row, int column) {
  Node n;
  n.op = Op::kTable2;
  n.index = static_cast<int>(tables2d_.size());
  tables2d_.push_back(std::move(table));
  return add(n, {row, column});
}

int GraphBuilder::table3(Table3D table, int row, int column, int layer) {
  Node n;
  n.op = Op::kTable3;
  n.index = static_cast<int>(tables3d_.size());
  tables3d_.push_back(std::move(table));
  return add(n, {row, column, layer});
}

bool GraphBuilder::depends_on(int node, int variable_node) const {
  const Node& v = nodes_.at(static_cast<size_t>(variable_node));
  if (v.op != Op::kVariable) return false;
  const std::vector<int>& d = deps_.at(static_cast<size_t>(node));
  return std::binary_search(d.begin(), d.end(), v.index);
}

int GraphBuilder::sum_of(const std::vector<int>& terms) {
  if (terms.empty()) return -1;
  if (terms.size() == 1) return terms.front();
  return op(Op::kSum, terms);
}

int GraphBuilder::at_zero(int node, int variable_node) {
  std::map<int, int> memo;  // node -> its value at zero; -1 = exactly zero
  auto zero_or = [this](int id) { return id < 0 ? constant(0.0) : id; };
  auto rec = [&](auto&& self, int id) -> int {
    if (!depends_on(id, variable_node)) return id;
    if (id == variable_node) return -1;
    if (const auto it = memo.find(id); it != memo.end()) return it->second;
    const Node n = nodes_[static_cast<size_t>(id)];
    const std::vector<int> args = args_of(id);
    std::vector<int> sub;
    for (int a : args) sub.push_back(self(self, a));
    int out = -1;
    switch (n.op) {
      case Op::kProduct:
        out = std::any_of(sub.begin(), sub.end(), [](int s) { return s < 0; }) ? -1 : op(Op::kProduct, sub);
        break;
      case Op::kSum: {
        std::vector<int> kept;
        for (int s : sub) {
          if (s >= 0) kept.push_back(s);
        }
        out = sum_of(kept);
        break;
      }
      case Op::kQuotient:
        out = sub[0] < 0 ? -1 : op(Op::kQuotient, {sub[0], zero_or(sub[1])});
        break;
      case Op::kNegate:
        out = sub[0] < 0 ? -1 : op(Op::kNegate, {sub[0]});
        break;
      default: {
        std::vector<int> full;
        for (int s : sub) full.push_back(zero_or(s));
        Node copy = n;
        out = add(copy, full);
        break;
      }
    }
    memo[id] = out;
    return out;
  };
  return zero_or(rec(rec, node));
}

AffineCoefficient GraphBuilder::derivative(int node, int variable_node) {
  AffineCoefficient result;
  std::map<int, int> memo;  // node -> coefficient node; -1 = zero
  auto fail = [&](int id) {
    if (result.affine) {
      result.affine = false;
      result.blocking_node = id;
      result.blocking_op = nodes_[static_cast<size_t>(id)].op;
    }
    return -1;
  };
  auto rec = [&](auto&& self, int id) -> int {
    if (!result.affine || !depends_on(id, variable_node)) return -1;
    if (id == variable_node) return constant(1.0);
    if (const auto it = memo.find(id); it != memo.end()) return it->second;
    const Node n = nodes_[static_cast<size_t>(id)];
    const std::vector<int> args = args_of(id);
    int out = -1;
    switch (n.op) {
      case Op::kSum: {
        std::vector<int> terms;
        for (int a : args) {
          const int d = self(self, a);
          if (d >= 0) terms.push_back(d);
        }
        out = sum_of(terms);
        break;
      }
      case Op::kDifference: {
        const int first = self(self, args[0]);
        std::vector<int> rest;
        for (size_t k = 1; k < args.size(); ++k) {
          const int d = self(self, args[k]);
          if (d >= 0) rest.push_back(d);
        }
        const int rest_sum = sum_of(rest);
        if (rest_sum < 0) {
          out = first;
        } else {
          out = first < 0 ? op(Op::kNegate, {rest_sum}) : op(Op::kDifference, {first, rest_sum});
        }
        break;
      }
      case Op::kNegate: {
        const int d = self(self, args[0]);
        out = d < 0 ? -1 : op(Op::kNegate, {d});
        break;
      }
      case Op::kProduct: {
        int dependent = -1;
        for (size_t k = 0; k < args.size(); ++k) {
          if (!depends_on(args[k], variable_node)) continue;
          if (dependent >= 0) return fail(id);  // two dependent factors: not affine
          dependent = static_cast<int>(k);
        }
        const int d = self(self, args[static_cast<size_t>(dependent)]);
        if (d < 0) break;
        std::vector<int> factors;
        for (size_t k = 0; k < args.size(); ++k) factors.push_back(static_cast<int>(k) == dependent ? d : args[k]);
        out = factors.size() == 1 ? factors[0] : op(Op::kProduct, factors);
        break;
      }
      case Op::kQuotient: {
        if (depends_on(args[1], variable_node)) return fail(id);
        const int d = self(self, args[0]);
        out = d < 0 ? -1 : op(Op::kQuotient, {d, args[1]});
        break;
      }
      case Op::kIfThen: {
        if (depends_on(args[0], variable_node)) return fail(id);
        const int d1 = self(self, args[1]);
        const int d2 = self(self, args[2]);
        if (d1 < 0 && d2 < 0) break;
        out = op(Op::kIfThen, {args[0], d1 < 0 ? constant(0.0) : d1, d2 < 0 ? constant(0.0) : d2});
        break;
      }
      default:
        return fail(id);
    }
    memo[id] = out;
    return out;
  };
  result.node = rec(rec, node);
  if (!result.affine) result.node = -1;
  return result;
}

Graph GraphBuilder::build(std::vector<std::pair<std::string, int>> outputs) && {
  for (const auto& [name, id] : outputs) {
    if (id < 0 || id >= num_nodes()) {
      throw InputError(fmt::format("expression graph: output '{}' is node {}, not one of 0..{}", name, id,
                                   num_nodes() - 1));
    }
  }
  Graph g;
  g.nodes_ = std::move(nodes_);
  g.args_ = std::move(args_);
  g.tables1d_ = std::move(tables1d_);
  g.tables2d_ = std::move(tables2d_);
  g.tables3d_ = std::move(tables3d_);
  const size_t n = g.nodes_.size();

  // Fold every node whose arguments are all constants, with the evaluation
  // code itself (so a folded value is the value evaluation would give).
  std::vector<double> folded(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    Node& node = g.nodes_[i];
    if (node.op == Op::kConstant) {
      folded[i] = node.value;
      continue;
    }
    if (node.op == Op::kVariable) continue;
    bool all_constant = true;
    for (std::uint32_t k = 0; k < node.num_args; ++k) {
      all_constant = all_constant && g.nodes_[g.args_[node.first_arg + k]].op == Op::kConstant;
    }
    if (!all_constant) continue;
    g.eval_node<double>(static_cast<int>(i), std::span<const double>(), folded, EvalOptions{});
    const double v = folded[i];
    node = Node{};
    node.op = Op::kConstant;
    node.value = v;
    folded[i] = v;
  }

  // Keep what the outputs need (and every variable, so indices stay the
  // caller's), renumbered in the same order.
  std::vector<bool> keep(n, false);
  for (const auto& [name, id] : outputs) keep[static_cast<size_t>(id)] = true;
  for (size_t i = n; i-- > 0;) {
    if (g.nodes_[i].op == Op::kVariable) keep[i] = true;
    if (!keep[i]) continue;
    const Node& node = g.nodes_[i];
    for (std::uint32_t k = 0; k < node.num_args; ++k) keep[g.args_[node.first_arg + k]] = true;
  }
  std::vector<int> renumber(n, -1);
  std::vector<Node> nodes;
  std::vector<std::uint32_t> args;
  std::vector<std::vector<int>> deps;
  for (size_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    Node node = g.nodes_[i];
    const std::uint32_t first = static_cast<std::uint32_t>(args.size());
    for (std::uint32_t k = 0; k < node.num_args; ++k) {
      args.push_back(static_cast<std::uint32_t>(renumber[g.args_[node.first_arg + k]]));
    }
    node.first_arg = first;
    renumber[i] = static_cast<int>(nodes.size());
    nodes.push_back(node);
    deps.push_back(node.op == Op::kConstant ? std::vector<int>{} : deps_[i]);
  }
  g.nodes_ = std::move(nodes);
  g.args_ = std::move(args);
  g.variable_names_ = std::move(variable_names_);
  for (auto& [name, id] : outputs) id = renumber[static_cast<size_t>(id)];
  g.outputs_ = std::move(outputs);
  const size_t nv = g.variable_names_.size();
  g.depends_.assign(g.nodes_.size() * nv, false);
  for (size_t i = 0; i < g.nodes_.size(); ++i) {
    for (int v : deps[i]) g.depends_[i * nv + static_cast<size_t>(v)] = true;
  }
  return g;
}

}  // namespace aerolpv::expr
