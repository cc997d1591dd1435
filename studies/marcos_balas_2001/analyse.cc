// SPDX-License-Identifier: Apache-2.0
/// @file
/// The runs' records, the nonlinear responses and Tables 3 and 4
/// (marcos_balas_2001/analyse.h).

#include "marcos_balas_2001/analyse.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "aerolpv/core/units.h"
#include "aerolpv/qlpv/function_substitution_model.h"
#include "marcos_balas_2001/helpers.h"

namespace aerolpv::marcos_balas_2001 {

namespace {

using units::kRadToDeg;

FunctionModelRecord function_model_record(PlannedBuild& b) {
  FunctionModelRecord m;
  m.label = b.label;
  m.point = b.point;
  m.built = b.built != nullptr;
  m.build_time_s = b.time_s;
  if (const auto* fs = dynamic_cast<const FunctionSubstitutionModel*>(b.built.get())) {
    m.trim = fs->trim();
    m.summary = fs->summary();
    const FunctionDecompositionSummary& d = fs->summary();
    // Not BriefReport(): it carries the LP time, and results.json must not.
    m.message = fmt::format("{} decomposition ({}, Gamma {:g}): {} points, {} LPs, max eps {:.3e}, max relative "
                            "equality residual {:.2e}, {} degenerate point(s)",
                            d.ok() ? "successful" : "FAILED", to_string(d.method), d.gamma, d.points, d.lps,
                            d.max_eps.maxCoeff(), d.max_relative_equality_residual, d.degenerate_points);
  } else {
    m.message = b.error;
  }
  return m;
}

/// The ranges of a nonlinear run (user units).
void record_ranges(const ModelRun& run, ResponseRecord& rr) {
  auto lo = [](double& v, double y) { v = std::isfinite(v) ? std::min(v, y) : y; };
  auto hi = [](double& v, double y) { v = std::isfinite(v) ? std::max(v, y) : y; };
  for (const StateVectord& x : run.result.states) {
    lo(rr.alpha_min_deg, x(StateIndex::kAlpha) * kRadToDeg);
    hi(rr.alpha_max_deg, x(StateIndex::kAlpha) * kRadToDeg);
    lo(rr.theta_min_deg, x(StateIndex::kPitch) * kRadToDeg);
    hi(rr.theta_max_deg, x(StateIndex::kPitch) * kRadToDeg);
    lo(rr.speed_min_m_s, x(StateIndex::kSpeed));
    hi(rr.speed_max_m_s, x(StateIndex::kSpeed));
    lo(rr.altitude_min_m, x(StateIndex::kAltitude));
    hi(rr.altitude_max_m, x(StateIndex::kAltitude));
  }
}

ResponseRecord response_record(const ReproductionResult& R, const std::string& defl, const std::string& key) {
  ResponseRecord rr;
  rr.deflection = defl;
  rr.run_key = key;
  const ReproductionRun* ref = R.run(key);
  rr.alpha_min_deg = rr.alpha_max_deg = rr.theta_min_deg = rr.theta_max_deg = kNaN;
  rr.speed_min_m_s = rr.speed_max_m_s = rr.altitude_min_m = rr.altitude_max_m = kNaN;
  if (ref && ref->run.simulated && !ref->run.result.states.empty()) {
    ModelRun still = ref->run;
    still.label = "trim held";
    for (StateVectord& x : still.result.states) x = ref->run.result.states.front();
    rr.still = compare_runs(ref->run, still, R.options.error_index);
    record_ranges(ref->run, rr);
  } else {
    rr.still.message = ref ? ref->run.message : "not run";
  }
  return rr;
}

ErrorTableRow error_table_row(const ReproductionPlan& plan, const ReproductionResult& R, const std::string& label,
                              const std::string& paper_model, const std::string& defl, const std::string& key) {
  ErrorTableRow row;
  row.model_label = label;
  row.paper_model = paper_model;
  row.deflection = defl;
  row.run_key = key;
  const ReproductionRun* run = R.run(key);
  row.status = run ? run_outcome(run->run) : RunOutcome::kSkipped;
  row.comparison = compare_with_nonlinear(plan, R, defl, key);
  row.message = run && !run->run.completed() ? run->run.message : row.comparison.message;
  if (const PaperTable3Row* p = R.paper.table3_row(paper_model, defl)) row.paper = *p;
  return row;
}

/// The key in a deflection -> key map ("" when missing).
std::string key_of(const std::map<std::string, std::string>& keys, const std::string& defl) {
  const auto it = keys.find(defl);
  return it == keys.end() ? std::string() : it->second;
}

}  // namespace

void collect_runs(ReproductionPlan& plan, ReproductionResult& R) {
  for (PlannedRun& j : plan.runs) {
    ReproductionRun r;
    r.key = j.key;
    r.file_tag = j.file_tag;
    r.deflection = j.deflection;
    r.aero = j.aero;
    r.run = std::move(j.result);
    R.runs[j.key] = std::move(r);
  }
  for (PlannedBuild& b : plan.builds) R.function_models.push_back(function_model_record(b));
}

void analyse_responses(const ReproductionPlan& plan, ReproductionResult& R) {
  for (const auto& [defl, key] : plan.nonlinear_key) R.responses[defl] = response_record(R, defl, key);
}

RunComparison compare_with_nonlinear(const ReproductionPlan& plan, const ReproductionResult& R,
                                     const std::string& defl, const std::string& key) {
  const ReproductionRun* ref = R.run(plan.nonlinear_run(defl));
  const ReproductionRun* other = R.run(key);
  RunComparison c;
  if (ref == nullptr || other == nullptr) {
    c.message = "not run";
    return c;
  }
  return compare_runs(ref->run, other->run, R.options.error_index);
}

void build_error_tables(const ReproductionPlan& plan, ReproductionResult& R) {
  if (R.options.selected("table3")) {
    for (const ModelSlot slot : kModelSlots) {
      const auto keys = plan.slot_key.find(slot);
      for (const char* d : kTableDeflections) {
        const std::string key = keys == plan.slot_key.end() ? std::string() : key_of(keys->second, d);
        R.table3.push_back(
            error_table_row(plan, R, R.options.models.name(slot), std::string(slot_info(slot).paper_model), d, key));
      }
    }
  }
  if (R.options.selected("table4")) {
    for (const PaperTrimPoint& p : R.paper.function_trim_points) {
      const auto keys = plan.table4_key.find(p.model);
      for (const char* d : kTableDeflections) {
        const std::string key = keys == plan.table4_key.end() ? std::string() : key_of(keys->second, d);
        R.table4.push_back(error_table_row(plan, R, p.model, p.model, d, key));
      }
    }
  }
}

}  // namespace aerolpv::marcos_balas_2001
