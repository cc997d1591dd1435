// SPDX-License-Identifier: Apache-2.0
/// @file
/// The claim checks (marcos_balas_2001/claims.h).

#include "marcos_balas_2001/claims.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "aerolpv/core/units.h"
#include "marcos_balas_2001/helpers.h"

namespace aerolpv::marcos_balas_2001 {

namespace {

using units::kRadToDeg;

ClaimVerdict not_evaluated(std::string reason) {
  ClaimVerdict c;
  c.verdict = ClaimOutcome::kNotEvaluated;
  c.reason = std::move(reason);
  return c;
}

/// J of "no response" for a deflection (the yardstick), NaN if unknown.
double still_sum(const ReproductionResult& R, const std::string& defl) {
  const auto it = R.responses.find(defl);
  if (it == R.responses.end() || !it->second.still.index) return kNaN;
  return it->second.still.index->sum;
}

nlohmann::json row_evidence(const ErrorTableRow* r) {
  if (r == nullptr) return nullptr;
  nlohmann::json j;
  j["model"] = r->model_label;
  j["deflection"] = r->deflection;
  j["status"] = std::string(to_string(r->status));
  j["sum"] = r->comparison.index ? json_number_or_null(r->comparison.index->sum) : nlohmann::json(nullptr);
  j["coverage"] = r->comparison.index ? json_number_or_null(r->comparison.index->coverage) : nlohmann::json(nullptr);
  j["paper_sum"] = r->paper && r->paper->sum ? nlohmann::json(*r->paper->sum) : nlohmann::json(nullptr);
  return j;
}

const ErrorTableRow* table3_row(const ReproductionResult& R, ModelSlot slot, const std::string& defl) {
  return find_row(R.table3, R.options.models.name(slot), defl);
}

// ------------------------------------------------------------------ inside_map_all_track

/// Which of the nine Table 3 runs track (J <= 0.1 J_still).
struct TrackingCheck {
  std::vector<std::string> bad, good;
  nlohmann::json rows = nlohmann::json::array();
  double worst = 0.0;
};

TrackingCheck check_tracking(const ReproductionResult& R) {
  TrackingCheck t;
  for (const ModelSlot slot : kModelSlots) {
    for (const char* d : kTableDeflections) {
      const ErrorTableRow* r = table3_row(R, slot, d);
      nlohmann::json e = row_evidence(r);
      const std::string name = fmt::format("{} defl. {}", r ? r->model_label : R.options.models.name(slot), d);
      const std::optional<double> j = r ? complete_sum(r->comparison) : std::nullopt;
      const double yard = still_sum(R, d);
      if (e.is_object()) e["still_sum"] = json_number_or_null(yard);
      t.rows.push_back(e);
      if (!j) {
        t.bad.push_back(fmt::format("{} has no complete run ({})", name, r ? r->message : "not run"));
        continue;
      }
      if (!std::isfinite(yard) || !(yard > 0)) {
        t.bad.push_back(fmt::format("{}: no nonlinear response to compare with", name));
        continue;
      }
      t.worst = std::max(t.worst, *j / yard);
      if (*j > 0.1 * yard) {
        t.bad.push_back(fmt::format("{}: J = {} is more than a tenth of the response's {}", name, sci(*j), sci(yard)));
      } else {
        t.good.push_back(name);
      }
    }
  }
  return t;
}

/// The re-trimming models' Table 3 runs that met failed trims.
std::vector<std::string> runs_leaving_trim_map(const ReproductionResult& R) {
  std::vector<std::string> left;
  for (const ModelSlot slot : {ModelSlot::kStateTransformation, ModelSlot::kJacobian}) {
    for (const char* d : kTableDeflections) {
      const ErrorTableRow* r = table3_row(R, slot, d);
      const ReproductionRun* run = r ? R.run(r->run_key) : nullptr;
      if (run && run->run.simulated && run->run.result.summary.trim_failures > 0) {
        left.push_back(fmt::format("{} defl. {} from t = {} s ({} failed trims)", run->run.label, d,
                                   format_or_na(run->run.result.summary.first_trim_failure_time_s, "{:.2f}"),
                                   run->run.result.summary.trim_failures));
      }
    }
  }
  return left;
}

std::string trim_map_caveat(const ReproductionResult& R, const std::vector<std::string>& left) {
  if (left.empty()) return "";
  return fmt::format(
      " Caveat: in this data set the deflections do not stay inside the acceptable trim map: at {:g} m/s the "
      "acceptable alpha band is only {}-{} deg (Fig. 2), and the re-trimming models meet trims outside the "
      "limits: {}. Those trims still converge (only a control limit is exceeded), so with the '{}' policy the "
      "models keep tracking.",
      R.fig2.band_speed_m_s, format_or_na(R.fig2.band_alpha_min_deg, "{:.1f}"),
      format_or_na(R.fig2.band_alpha_max_deg, "{:.1f}"), join(left, "; "), to_string(R.options.trim_failure_policy));
}

ClaimVerdict claim_inside_map(const ReproductionResult& R) {
  if (!R.options.selected("table3")) return not_evaluated("Table 3 was not run.");
  ClaimVerdict c;
  const TrackingCheck t = check_tracking(R);
  c.evidence["rows"] = t.rows;
  c.evidence["worst_ratio_to_response"] = t.worst;
  c.evidence["criterion"] =
      "every model completes deflections 1-3 with J <= 0.1 x J_still, the J of holding the trim state (the size of "
      "the nonlinear response)";
  const std::vector<std::string> left = runs_leaving_trim_map(R);
  c.evidence["left_trim_map"] = left;
  const std::string caveat = trim_map_caveat(R, left);
  if (t.bad.empty()) {
    c.verdict = ClaimOutcome::kHolds;
    c.reason = fmt::format("All nine runs (3 models x deflections 1-3) complete with J at most {:.1e} of the "
                           "response's own J_still (criterion: 0.1).{}", t.worst, caveat);
  } else if (!t.good.empty()) {
    c.verdict = ClaimOutcome::kPartlyHolds;
    c.reason = fmt::format("{} of 9 runs track; not: {}.{}", t.good.size(), join(t.bad, "; "), caveat);
  } else {
    c.verdict = ClaimOutcome::kDoesNotHold;
    c.reason = fmt::format("No run tracks: {}.{}", join(t.bad, "; "), caveat);
  }
  return c;
}

// ------------------------------------------------------------------ state_jacobian_close

/// The three parts of the claim, accumulated over the deflections.
struct CloseCheck {
  std::vector<std::string> fails, notes;
  bool equal_ok = true, gap_ok = true, magnitude_ok = true;
  int equal_n = 0, gap_n = 0, mag_n = 0;
  nlohmann::json deflections = nlohmann::json::array();

  bool nearly_equal() const { return equal_ok && equal_n == 3; }
  bool gap() const { return gap_ok && gap_n == 2; }
  bool magnitude() const { return magnitude_ok && mag_n == 6; }
};

/// (a) State Transformation and Jacobian nearly equal.
void check_equal(const std::string& d, std::optional<double> js, std::optional<double> jj, nlohmann::json& e,
                 CloseCheck& c) {
  if (js && jj && *js > 0 && *jj > 0) {
    const double ratio = std::max(*js, *jj) / std::min(*js, *jj);
    e["state_jacobian_ratio"] = ratio;
    ++c.equal_n;
    if (ratio > 2.0) {
      c.equal_ok = false;
      c.fails.push_back(fmt::format("defl. {}: state {} and Jacobian {} differ by a factor {:.2f}", d, sci(*js),
                                    sci(*jj), ratio));
    }
  } else {
    c.equal_ok = false;
    c.fails.push_back(fmt::format("defl. {}: state or Jacobian has no complete run", d));
  }
}

/// (b) About two orders of magnitude closer than Function Substitution.
void check_gap(const std::string& d, std::optional<double> js, std::optional<double> jj, std::optional<double> jf,
               nlohmann::json& e, CloseCheck& c) {
  if (js && jj && jf && *jf > 0) {
    const double gap = decades(*jf, std::max(*js, *jj));
    e["function_gap_decades"] = gap;
    ++c.gap_n;
    if (gap < 1.0 || gap > 3.0) {
      c.gap_ok = false;
      c.fails.push_back(fmt::format("defl. {}: function substitution is {:.1f} decades from state/Jacobian "
                                    "(claim: about 2)", d, gap));
    } else {
      c.notes.push_back(fmt::format("defl. {}: state {}, Jacobian {}, function {} ({:.1f} decades)", d, sci(*js),
                                    sci(*jj), sci(*jf), gap));
    }
  } else {
    c.gap_ok = false;
    c.fails.push_back(fmt::format("defl. {}: a model has no complete run", d));
  }
}

/// (c) Magnitudes like the paper's (within a decade).
void check_magnitude(const std::string& d, const ErrorTableRow* r, CloseCheck& c) {
  const auto j = r ? complete_sum(r->comparison) : std::nullopt;
  if (!j || !r->paper || !r->paper->sum) {
    c.magnitude_ok = false;
    return;
  }
  ++c.mag_n;
  const double dd = decades(*j, *r->paper->sum);
  if (std::abs(dd) > 1.0) {
    c.magnitude_ok = false;
    c.fails.push_back(fmt::format("{} defl. {}: J = {} vs the paper's {} ({:+.1f} decades)", r->model_label, d,
                                  sci(*j), sci(*r->paper->sum), dd));
  }
}

CloseCheck check_close(const ReproductionResult& R) {
  CloseCheck c;
  for (const char* d : kTableDeflections) {
    const ErrorTableRow* rs = table3_row(R, ModelSlot::kStateTransformation, d);
    const ErrorTableRow* rj = table3_row(R, ModelSlot::kJacobian, d);
    const ErrorTableRow* rf = table3_row(R, ModelSlot::kFunctionSubstitution, d);
    const auto js = rs ? complete_sum(rs->comparison) : std::nullopt;
    const auto jj = rj ? complete_sum(rj->comparison) : std::nullopt;
    const auto jf = rf ? complete_sum(rf->comparison) : std::nullopt;
    nlohmann::json e = {{"deflection", d}, {"state", row_evidence(rs)}, {"jacobian", row_evidence(rj)},
                        {"function", row_evidence(rf)}};
    check_equal(d, js, jj, e, c);
    if (std::string(d) != "2") {  // the paper's figures: deflections 1 and 3
      check_gap(d, js, jj, jf, e, c);
      for (const ErrorTableRow* r : {rs, rj, rf}) check_magnitude(d, r, c);
    }
    c.deflections.push_back(e);
  }
  return c;
}

ClaimVerdict claim_state_jacobian(const ReproductionResult& R) {
  if (!R.options.selected("table3")) return not_evaluated("Table 3 was not run.");
  ClaimVerdict c;
  const CloseCheck k = check_close(R);
  c.evidence["deflections"] = k.deflections;
  c.evidence["criteria"] = {
      {"nearly_equal", "state/Jacobian ratio <= 2 for deflections 1-3"},
      {"gap", "function substitution 1 to 3 decades above state/Jacobian for deflections 1 and 3"},
      {"magnitude", "each J within one decade of the paper's for deflections 1 and 3"}};
  c.evidence["nearly_equal"] = k.nearly_equal();
  c.evidence["gap"] = k.gap();
  c.evidence["magnitude"] = k.magnitude();
  const int passed = int(k.nearly_equal()) + int(k.gap()) + int(k.magnitude());
  const std::string detail = k.notes.empty() ? "" : " " + join(k.notes, "; ") + ".";
  if (passed == 3) {
    c.verdict = ClaimOutcome::kHolds;
    c.reason = fmt::format("State and Jacobian agree within a factor 2 for deflections 1-3, function "
                           "substitution is 1-3 decades less accurate for deflections 1 and 3, and every J is "
                           "within a decade of the paper's.{}", detail);
  } else if (passed > 0) {
    c.verdict = ClaimOutcome::kPartlyHolds;
    c.reason = fmt::format("{}.{}", join(k.fails, "; "), detail);
  } else {
    c.verdict = ClaimOutcome::kDoesNotHold;
    c.reason = fmt::format("{}.", join(k.fails, "; "));
  }
  return c;
}

// ------------------------------------------------------------------ strong_only_function

/// The quasi-LPV run of a strong-doublet figure (its second series) and its J.
struct StrongRun {
  const ModelRun* run = nullptr;
  double j = kNaN;
};

StrongRun strong_run(const ReproductionResult& R, const FigureRecord* f) {
  StrongRun s;
  const ReproductionRun* r = f->series.size() > 1 ? R.run(f->series[1].second) : nullptr;
  s.run = r ? &r->run : nullptr;
  s.j = f->comparison.index ? f->comparison.index->sum : kNaN;
  return s;
}

nlohmann::json strong_run_evidence(const StrongRun& s) {
  const ModelRun* r = s.run;
  if (r == nullptr) return nlohmann::json(nullptr);
  nlohmann::json e = {{"model", r->label}, {"status", std::string(enum_name(r->status))}, {"J", json_number_or_null(s.j)}};
  e["trim_failures"] = r->simulated ? nlohmann::json(r->result.summary.trim_failures) : nlohmann::json(nullptr);
  e["first_trim_failure_time_s"] =
      r->simulated ? json_number_or_null(r->result.summary.first_trim_failure_time_s) : nlohmann::json(nullptr);
  e["final_time_s"] = r->simulated ? json_number_or_null(r->result.summary.final_time_s) : nlohmann::json(nullptr);
  return e;
}

/// How far the nonlinear response goes (evidence and a sentence; "" when not run).
std::string nonlinear_extent(const ReproductionRun* nl, nlohmann::json& ev) {
  if (!nl || !nl->run.simulated || nl->run.result.states.empty()) return "";
  double amin = 1e300, amax = -1e300, vmin = 1e300, vmax = -1e300, tmin = 1e300, tmax = -1e300;
  for (const StateVectord& x : nl->run.result.states) {
    amin = std::min(amin, x(StateIndex::kAlpha) * kRadToDeg);
    amax = std::max(amax, x(StateIndex::kAlpha) * kRadToDeg);
    vmin = std::min(vmin, x(StateIndex::kSpeed));
    vmax = std::max(vmax, x(StateIndex::kSpeed));
    tmin = std::min(tmin, x(StateIndex::kPitch) * kRadToDeg);
    tmax = std::max(tmax, x(StateIndex::kPitch) * kRadToDeg);
  }
  const SimulationSummary& s = nl->run.result.summary;
  ev["nonlinear"] = {{"alpha_min_deg", amin}, {"alpha_max_deg", amax}, {"speed_min_m_s", vmin},
                     {"speed_max_m_s", vmax}, {"theta_min_deg", tmin}, {"theta_max_deg", tmax},
                     {"clamped_lookups", s.clamped_lookups}};
  return fmt::format(
      " The nonlinear response itself is violent here: alpha {:.1f} to {:.1f} deg, V {:.0f} to {:.0f} m/s, "
      "theta {:.1f} to {:.1f} deg, with {} table lookups beyond the aerodynamic data{}.",
      amin, amax, vmin, vmax, tmin, tmax, s.clamped_lookups,
      s.first_clamped_table.empty() ? "" : " (first: " + s.first_clamped_table + ")");
}

std::string describe_strong_run(const StrongRun& s, double yard) {
  const ModelRun* r = s.run;
  if (r == nullptr) return std::string("not run");
  std::string out = fmt::format("{} {}", r->label, enum_name(r->status));
  if (std::isfinite(s.j)) {
    out += fmt::format(", J = {}", sci(s.j));
    if (std::isfinite(yard) && yard > 0) out += fmt::format(" ({:.2f} of J_still)", s.j / yard);
  }
  if (r->simulated && r->result.summary.trim_failures > 0) {
    out += fmt::format(", first failed trim at t = {} s",
                       format_or_na(r->result.summary.first_trim_failure_time_s, "{:.2f}"));
  }
  if (r->simulated && !r->completed()) out += fmt::format(", stopped at t = {:.2f} s", r->result.summary.final_time_s);
  if (!r->simulated) out += ": " + r->message;
  return out;
}

bool follows(const StrongRun& s, double yard) {
  return s.run && s.run->completed() && std::isfinite(s.j) && std::isfinite(yard) && s.j <= 0.1 * yard;
}

bool left_map(const StrongRun& s) { return s.run && s.run->simulated && s.run->result.summary.trim_failures > 0; }

void strong_verdict(bool f_follows, bool both_left, bool both_fail, const std::string& facts,
                    const std::string& nl_text, ClaimVerdict& c) {
  if (f_follows && both_left && both_fail) {
    c.verdict = ClaimOutcome::kHolds;
    c.reason = fmt::format("Only function substitution follows the nonlinear response: {}{}", facts, nl_text);
  } else if (!f_follows) {
    c.verdict = ClaimOutcome::kDoesNotHold;
    c.reason = fmt::format(
        "{}unction substitution does not follow the nonlinear response{}: {}{} The "
        "Function Substitution model is exact only at its grid points and holds theta_eq fixed (its eq. 27-30 "
        "approximations lose accuracy for large pitch excursions), and outside its decomposition grid its "
        "coefficients are held; a response this large is beyond what any of the three models represents.",
        both_left ? "State and Jacobian do leave the trim map (failed trims), but f" : "F",
        both_fail ? " (nor do state and Jacobian)" : " (while state or Jacobian does)", facts, nl_text);
  } else {
    c.verdict = ClaimOutcome::kPartlyHolds;
    c.reason = fmt::format("Function substitution follows the nonlinear response, but {}: {}{}",
                           both_left ? "so do state and Jacobian (they do not diverge or fail)"
                                     : "state and Jacobian do not both leave the trim map",
                           facts, nl_text);
  }
}

ClaimVerdict claim_strong(const ReproductionResult& R) {
  const FigureRecord* fs = find_figure(R.figures, "fig4");
  const FigureRecord* fj = find_figure(R.figures, "fig6");
  const FigureRecord* ff = find_figure(R.figures, "fig8");
  if (fs == nullptr || fj == nullptr || ff == nullptr) {
    return not_evaluated("Figs. 4, 6 and 8 (the strong doublet) were not all run.");
  }
  ClaimVerdict c;
  const StrongRun rs = strong_run(R, fs), rj = strong_run(R, fj), rf = strong_run(R, ff);
  nlohmann::json ev;
  ev["state"] = strong_run_evidence(rs);
  ev["jacobian"] = strong_run_evidence(rj);
  ev["function"] = strong_run_evidence(rf);
  const std::string nl_text = nonlinear_extent(fs->series.empty() ? nullptr : R.run(fs->series[0].second), ev);
  const double yard = still_sum(R, "strong");
  ev["still_sum"] = json_number_or_null(yard);
  const bool f_follows = follows(rf, yard);
  const bool both_left = left_map(rs) && left_map(rj);
  const bool both_fail = !follows(rs, yard) && !follows(rj, yard);
  ev["function_follows"] = f_follows;
  ev["state_jacobian_left_trim_map"] = both_left;
  ev["state_jacobian_do_not_follow"] = both_fail;
  ev["criteria"] = {{"follows", "completes with J <= 0.1 x J_still, the J of holding the trim state"},
                    {"left_trim_map", "state and Jacobian both record failed trims"},
                    {"do_not_follow", "state and Jacobian each stop early, fail, or have J > 0.1 x J_still"}};
  c.evidence = ev;
  const std::string facts =
      fmt::format("{}; {}; {} (J_still of the response {}, so 'follows' needs J <= {}).", describe_strong_run(rs, yard),
                  describe_strong_run(rj, yard), describe_strong_run(rf, yard), sci(yard), sci(0.1 * yard));
  strong_verdict(f_follows, both_left, both_fail, facts, nl_text, c);
  return c;
}

// ------------------------------------------------------------------ function_points_similar

/// The Table 2 models without any complete Table 4 run.
std::vector<std::string> missing_function_models(const ReproductionResult& R) {
  std::vector<std::string> missing;
  for (const PaperTrimPoint& tp : R.paper.function_trim_points) {
    bool any = false;
    for (const ErrorTableRow& r : R.table4) {
      if (r.model_label == tp.model && complete_sum(r.comparison)) any = true;
    }
    if (!any) {
      const ErrorTableRow* r = find_row(R.table4, tp.model, "1");
      missing.push_back(fmt::format("{} ({}): {}", tp.model, point_text(tp), r ? r->message : "not run"));
    }
  }
  return missing;
}

/// Per deflection, the spread of the Table 4 models' J against the paper's.
struct SpreadCheck {
  bool similar = true;
  int evaluated = 0;
  std::vector<std::string> notes;
  nlohmann::json deflections = nlohmann::json::array();
};

void check_spread(const ReproductionResult& R, const std::string& d, SpreadCheck& s) {
  std::vector<double> ours, paper;
  std::vector<std::string> names;
  for (const PaperTrimPoint& tp : R.paper.function_trim_points) {
    const ErrorTableRow* r = find_row(R.table4, tp.model, d);
    const auto j = r ? complete_sum(r->comparison) : std::nullopt;
    if (j && *j > 0) {
      ours.push_back(*j);
      names.push_back(fmt::format("{} {}", tp.model, sci(*j)));
    }
    if (r && r->paper && r->paper->sum) paper.push_back(*r->paper->sum);
  }
  auto spread_of = [](const std::vector<double>& v) {
    return decades(*std::max_element(v.begin(), v.end()), *std::min_element(v.begin(), v.end()));
  };
  nlohmann::json e = {{"deflection", d}, {"ours", ours}, {"paper", paper}};
  const double spread_paper = paper.size() >= 2 ? spread_of(paper) : kNaN;
  e["paper_spread_decades"] = json_number_or_null(spread_paper);
  if (ours.size() >= 2) {
    ++s.evaluated;
    const double spread = spread_of(ours);
    const double allowed = std::max(1.0, std::isfinite(spread_paper) ? spread_paper : 1.0);
    e["spread_decades"] = spread;
    e["allowed_decades"] = allowed;
    s.notes.push_back(fmt::format("defl. {}: {} (spread {:.1f} decades; the paper's {} decades)", d, join(names, ", "),
                                  spread, format_or_na(spread_paper, "{:.1f}")));
    if (spread > allowed) s.similar = false;
  } else {
    e["spread_decades"] = nullptr;
  }
  s.deflections.push_back(e);
}

ClaimVerdict claim_points_similar(const ReproductionResult& R) {
  if (!R.options.selected("table4")) return not_evaluated("Table 4 was not run.");
  ClaimVerdict c;
  const std::vector<std::string> missing = missing_function_models(R);
  SpreadCheck s;
  for (const char* d : kTableDeflections) check_spread(R, d, s);
  c.evidence["deflections"] = s.deflections;
  c.evidence["missing_models"] = missing;
  c.evidence["criterion"] =
      "per deflection, the spread log10(max J / min J) over the models is at most max(1, the paper's own spread)";
  const std::string missing_text = missing.empty() ? "" : fmt::format(" Not available: {}.", join(missing, "; "));
  if (s.evaluated == 0) {
    c.verdict = ClaimOutcome::kNotEvaluated;
    c.reason = fmt::format("Fewer than two Function Substitution models ran.{}", missing_text);
  } else if (!s.similar) {
    c.verdict = ClaimOutcome::kDoesNotHold;
    c.reason = fmt::format("The errors differ by more than the paper's own spread: {}.{}", join(s.notes, "; "),
                           missing_text);
  } else if (missing.empty() && R.paper.function_trim_points.size() >= 3 && s.evaluated == 3) {
    c.verdict = ClaimOutcome::kHolds;
    c.reason = fmt::format("{}.", join(s.notes, "; "));
  } else {
    c.verdict = ClaimOutcome::kPartlyHolds;
    c.reason = fmt::format("The models that could be built give similar errors ({}), but not all Table 2 models "
                           "are available.{}", join(s.notes, "; "), missing_text);
  }
  return c;
}

// ------------------------------------------------------------------ retrim_slow

/// The first deflection-1 run (in key order) of model `label`.
const ReproductionRun* deflection1_run(const ReproductionResult& R, const std::string& label) {
  for (const auto& [key, r] : R.runs) {
    if (r.deflection == "1" && r.run.label == label) return &r;
  }
  return nullptr;
}

ClaimVerdict claim_retrim(const ReproductionResult& R) {
  const std::string& ms = R.options.models.state_transformation;
  const std::string& mj = R.options.models.jacobian;
  const ReproductionRun* rs = deflection1_run(R, ms);
  const ReproductionRun* rj = deflection1_run(R, mj);
  const FunctionModelRecord* fm = R.function_models.empty() ? nullptr : &R.function_models.front();
  if (rs == nullptr || rj == nullptr || !rs->run.simulated || !rj->run.simulated || fm == nullptr || !fm->built) {
    return not_evaluated("The deflection-1 runs of the re-trimming models or a Function Substitution model are missing.");
  }
  ClaimVerdict c;
  const long ns = rs->run.result.summary.rhs_evaluations;
  const long nj = rj->run.result.summary.rhs_evaluations;
  c.evidence = {{"state_trims_per_run", ns},
                {"jacobian_trims_per_run", nj},
                {"function_trims", 1},
                {"function_lps", fm->summary.lps},
                {"function_grid_points", fm->summary.points},
                {"note", "one trim per right-hand-side evaluation; wall times are in timing.json"}};
  c.verdict = ClaimOutcome::kPartlyHolds;
  c.reason = fmt::format(
      "The structural part holds: the {} and {} models re-trim (Newton on the exact AD Jacobian, warm-started) at "
      "every right-hand-side evaluation, {} and {} trims in one 60-s deflection-1 run, while Function Substitution "
      "trims once and solves {} linear programs ({} grid points) when it is built. 'Slow' is only relative: "
      "the paper's slowness came from its Matlab fminsearch re-trim; here a re-trimming run is slower than a "
      "nonlinear or Function Substitution run but takes milliseconds, and the one-off LP decomposition is the "
      "most expensive single item of the reproduction (the timing section gives this run's times; wall times are "
      "kept out of results.json, so this verdict rests on the counts).",
      ms, mj, ns, nj, fm->summary.lps, fm->summary.points);
  return c;
}

ClaimVerdict check_claim(const ReproductionResult& R, const std::string& id) {
  if (id == "inside_map_all_track") return claim_inside_map(R);
  if (id == "state_jacobian_close") return claim_state_jacobian(R);
  if (id == "strong_only_function") return claim_strong(R);
  if (id == "function_points_similar") return claim_points_similar(R);
  if (id == "retrim_slow") return claim_retrim(R);
  return not_evaluated(fmt::format("aerolpv has no check for the claim id '{}'", id));
}

}  // namespace

std::vector<ClaimVerdict> check_claims(const ReproductionResult& R) {
  std::vector<ClaimVerdict> out;
  for (const PaperClaim& pc : R.paper.claims) {
    ClaimVerdict v = check_claim(R, pc.id);
    v.id = pc.id;
    v.text = pc.text;
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace aerolpv::marcos_balas_2001
