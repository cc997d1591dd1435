// SPDX-License-Identifier: Apache-2.0
#include "function_compiler.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "aerolpv/core/units.h"

namespace aerolpv::jsbsim {
namespace {

using expr::Op;

/// Elements that map to one graph operation on their children.
struct Simple {
  const char* name;
  Op op;
};
constexpr Simple kSimple[] = {
    {"sum", Op::kSum},         {"difference", Op::kDifference}, {"product", Op::kProduct},
    {"quotient", Op::kQuotient}, {"pow", Op::kPow},             {"abs", Op::kAbs},
    {"sqrt", Op::kSqrt},       {"sin", Op::kSin},               {"cos", Op::kCos},
    {"tan", Op::kTan},         {"asin", Op::kAsin},             {"acos", Op::kAcos},
    {"atan", Op::kAtan},       {"atan2", Op::kAtan2},           {"exp", Op::kExp},
    {"ln", Op::kLog},          {"min", Op::kMin},               {"max", Op::kMax},
    {"avg", Op::kAverage},     {"lt", Op::kLess},               {"le", Op::kLessEqual},
    {"gt", Op::kGreater},      {"ge", Op::kGreaterEqual},       {"eq", Op::kEqual},
    {"nq", Op::kNotEqual},     {"and", Op::kAnd},               {"or", Op::kOr},
    {"not", Op::kNot},         {"ifthen", Op::kIfThen},         {"sign", Op::kSign},
    {"floor", Op::kFloor},     {"ceil", Op::kCeil},
};

bool is_metadata(const char* name) {
  return std::strcmp(name, "description") == 0 || std::strcmp(name, "documentation") == 0;
}

}  // namespace

std::vector<int> FunctionCompiler::children(const XmlFile& f, const pugi::xml_node& e) {
  std::vector<int> out;
  for (const pugi::xml_node c : e.children()) {
    if (c.type() != pugi::node_element || is_metadata(c.name())) continue;
    out.push_back(element(f, c));
  }
  return out;
}

int FunctionCompiler::function(const XmlFile& f, const pugi::xml_node& fn) {
  const std::vector<int> body = children(f, fn);
  if (body.size() != 1) {
    f.fail(fn, fmt::format("'{}' must hold exactly one operation, property, value or table (found {})",
                           fn.attribute("name").value(), body.size()));
  }
  return body.front();
}

int FunctionCompiler::property(const XmlFile& f, const pugi::xml_node& e) {
  std::string name = trimmed_text(e);
  bool negate = false;
  if (!name.empty() && name.front() == '-') {
    negate = true;
    name.erase(0, 1);
  }
  if (name.empty()) f.fail(e, "names no property");
  const int node = resolve_(name, f, e);
  return negate ? b_.op(Op::kNegate, {node}) : node;
}

int FunctionCompiler::element(const XmlFile& f, const pugi::xml_node& e) {
  const std::string name = e.name();
  if (name == "property" || name == "p") return property(f, e);
  if (name == "value" || name == "v") return b_.constant(f.number(e));
  if (name == "pi") return b_.constant(units::kPi);
  if (name == "table") return table(f, e);
  for (const Simple& s : kSimple) {
    if (name == s.name) {
      const std::vector<int> args = children(f, e);
      try {
        return b_.op(s.op, args);
      } catch (const std::exception& ex) {
        f.fail(e, ex.what());
      }
    }
  }
  const std::vector<int> args = children(f, e);
  auto one = [&] {
    if (args.size() != 1) f.fail(e, fmt::format("takes one argument, got {}", args.size()));
    return args[0];
  };
  if (name == "toradians") return b_.op(Op::kProduct, {one(), b_.constant(units::kDegToRad)});
  if (name == "todegrees") return b_.op(Op::kProduct, {one(), b_.constant(units::kRadToDeg)});
  if (name == "log10") return b_.op(Op::kQuotient, {b_.op(Op::kLog, {one()}), b_.constant(std::log(10.0))});
  if (name == "log2") return b_.op(Op::kQuotient, {b_.op(Op::kLog, {one()}), b_.constant(std::log(2.0))});
  if (name == "integer") {
    // Truncation toward zero, as JSBSim's (int) cast.
    const int x = one();
    return b_.op(Op::kIfThen, {b_.op(Op::kGreaterEqual, {x, b_.constant(0.0)}), b_.op(Op::kFloor, {x}),
                               b_.op(Op::kCeil, {x})});
  }
  if (name == "fraction") {
    const int x = one();
    const int trunc = b_.op(Op::kIfThen, {b_.op(Op::kGreaterEqual, {x, b_.constant(0.0)}), b_.op(Op::kFloor, {x}),
                                          b_.op(Op::kCeil, {x})});
    return b_.op(Op::kDifference, {x, trunc});
  }
  if (name == "mod") {
    if (args.size() != 2) f.fail(e, fmt::format("takes two arguments, got {}", args.size()));
    // fmod: x - y trunc(x / y).
    const int q = b_.op(Op::kQuotient, {args[0], args[1]});
    const int trunc = b_.op(Op::kIfThen, {b_.op(Op::kGreaterEqual, {q, b_.constant(0.0)}), b_.op(Op::kFloor, {q}),
                                          b_.op(Op::kCeil, {q})});
    return b_.op(Op::kDifference, {args[0], b_.op(Op::kProduct, {args[1], trunc})});
  }
  if (name == "switch") {
    // switch(index, v0, v1, ...): v[index], the last for an index past the end.
    if (args.size() < 2) f.fail(e, "needs an index and at least one value");
    int out = args.back();
    for (size_t k = args.size() - 1; k-- > 1;) {
      const int is_k = b_.op(Op::kLess, {args[0], b_.constant(static_cast<double>(k))});
      out = b_.op(Op::kIfThen, {is_k, args[k], out});
    }
    return out;
  }
  if (name == "random" || name == "urandom") {
    f.fail(e, "is random: aerolpv's models are deterministic (give the property a value instead)");
  }
  f.fail(e, "is not a supported function element (docs/aircraft.md lists the supported grammar)");
}

void FunctionCompiler::note_range(const std::string& property, const std::vector<double>& breakpoints, bool flat_low,
                                  bool flat_high) {
  const double lo = flat_low ? -std::numeric_limits<double>::infinity() : breakpoints.front();
  const double hi = flat_high ? std::numeric_limits<double>::infinity() : breakpoints.back();
  const auto it = ranges_.find(property);
  if (it == ranges_.end()) {
    ranges_[property] = {lo, hi};
  } else {
    it->second.lo = std::max(it->second.lo, lo);
    it->second.hi = std::min(it->second.hi, hi);
  }
}

namespace {
/// Whether a 2-D table is flat at the low or high end of its rows (`rows`)
/// or columns: the two outermost lines of values are equal.
std::pair<bool, bool> flat_ends(const Table2D& t, bool rows) {
  const size_t nr = t.row_axis().breakpoints.size(), nc = t.col_axis().breakpoints.size();
  const size_t n = rows ? nr : nc, m = rows ? nc : nr;
  if (n < 2) return {false, false};
  auto at = [&](size_t i, size_t j) { return rows ? t.at(i, j) : t.at(j, i); };
  bool lo = true, hi = true;
  for (size_t j = 0; j < m; ++j) {
    lo = lo && at(0, j) == at(1, j);
    hi = hi && at(n - 1, j) == at(n - 2, j);
  }
  return {lo, hi};
}
}  // namespace

int FunctionCompiler::table(const XmlFile& f, const pugi::xml_node& t) {
  ++table_count_;
  // An unnamed table is named after the function that holds it and its line.
  pugi::xml_node fn = t.parent();
  while (fn && std::string(fn.name()) != "function") fn = fn.parent();
  std::string name = t.attribute("name").value();
  if (name.empty()) {
    name = fmt::format("{}:{}", fn && fn.attribute("name") ? fn.attribute("name").value() : "table", f.line(t));
  }
  // Independent variables by lookup role.
  std::string role_prop[3];
  pugi::xml_node role_node[3];
  int count = 0;
  for (const pugi::xml_node iv : t.children("independentVar")) {
    const std::string lookup = iv.attribute("lookup") ? iv.attribute("lookup").value() : (count == 0 ? "row" : count == 1 ? "column" : "table");
    const int role = lookup == "row" ? 0 : lookup == "column" ? 1 : lookup == "table" ? 2 : -1;
    if (role < 0) f.fail(iv, fmt::format("lookup '{}' is not row, column or table", lookup));
    if (role_node[role]) f.fail(iv, fmt::format("a second '{}' variable", lookup));
    role_node[role] = iv;
    role_prop[role] = trimmed_text(iv);
    ++count;
  }
  for (const pugi::xml_node c : t.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string n = c.name();
    if (n != "independentVar" && n != "tableData" && !is_metadata(c.name())) {
      f.fail(c, "is not part of a table (independentVar, tableData)");
    }
  }
  const int dims = count;
  if (dims < 1 || dims > 3 || !role_node[0] || (dims >= 2 && !role_node[1]) || (dims == 3 && !role_node[2])) {
    f.fail(t, "needs a row variable, and for 2-D and 3-D tables a column and a table variable");
  }
  auto check_axis = [&](const std::vector<XmlFile::Token>& tokens, const std::string& what) {
    std::vector<double> bp;
    for (size_t k = 0; k < tokens.size(); ++k) {
      if (k > 0 && !(tokens[k].value > tokens[k - 1].value)) {
        throw DataError(fmt::format("{}:{}: <table> '{}': {} breakpoints must increase ({} after {})",
                                    f.path().string(), tokens[k].line, name, what, tokens[k].value,
                                    tokens[k - 1].value));
      }
      bp.push_back(tokens[k].value);
    }
    return bp;
  };
  auto read_2d = [&](const pugi::xml_node& data) {
    const auto rows = f.number_rows(data);
    if (rows.size() < 2) f.fail(data, "a 2-D table needs a line of column breakpoints and at least one row");
    const std::vector<double> cols = check_axis(rows[0], "column");
    std::vector<XmlFile::Token> row_bp;
    std::vector<double> values;
    for (size_t i = 1; i < rows.size(); ++i) {
      if (rows[i].size() != cols.size() + 1) {
        throw DataError(fmt::format("{}:{}: <tableData> of '{}': row has {} numbers, expected {} (breakpoint and "
                                    "one value per column)",
                                    f.path().string(), rows[i][0].line, name, rows[i].size(), cols.size() + 1));
      }
      row_bp.push_back(rows[i][0]);
      for (size_t j = 1; j < rows[i].size(); ++j) values.push_back(rows[i][j].value);
    }
    return Table2D(name, Axis{role_prop[0], check_axis(row_bp, "row")}, Axis{role_prop[1], cols}, std::move(values));
  };
  const int r = property(f, role_node[0]);
  if (dims == 1) {
    const pugi::xml_node data = t.child("tableData");
    if (!data) f.fail(t, "has no <tableData>");
    const auto rows = f.number_rows(data);
    std::vector<XmlFile::Token> x;
    std::vector<double> y;
    for (const auto& row : rows) {
      if (row.size() != 2) {
        throw DataError(fmt::format("{}:{}: <tableData> of '{}': a 1-D row has 2 numbers, found {}",
                                    f.path().string(), row[0].line, name, row.size()));
      }
      x.push_back(row[0]);
      y.push_back(row[1].value);
    }
    if (x.empty()) f.fail(data, "is empty");
    const size_t n = y.size();
    // Flat, or zero (an increment that vanishes beyond the data), at an end.
    const bool flat_low = n >= 2 && (y[0] == y[1] || y[0] == 0.0);
    const bool flat_high = n >= 2 && (y[n - 1] == y[n - 2] || y[n - 1] == 0.0);
    Table1D table(name, Axis{role_prop[0], check_axis(x, "row")}, std::move(y));
    note_range(role_prop[0], table.x_axis().breakpoints, flat_low, flat_high);
    return b_.table1(std::move(table), r);
  }
  const int c = property(f, role_node[1]);
  if (dims == 2) {
    const pugi::xml_node data = t.child("tableData");
    if (!data) f.fail(t, "has no <tableData>");
    Table2D table = read_2d(data);
    const auto [row_lo, row_hi] = flat_ends(table, true);
    const auto [col_lo, col_hi] = flat_ends(table, false);
    note_range(role_prop[0], table.row_axis().breakpoints, row_lo, row_hi);
    note_range(role_prop[1], table.col_axis().breakpoints, col_lo, col_hi);
    return b_.table2(std::move(table), r, c);
  }
  std::vector<XmlFile::Token> layer_bp;
  std::vector<Table2D> layers;
  for (const pugi::xml_node data : t.children("tableData")) {
    if (!data.attribute("breakPoint")) f.fail(data, "of a 3-D table needs a breakPoint attribute");
    double v = 0.0;
    try {
      v = std::stod(data.attribute("breakPoint").value());
    } catch (const std::exception&) {
      f.fail(data, fmt::format("breakPoint '{}' is not a number", data.attribute("breakPoint").value()));
    }
    layer_bp.push_back({v, f.line(data)});
    layers.push_back(read_2d(data));
    note_range(role_prop[0], layers.back().row_axis().breakpoints);
    note_range(role_prop[1], layers.back().col_axis().breakpoints);
  }
  if (layers.empty()) f.fail(t, "has no <tableData>");
  Table3D table(name, Axis{role_prop[2], check_axis(layer_bp, "breakPoint")}, std::move(layers));
  note_range(role_prop[2], table.layer_axis().breakpoints);
  const int s = property(f, role_node[2]);
  return b_.table3(std::move(table), r, c, s);
}

}  // namespace aerolpv::jsbsim
