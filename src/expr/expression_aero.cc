// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/expr/expression_aero.h"

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv {

ExpressionAero::ExpressionAero(expr::Graph graph, std::string description)
    : graph_(std::move(graph)), description_(std::move(description)) {
  for (size_t k = 0; k < kAeroOutputNames.size(); ++k) {
    outputs_[k] = graph_.find_output(kAeroOutputNames[k]);
    if (outputs_[k] < 0) {
      throw InputError(fmt::format("aerodynamic graph: no output '{}'", kAeroOutputNames[k]));
    }
  }
  for (size_t k = 0; k < kAeroVariableNames.size(); ++k) variables_[k] = graph_.find_variable(kAeroVariableNames[k]);
  for (const std::string& name : graph_.variable_names()) {
    bool known = false;
    for (std::string_view n : kAeroVariableNames) known = known || n == name;
    if (!known) throw InputError(fmt::format("aerodynamic graph: '{}' is not a flight variable", name));
  }
  std::vector<int> terms;
  for (AeroOutput o : {AeroOutput::kClStatic, AeroOutput::kClControls, AeroOutput::kDclDalphadot,
                       AeroOutput::kDclDnz, AeroOutput::kCmStatic, AeroOutput::kDcmDalphadot, AeroOutput::kDcmDnz}) {
    const int node = output_node(o);
    for (AeroVariable late : {AeroVariable::kAlphaDotRadS, AeroVariable::kLoadFactor, AeroVariable::kLiftCoefficient}) {
      if (graph_.depends_on(node, variable_index(late))) {
        throw InputError(fmt::format("aerodynamic graph: output '{}' reads '{}', which is known only after the lift",
                                     kAeroOutputNames[static_cast<size_t>(o)],
                                     kAeroVariableNames[static_cast<size_t>(late)]));
      }
    }
    terms.push_back(node);
  }
  const std::vector<int> terms_nodes = graph_.schedule(terms);
  terms_schedule_ = graph_.prepare(terms_nodes);
  const int cl_static = output_node(AeroOutput::kClStatic);
  lift_schedule_ = graph_.prepare(graph_.schedule(std::span<const int>(&cl_static, 1)));
  std::vector<bool> done(static_cast<size_t>(graph_.num_nodes()), false);
  for (int i : terms_nodes) done[static_cast<size_t>(i)] = true;
  const int cd = output_node(AeroOutput::kCd);
  drag_schedule_ = graph_.prepare(graph_.schedule(std::span<const int>(&cd, 1), done));
  std::vector<int> drag_inputs;
  for (int i : graph_.schedule(std::span<const int>(&cd, 1))) {
    if (done[static_cast<size_t>(i)]) drag_inputs.push_back(i);
  }
  drag_inputs_schedule_ = graph_.prepare(drag_inputs);
}

double ExpressionAero::lift_estimate(const AircraftParams&, const AeroCondition<double>& c) const {
  Workspace<double> w(*this, c);
  graph_.evaluate<double>(w.variables(), w.values(), lift_schedule_, expr::EvalOptions{});
  return w.values()[static_cast<size_t>(output_node(AeroOutput::kClStatic))];
}

std::vector<double> ExpressionAero::evaluate_all(const AeroCondition<double>& c) const {
  Workspace<double> w(*this, c);
  graph_.evaluate<double>(w.variables(), w.values(), expr::EvalOptions{});
  return {w.values().begin(), w.values().end()};
}

double ExpressionAero::drag_estimate(const AircraftParams& p, const AeroCondition<double>& c, double cl,
                                     double load_factor) const {
  return drag_t<double>(p, AeroOptions{}, c, {cl, cl, 0.0, load_factor}, nullptr);
}

ThrustLimits ThrustGraphModel::limits(const AircraftParams&, double mach, double altitude_m,
                                      LookupCounter* counter) const {
  const expr::Graph& g = thrust_.graph;
  std::vector<double> vars(static_cast<size_t>(g.num_variables()), 0.0);
  if (const int i = g.find_variable("mach"); i >= 0) vars[static_cast<size_t>(i)] = mach;
  if (const int i = g.find_variable("altitude_m"); i >= 0) vars[static_cast<size_t>(i)] = altitude_m;
  std::vector<double> v(static_cast<size_t>(g.num_nodes()));
  g.evaluate<double>(vars, v, expr::EvalOptions{counter, Interpolation::kLinear});
  return {v[static_cast<size_t>(g.find_output("idle_n"))], v[static_cast<size_t>(g.find_output("max_n"))]};
}

}  // namespace aerolpv
