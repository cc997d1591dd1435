// SPDX-License-Identifier: Apache-2.0
/// @file
/// Building an expression graph (graph.h): nodes are added children first and
/// shared by index; `build` folds the constant sub-expressions (evaluated with
/// the same code as at run time, so folding changes no bit), drops what no
/// output needs, and freezes the graph.
///
/// Two transformations serve models whose algebraic loops are affine in a
/// variable (a lift that depends on the angle-of-attack rate, which depends on
/// the lift): `at_zero` substitutes 0 for the variable, and `derivative` gives
/// the exact coefficient of an affine dependence, or says which operation makes
/// it non-affine.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "aerolpv/expr/graph.h"

namespace aerolpv::expr {

/// The coefficient of an affine dependence, or what stood in the way.
struct AffineCoefficient {
  int node = -1;             ///< the coefficient's node; -1 when it is zero (no dependence)
  bool affine = true;        ///< false: `blocking_node` depends on the variable non-affinely
  int blocking_node = -1;
  Op blocking_op = Op::kConstant;
};

class GraphBuilder {
 public:
  /// The node of variable `name` (created on first use; one node per name).
  int variable(std::string_view name);
  int constant(double value);
  /// An operation on earlier nodes. @throws InputError on a wrong number of
  /// arguments or an index that is not an earlier node.
  int op(Op op, std::vector<int> args);
  int table1(Table1D table, int x);
  int table2(Table2D table, int row, int column);
  int table3(Table3D table, int row, int column, int layer);

  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  Op op_of(int node) const { return nodes_.at(static_cast<size_t>(node)).op; }
  /// Whether `node` depends on the variable node `variable_node`.
  bool depends_on(int node, int variable_node) const;

  /// `node` with the variable node `variable_node` replaced by 0, simplified
  /// for an affine dependence (a product with that factor is 0, a sum drops
  /// the term): the value where the variable is zero.
  int at_zero(int node, int variable_node);

  /// d node / d variable when `node` is affine in the variable (sums,
  /// differences, negation, products with one dependent factor, quotients
  /// with an independent denominator, if-then with an independent condition).
  AffineCoefficient derivative(int node, int variable_node);

  /// Freezes the graph with the named outputs. @throws InputError for an
  /// output index that is not a node.
  Graph build(std::vector<std::pair<std::string, int>> outputs) &&;

 private:
  int add(Node n, const std::vector<int>& args);
  std::vector<int> args_of(int node) const;
  int sum_of(const std::vector<int>& terms);

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> args_;
  std::vector<std::string> variable_names_;
  std::vector<int> variable_nodes_;
  std::vector<Table1D> tables1d_;
  std::vector<Table2D> tables2d_;
  std::vector<Table3D> tables3d_;
  /// For each node, the variables it depends on (sorted variable indices).
  std::vector<std::vector<int>> deps_;
};

}  // namespace aerolpv::expr
