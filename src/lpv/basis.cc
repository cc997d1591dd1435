// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/lpv/basis.h"

#include <cctype>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv::lpv {

BasisFunction constant_basis(int num_parameters) {
  return {"1", [](const Eigen::VectorXd&) { return 1.0; },
          [num_parameters](const Eigen::VectorXd&) { return Eigen::VectorXd::Zero(num_parameters).eval(); }};
}

BasisFunction parameter_basis(int parameter, int num_parameters, std::string name) {
  if (parameter < 0 || parameter >= num_parameters) {
    throw InputError(fmt::format("basis: parameter index {} outside [0, {})", parameter, num_parameters));
  }
  return {std::move(name), [parameter](const Eigen::VectorXd& r) { return r(parameter); },
          [parameter, num_parameters](const Eigen::VectorXd&) {
            Eigen::VectorXd g = Eigen::VectorXd::Zero(num_parameters);
            g(parameter) = 1.0;
            return g;
          }};
}

BasisFunction product(const BasisFunction& a, const BasisFunction& b) {
  return {a.name + "*" + b.name,
          [a, b](const Eigen::VectorXd& r) { return a.value(r) * b.value(r); },
          [a, b](const Eigen::VectorXd& r) {
            return (a.gradient(r) * b.value(r) + a.value(r) * b.gradient(r)).eval();
          }};
}

BasisFunction power(const BasisFunction& a, int k) {
  if (k < 1) throw InputError(fmt::format("basis: power {} of '{}' must be >= 1", k, a.name));
  if (k == 1) return a;
  return {fmt::format("{}^{}", a.name, k),
          [a, k](const Eigen::VectorXd& r) { return std::pow(a.value(r), k); },
          [a, k](const Eigen::VectorXd& r) {
            return (k * std::pow(a.value(r), k - 1) * a.gradient(r)).eval();
          }};
}

BasisFunction custom_basis(std::string name, std::function<double(const Eigen::VectorXd&)> value,
                           std::function<Eigen::VectorXd(const Eigen::VectorXd&)> gradient) {
  if (!value || !gradient) throw InputError(fmt::format("basis '{}': value and gradient are both needed", name));
  return {std::move(name), std::move(value), std::move(gradient)};
}

BasisFunction tabulated_basis(std::string name, const GriddedLpvSystem& system,
                              std::vector<double> values, Eigen::MatrixXd gradients) {
  if (static_cast<int>(values.size()) != system.num_nodes() ||
      gradients.cols() != system.num_nodes() || gradients.rows() != system.num_parameters()) {
    throw InputError(fmt::format("basis '{}': table has {} values and a {}x{} gradient for {} nodes "
                                 "and {} parameters", name, values.size(), gradients.rows(),
                                 gradients.cols(), system.num_nodes(), system.num_parameters()));
  }
  auto points = std::make_shared<std::vector<Eigen::VectorXd>>();
  for (int k = 0; k < system.num_nodes(); ++k) points->push_back(system.node_point(k));
  auto find = [points, name](const Eigen::VectorXd& r) {
    for (size_t k = 0; k < points->size(); ++k) {
      if ((*points)[k].size() == r.size() && ((*points)[k] - r).cwiseAbs().maxCoeff() == 0.0) {
        return static_cast<int>(k);
      }
    }
    throw InputError(fmt::format("basis '{}': tabulated only at the grid nodes", name));
  };
  auto vals = std::make_shared<std::vector<double>>(std::move(values));
  auto grads = std::make_shared<Eigen::MatrixXd>(std::move(gradients));
  return {std::move(name), [find, vals](const Eigen::VectorXd& r) { return (*vals)[find(r)]; },
          [find, grads](const Eigen::VectorXd& r) { return Eigen::VectorXd(grads->col(find(r))); }};
}

std::vector<BasisFunction> polynomial_basis(const GriddedLpvSystem& system, std::string_view parameter,
                                            int degree) {
  if (degree < 0) throw InputError(fmt::format("polynomial basis: degree {} must be >= 0", degree));
  const int p = system.parameter_index(parameter);
  std::vector<BasisFunction> basis{constant_basis(system.num_parameters())};
  const BasisFunction rho = parameter_basis(p, system.num_parameters(), std::string(parameter));
  for (int k = 1; k <= degree; ++k) basis.push_back(power(rho, k));
  return basis;
}

BasisEvaluation evaluate_basis(const std::vector<BasisFunction>& basis, const Eigen::VectorXd& rho) {
  BasisEvaluation e{Eigen::VectorXd(basis.size()), Eigen::MatrixXd(rho.size(), basis.size())};
  for (size_t k = 0; k < basis.size(); ++k) {
    const double v = basis[k].value(rho);
    const Eigen::VectorXd g = basis[k].gradient(rho);
    if (!std::isfinite(v) || g.size() != rho.size() || !g.allFinite()) {
      throw InputError(fmt::format("basis function '{}': value {} or gradient (size {}) is not finite "
                                   "and of size {}", basis[k].name, v, g.size(), rho.size()));
    }
    e.value(k) = v;
    e.gradient.col(k) = g;
  }
  return e;
}

namespace {

std::string_view trim_text(std::string_view t) {
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.remove_prefix(1);
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.remove_suffix(1);
  return t;
}

std::string known_parameters(const GriddedLpvSystem& system) {
  std::string names;
  for (const auto& p : system.parameters()) names += (names.empty() ? "" : ", ") + p.name;
  return names;
}

BasisFunction parse_factor(std::string_view factor, std::string_view text, const GriddedLpvSystem& system) {
  const int np = system.num_parameters();
  std::string_view base = factor;
  int exponent = 1;
  if (const size_t caret = factor.rfind('^'); caret != std::string_view::npos) {
    base = trim_text(factor.substr(0, caret));
    const std::string e(trim_text(factor.substr(caret + 1)));
    size_t used = 0;
    try {
      exponent = std::stoi(e, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (e.empty() || used != e.size() || exponent < 1 || exponent > 20) {
      throw InputError(fmt::format("basis '{}': exponent '{}' must be an integer in [1, 20]", text, e));
    }
  }
  auto parameter = [&](std::string_view name) {
    for (int i = 0; i < np; ++i) {
      if (system.parameters()[i].name == name) return i;
    }
    throw InputError(fmt::format("basis '{}': '{}' is not a scheduling parameter (known: {})", text, name,
                                 known_parameters(system)));
  };
  BasisFunction f;
  if (base == "1") {
    f = constant_basis(np);
  } else if (const size_t open = base.find('('); open != std::string_view::npos) {
    if (base.back() != ')') throw InputError(fmt::format("basis '{}': '{}' lacks its closing ')'", text, base));
    const std::string_view fn = trim_text(base.substr(0, open));
    const std::string_view arg = trim_text(base.substr(open + 1, base.size() - open - 2));
    const int i = parameter(arg);
    using Fn = double (*)(double);
    Fn value = nullptr, derivative = nullptr;
    if (fn == "cos") {
      value = [](double x) { return std::cos(x); };
      derivative = [](double x) { return -std::sin(x); };
    } else if (fn == "sin") {
      value = [](double x) { return std::sin(x); };
      derivative = [](double x) { return std::cos(x); };
    } else if (fn == "exp") {
      value = [](double x) { return std::exp(x); };
      derivative = value;
    } else {
      throw InputError(fmt::format("basis '{}': unknown function '{}' (allowed: cos, sin, exp)", text, fn));
    }
    f = {fmt::format("{}({})", fn, arg), [i, value](const Eigen::VectorXd& r) { return value(r(i)); },
         [i, np, derivative](const Eigen::VectorXd& r) {
           Eigen::VectorXd g = Eigen::VectorXd::Zero(np);
           g(i) = derivative(r(i));
           return g;
         }};
  } else {
    f = parameter_basis(parameter(base), np, std::string(base));
  }
  return exponent == 1 ? f : power(f, exponent);
}

}  // namespace

BasisFunction parse_basis_function(std::string_view text, const GriddedLpvSystem& system) {
  const std::string_view t = trim_text(text);
  if (t.empty()) throw InputError("basis: an empty basis function; use '1' for the constant");
  std::optional<BasisFunction> result;
  size_t start = 0;
  while (start <= t.size()) {
    const size_t star = t.find('*', start);
    const std::string_view factor = trim_text(t.substr(start, star == std::string_view::npos ? t.npos : star - start));
    if (factor.empty()) throw InputError(fmt::format("basis '{}': an empty factor around '*'", t));
    BasisFunction f = parse_factor(factor, t, system);
    result = result ? product(*result, f) : f;
    if (star == std::string_view::npos) break;
    start = star + 1;
  }
  result->name = std::string(t);
  return *result;
}

std::vector<BasisFunction> parse_basis(const std::vector<std::string>& texts, const GriddedLpvSystem& system) {
  std::vector<BasisFunction> basis;
  basis.reserve(texts.size());
  for (const auto& t : texts) basis.push_back(parse_basis_function(t, system));
  return basis;
}

}  // namespace aerolpv::lpv
