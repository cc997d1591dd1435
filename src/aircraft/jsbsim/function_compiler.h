// SPDX-License-Identifier: Apache-2.0
// Internal to the JSBSim importer: compiles JSBSim's function grammar
// (<product>, <table>, <property>, ...) into expression-graph nodes.
#pragma once

#include <functional>
#include <map>
#include <string>

#include "aerolpv/expr/graph_builder.h"
#include "xml_file.h"

namespace aerolpv::jsbsim {

/// The range of table breakpoints seen per independent property.
struct PropertyRange {
  double lo, hi;
};

class FunctionCompiler {
 public:
  /// `resolve(name, file, node)` returns the graph node of a property.
  using Resolver = std::function<int(const std::string& name, const XmlFile& file, const pugi::xml_node& node)>;

  FunctionCompiler(expr::GraphBuilder& builder, Resolver resolve) : b_(builder), resolve_(std::move(resolve)) {}

  /// The value of a <function> element (its one operation child).
  int function(const XmlFile& f, const pugi::xml_node& fn);
  /// The value of one operation, property, value or table element.
  int element(const XmlFile& f, const pugi::xml_node& e);

  /// The breakpoint range of every table's independent variable, by property.
  const std::map<std::string, PropertyRange>& table_ranges() const { return ranges_; }

 private:
  int table(const XmlFile& f, const pugi::xml_node& t);
  int property(const XmlFile& f, const pugi::xml_node& e);
  std::vector<int> children(const XmlFile& f, const pugi::xml_node& e);
  /// Narrows the property's range to the breakpoints, except at an end where
  /// the table is flat or (1-D) zero, so that its end value held beyond the
  /// data continues it: a ground-effect factor of 1 far from the ground, a
  /// Mach increment of 0 below its first Mach number.
  void note_range(const std::string& property, const std::vector<double>& breakpoints, bool flat_low = false,
                  bool flat_high = false);

  expr::GraphBuilder& b_;
  Resolver resolve_;
  std::map<std::string, PropertyRange> ranges_;
  int table_count_ = 0;
};

}  // namespace aerolpv::jsbsim
