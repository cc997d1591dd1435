// SPDX-License-Identifier: Apache-2.0
/// @file
/// An aerodynamic model given as an expression graph (graph.h): the lift,
/// drag and pitching-moment coefficients as functions of named flight
/// variables. It knows no aircraft and no file format: an importer (for
/// JSBSim files, aircraft/jsbsim_loader.h) compiles an aircraft's functions
/// into one, and the equations of motion evaluate it through the AeroModel
/// interface (aero/aero_model.h), with the same code for values and AD
/// Jacobians.
///
/// The graph's outputs follow the split of aero/aero_model.h: the lift
/// and moment without the angle-of-attack-rate and load-factor terms, and the
/// exact coefficients of those terms (the builder checks that the dependence
/// is affine, so the algebraic loop of the equations of motion has its closed
/// form). Drag is evaluated after the loop, so it may read the lift
/// coefficient (`cl`), the angle-of-attack rate and the load factor.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <memory_resource>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "aerolpv/aero/aero_model.h"
#include "aerolpv/core/units.h"
#include "aerolpv/expr/graph.h"

namespace aerolpv {

/// The flight variables an aerodynamic graph may read, SI.
enum class AeroVariable : int {
  kAlphaRad,
  kPitchRateRadS,
  kSpeedMS,
  kAltitudeM,
  kMach,
  kDynamicPressurePa,
  kDensityKgM3,
  kElevatorRad,
  kStabilizerRad,
  kAlphaDotRadS,    ///< known only after the lift loop: drag only
  kLoadFactor,      ///< likewise
  kLiftCoefficient, ///< likewise: the total lift coefficient CL
  kCount,
};

/// Graph variable names of the AeroVariable values, in order.
inline constexpr std::array<std::string_view, static_cast<size_t>(AeroVariable::kCount)> kAeroVariableNames = {
    "alpha_rad", "q_rad_s", "speed_m_s", "altitude_m", "mach", "qbar_pa", "density_kg_m3",
    "elevator_rad", "stabilizer_rad", "alpha_dot_rad_s", "load_factor", "cl"};

/// The graph outputs, in AeroTerms order plus the drag.
enum class AeroOutput : int {
  kClStatic,
  kClControls,
  kDclDalphadot,
  kDclDnz,
  kCmStatic,
  kDcmDalphadot,
  kDcmDnz,
  kCd,
  kCount,
};

inline constexpr std::array<std::string_view, static_cast<size_t>(AeroOutput::kCount)> kAeroOutputNames = {
    "cl_static", "cl_controls", "dcl_dalphadot", "dcl_dnz", "cm_static", "dcm_dalphadot", "dcm_dnz", "cd"};

/// The compiled aerodynamic model. Immutable; shared by every thread.
class ExpressionAero final : public AeroModelFor<ExpressionAero> {
 public:
  /// `graph` must have an output for each AeroOutput name (kAeroOutputNames)
  /// and read only AeroVariable names. The terms outputs must not read the
  /// variables known only after the lift loop. `description` names the source
  /// (e.g. the file).
  /// @throws InputError naming what is missing or misplaced.
  explicit ExpressionAero(expr::Graph graph, std::string description = "expression graph");

  std::string description() const override { return description_; }
  bool defined_by_file() const override { return true; }

  /// The lift and moment terms (AeroModel::terms).
  template <class T>
  AeroTerms<T> terms_t(const AircraftParams&, const AeroOptions& opt, const AeroCondition<T>& c,
                       LookupCounter* counter) const {
    Workspace<T> w(*this, c);
    graph_.evaluate<T>(w.variables(), w.values(), terms_schedule_, expr::EvalOptions{counter, opt.interpolation});
    auto out = [&](AeroOutput o) { return w.values()[static_cast<size_t>(output_node(o))]; };
    T dcm_dalphadot = out(AeroOutput::kDcmDalphadot);
    T dcl_dalphadot = out(AeroOutput::kDclDalphadot);
    if (!opt.alpha_dot_terms) {
      dcm_dalphadot = make_constant<T>(0.0) * c.mach;
      dcl_dalphadot = make_constant<T>(0.0) * c.mach;
    }
    return {out(AeroOutput::kClStatic), out(AeroOutput::kClControls), dcl_dalphadot, out(AeroOutput::kDclDnz),
            out(AeroOutput::kCmStatic), dcm_dalphadot, out(AeroOutput::kDcmDnz)};
  }

  /// The drag with the total lift coefficient, alpha' and n_z it may read
  /// (AeroModel::drag).
  template <class T>
  T drag_t(const AircraftParams&, const AeroOptions& opt, const AeroCondition<T>& c, const DragInputs<T>& in,
           LookupCounter* counter) const {
    Workspace<T> w(*this, c);
    w.set(AeroVariable::kAlphaDotRadS, opt.alpha_dot_terms ? in.alpha_dot_rad_s : T(in.alpha_dot_rad_s * 0.0));
    w.set(AeroVariable::kLoadFactor, in.load_factor);
    w.set(AeroVariable::kLiftCoefficient, in.cl);
    // The nodes the drag shares with the terms were counted by terms_t.
    graph_.evaluate<T>(w.variables(), w.values(), drag_inputs_schedule_, expr::EvalOptions{nullptr, opt.interpolation});
    graph_.evaluate<T>(w.variables(), w.values(), drag_schedule_, expr::EvalOptions{counter, opt.interpolation});
    return w.values()[static_cast<size_t>(output_node(AeroOutput::kCd))];
  }

  double lift_estimate(const AircraftParams& p, const AeroCondition<double>& c) const override;
  double drag_estimate(const AircraftParams& p, const AeroCondition<double>& c, double cl,
                       double load_factor) const override;

  const expr::Graph& graph() const { return graph_; }
  int output_node(AeroOutput o) const { return outputs_[static_cast<size_t>(o)]; }
  /// The graph variable index of `v`, or -1 when the model does not read it.
  int variable_index(AeroVariable v) const { return variables_[static_cast<size_t>(v)]; }
  bool reads(AeroVariable v) const { return variable_index(v) >= 0; }

  /// The nodes the terms need; of those, the ones the drag reads too; and the
  /// nodes only the drag needs. The drag is evaluated in a call of its own
  /// (after the lift loop): drag_inputs_schedule() then drag_schedule().
  const expr::Schedule& terms_schedule() const { return terms_schedule_; }
  const expr::Schedule& drag_inputs_schedule() const { return drag_inputs_schedule_; }
  const expr::Schedule& drag_schedule() const { return drag_schedule_; }
  /// Every node of the graph at `c` (the late variables zero), in node order:
  /// for reports on outputs the model does not use (an importer's lateral
  /// axes).
  std::vector<double> evaluate_all(const AeroCondition<double>& c) const;

  /// The nodes of the static lift alone (cl_static): the trim's first guess.
  const expr::Schedule& lift_schedule() const { return lift_schedule_; }

 private:
  /// The flight variables and one value per node of one evaluation, on the
  /// stack for the graphs of ordinary aircraft (a few hundred nodes) and on
  /// the heap beyond: no allocation per call otherwise. The node values are
  /// left default-constructed: a schedule evaluates every node it reads
  /// before reading it.
  template <class T>
  class Workspace {
   public:
    Workspace(const ExpressionAero& model, const AeroCondition<T>& c)
        : model_(model),
          resource_(buffer_, sizeof(buffer_)),
          variables_(static_cast<size_t>(model.graph_.num_variables()), make_constant<T>(0.0) * c.mach, &resource_),
          values_(static_cast<size_t>(model.graph_.num_nodes()), &resource_) {
      set(AeroVariable::kAlphaRad, c.alpha_rad);
      set(AeroVariable::kPitchRateRadS, c.q_rad_s);
      set(AeroVariable::kSpeedMS, c.speed_m_s);
      set(AeroVariable::kAltitudeM, c.altitude_m);
      set(AeroVariable::kMach, c.mach);
      if (model.reads(AeroVariable::kDynamicPressurePa)) {
        set(AeroVariable::kDynamicPressurePa, T(0.5 * c.density_kg_m3 * c.speed_m_s * c.speed_m_s));
      }
      set(AeroVariable::kDensityKgM3, c.density_kg_m3);
      set(AeroVariable::kElevatorRad, c.elevator_rad);
      set(AeroVariable::kStabilizerRad, c.stabilizer_rad);
    }
    Workspace(const Workspace&) = delete;
    Workspace& operator=(const Workspace&) = delete;

    /// Sets variable `k` (if the graph reads it).
    void set(AeroVariable k, const T& x) {
      const int i = model_.variable_index(k);
      if (i >= 0) variables_[static_cast<size_t>(i)] = x;
    }
    std::span<const T> variables() const { return variables_; }
    std::span<T> values() { return values_; }

   private:
    const ExpressionAero& model_;
    alignas(64) std::byte buffer_[16384];
    std::pmr::monotonic_buffer_resource resource_;
    std::pmr::vector<T> variables_;
    std::pmr::vector<T> values_;
  };

  expr::Graph graph_;
  std::string description_;
  std::array<int, static_cast<size_t>(AeroOutput::kCount)> outputs_{};
  std::array<int, static_cast<size_t>(AeroVariable::kCount)> variables_{};
  expr::Schedule terms_schedule_;
  expr::Schedule drag_inputs_schedule_;
  expr::Schedule drag_schedule_;
  expr::Schedule lift_schedule_;
};

/// Idle and maximum thrust per engine as an expression graph of `mach` and
/// `altitude_m` (an imported engine deck), outputs `idle_n` and `max_n`.
struct ThrustGraph {
  expr::Graph graph;
  /// The breakpoint range of each table variable (JSBSim property names).
  std::map<std::string, std::pair<double, double>> ranges;
};

/// An engine deck given as a ThrustGraph, behind PropulsionModel.
class ThrustGraphModel final : public PropulsionModel {
 public:
  explicit ThrustGraphModel(ThrustGraph thrust) : thrust_(std::move(thrust)) {}
  const ThrustGraph& thrust() const { return thrust_; }
  ThrustLimits limits(const AircraftParams& p, double mach, double altitude_m, LookupCounter* counter) const override;

 private:
  ThrustGraph thrust_;
};

}  // namespace aerolpv
