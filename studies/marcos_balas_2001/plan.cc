// SPDX-License-Identifier: Apache-2.0
/// @file
/// The plan of the reproduction (marcos_balas_2001/plan.h).

#include "marcos_balas_2001/plan.h"

#include <algorithm>
#include <exception>

#include <fmt/format.h>

#include "aerolpv/core/units.h"
#include "marcos_balas_2001/helpers.h"

namespace aerolpv::marcos_balas_2001 {

namespace {

/// Builds the plan's run list, deduplicating identical runs and sharing
/// Function Substitution builds.
class Planner {
 public:
  Planner(ReproductionPlan& plan, const AeroOptions& aero) : plan_(plan), aero_(aero) {}

  /// Adds a run from the paper's trim with the model built at `model_point`; returns its key.
  std::string add_run(const std::string& label, const std::string& model, const std::string& defl,
                      const PaperTrimPoint& model_point) {
    ModelFactoryOptions f = plan_.base_factory;
    f.trim_alpha_rad = model_point.alpha_deg * units::kDegToRad;
    f.trim_speed_m_s = model_point.speed_m_s;
    f.trim_altitude_m = model_point.altitude_m;
    int b = -1;
    std::string canonical = model + "|" + defl;
    if (model == "function") {
      b = build_index(model, model_point, label, f);
      canonical = plan_.builds[static_cast<size_t>(b)].key + "|" + defl;
    }
    if (const auto it = canonical_to_key_.find(canonical); it != canonical_to_key_.end()) return it->second;
    PlannedRun j;
    j.label = label;
    j.model = model;
    j.deflection = defl;
    j.key = label + "/" + defl;
    j.file_tag = label + "_" + deflection_tag(defl);
    j.factory = f;
    j.aero = aero_;
    j.build = b;
    j.precondition_error = signal_problem(defl);
    canonical_to_key_[canonical] = j.key;
    plan_.runs.push_back(std::move(j));
    return plan_.runs.back().key;
  }

  /// The nonlinear reference run of `defl`, added on first use.
  std::string nonlinear(const std::string& defl, const PaperTrimPoint& trim_point) {
    if (!plan_.nonlinear_key.count(defl)) plan_.nonlinear_key[defl] = add_run("nonlinear", "nonlinear", defl, trim_point);
    return plan_.nonlinear_key[defl];
  }

  /// Fig. 1's run of one aerodynamic model (from its own conventional trim).
  std::string add_figure1_run(bool complete) {
    PlannedRun j;
    j.label = complete ? "complete" : "reduced";
    j.model = "nonlinear";
    j.deflection = "figure1";
    j.key = std::string("fig1_") + j.label + "/figure1";
    j.file_tag = std::string("fig1_") + j.label;
    j.factory = plan_.base_factory;
    j.aero = aero_;
    j.aero.model = complete ? AeroModelKind::kComplete : AeroModelKind::kReduced;
    j.conventional_trim = true;
    j.precondition_error = signal_problem("figure1");
    plan_.runs.push_back(std::move(j));
    return plan_.runs.back().key;
  }

 private:
  ReproductionPlan& plan_;
  const AeroOptions& aero_;
  std::map<std::string, std::string> canonical_to_key_;  // dedupe identical runs

  int build_index(const std::string& model, const PaperTrimPoint& point, const std::string& label,
                  const ModelFactoryOptions& factory) {
    const std::string key = fmt::format("{}@{:.9g}/{:.9g}/{:.9g}", model, point.alpha_deg, point.speed_m_s,
                                        point.altitude_m);
    for (size_t i = 0; i < plan_.builds.size(); ++i) {
      if (plan_.builds[i].key == key) return static_cast<int>(i);
    }
    PlannedBuild b;
    b.key = key;
    b.label = label;
    b.model = model;
    b.point = point;
    b.factory = factory;
    b.aero = aero_;
    plan_.builds.push_back(std::move(b));
    return static_cast<int>(plan_.builds.size() - 1);
  }

  /// Why the inputs of `defl` cannot be used ("" when they can).
  std::string signal_problem(const std::string& defl) const {
    if (const auto e = plan_.signal_errors.find(defl); e != plan_.signal_errors.end()) return e->second;
    if (!plan_.signals.count(defl)) return fmt::format("the paper data has no deflection '{}'", defl);
    return "";
  }
};

/// Inputs of every deflection (and Fig. 1's), parsed once.
void parse_signals(const PaperData& paper, ReproductionPlan& plan) {
  std::vector<PaperDeflection> all_defl = paper.deflections;
  all_defl.push_back(paper.figure1);
  for (const PaperDeflection& d : all_defl) {
    try {
      plan.signals[d.id] = parse_input_specs(d.inputs, ".");
    } catch (const std::exception& e) {
      plan.signal_errors[d.id] = fmt::format("the inputs of {} do not parse: {}", deflection_name(d.id), e.what());
    }
  }
}

/// Figs. 3-8 and Table 3: each slot's model on deflections 1-3 (Table 3),
/// 1 (its first figure) and the strong doublet (its second).
void plan_slots(const ReproductionOptions& options, const PaperTrimPoint& tp, Planner& planner,
                ReproductionPlan& plan) {
  for (const ModelSlot slot : kModelSlots) {
    const std::string& m = options.models.name(slot);
    std::vector<std::string> defls;
    if (options.selected("table3")) defls = {"1", "2", "3"};
    if (options.selected(fmt::format("fig{}", slot_figure_number(slot, false))) &&
        std::find(defls.begin(), defls.end(), "1") == defls.end()) {
      defls.push_back("1");
    }
    if (options.selected(fmt::format("fig{}", slot_figure_number(slot, true)))) defls.push_back("strong");
    for (const std::string& d : defls) {
      planner.nonlinear(d, tp);
      plan.slot_key[slot][d] = planner.add_run(m, m, d, tp);
    }
  }
}

/// Table 4: a Function Substitution model at each Table 2 point, deflections 1-3.
void plan_table4(const PaperData& paper, Planner& planner, ReproductionPlan& plan) {
  for (const PaperTrimPoint& p : paper.function_trim_points) {
    for (const char* d : kTableDeflections) {
      planner.nonlinear(d, paper.trim_point);
      plan.table4_key[p.model][d] = planner.add_run(p.model, "function", d, p);
    }
  }
}

}  // namespace

std::string ReproductionPlan::nonlinear_run(const std::string& defl) const {
  const auto it = nonlinear_key.find(defl);
  return it == nonlinear_key.end() ? std::string() : it->second;
}

ReproductionPlan plan_reproduction(const PaperData& paper, const ReproductionOptions& options, const AeroOptions& aero) {
  ReproductionPlan plan;
  parse_signals(paper, plan);
  const PaperTrimPoint& tp = paper.trim_point;
  plan.base_factory = options.factory;
  plan.base_factory.trim_failure_policy = options.trim_failure_policy;
  plan.base_factory.trim_alpha_rad = tp.alpha_deg * units::kDegToRad;
  plan.base_factory.trim_speed_m_s = tp.speed_m_s;
  plan.base_factory.trim_altitude_m = tp.altitude_m;

  Planner planner(plan, aero);
  plan_slots(options, tp, planner, plan);
  if (options.selected("table4")) plan_table4(paper, planner, plan);
  if (options.selected("fig1")) {
    plan.fig1_reduced_key = planner.add_figure1_run(false);
    plan.fig1_complete_key = planner.add_figure1_run(true);
  }
  return plan;
}

}  // namespace aerolpv::marcos_balas_2001
