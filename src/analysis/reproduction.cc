/// @file
/// The paper's experiments end to end (analysis/reproduction.h): job set-up,
/// parallel execution, error tables, figures and claim verdicts.

#include "aerolpv/core/stopwatch.h"
#include "aerolpv/analysis/reproduction.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/qlpv/function_substitution_model.h"
#include "aerolpv/qlpv/scheduling_grid.h"
#include "aerolpv/sim/signals.h"
#include "aerolpv/version.h"

namespace aerolpv {

namespace {

using units::kDegToRad;
using units::kRadToDeg;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool cancelled(const std::atomic<bool>* cancel) { return cancel != nullptr && cancel->load(); }

std::string deflection_tag(const std::string& defl) {
  if (defl == "strong" || defl == "figure1") return defl;
  return "defl" + defl;
}

/// Human name of a deflection: "deflection 1", "the strong doublet".
std::string deflection_name(const std::string& defl) {
  if (defl == "strong") return "the strong doublet";
  if (defl == "figure1") return "Fig. 1's step";
  return "deflection " + defl;
}

/// The paper's name of a Table 3 slot model.
constexpr std::array<const char*, 3> kSlotPaperModel = {"state", "jacobian", "function1"};
constexpr std::array<const char*, 3> kSlotTitle = {"State Transformation", "Jacobian", "Function Substitution"};

std::string point_text(const PaperTrimPoint& p) {
  return fmt::format("{:g} deg, {:g} m/s, {:g} m", p.alpha_deg, p.speed_m_s, p.altitude_m);
}

/// A model build shared by several runs (Function Substitution: the LP
/// decomposition is the expensive part; its derivatives are thread-safe).
struct Build {
  std::string key;
  std::string label;
  std::string model;
  PaperTrimPoint point;
  ModelFactoryOptions factory;
  AeroOptions aero;
  std::unique_ptr<DynamicModel> built;
  std::string error;
  double time_s = 0.0;
};

/// One simulation to run.
struct Job {
  std::string key;  // run key "<label>/<defl>"
  std::string label, model, deflection, file_tag;
  ModelFactoryOptions factory;
  AeroOptions aero;
  StateVectord x0 = StateVectord::Zero();
  InputVectord u0 = InputVectord::Zero();
  const InputSignals* signals = nullptr;
  std::string precondition_error;  // set: the job fails with this message
  int build = -1;                  // index into builds (shared model), or -1
  ModelRun result;
};

ModelRun failed_run(const Job& job, const std::string& message) {
  ModelRun r;
  r.label = job.label;
  r.model = job.model;
  r.status = std::string(kRunFailed);
  r.message = message;
  return r;
}

std::optional<double> complete_sum(const RunComparison& c) {
  if (!c.index || c.index->coverage < 1.0 - 1e-12 || !std::isfinite(c.index->sum)) return std::nullopt;
  return c.index->sum;
}

std::string sci(double v) { return format_or_na(v, "{:.2e}"); }

double decades(double a, double b) { return std::log10(a / b); }

const ErrorTableRow* find_row(const std::vector<ErrorTableRow>& rows, const std::string& label,
                              const std::string& defl) {
  for (const ErrorTableRow& r : rows) {
    if (r.model_label == label && r.deflection == defl) return &r;
  }
  return nullptr;
}

const FigureRecord* find_figure(const std::vector<FigureRecord>& figs, const std::string& id) {
  for (const FigureRecord& f : figs) {
    if (f.id == id) return &f;
  }
  return nullptr;
}

nlohmann::json row_evidence(const ErrorTableRow* r) {
  if (r == nullptr) return nullptr;
  nlohmann::json j;
  j["model"] = r->model_label;
  j["deflection"] = r->deflection;
  j["status"] = r->status;
  j["sum"] = r->comparison.index ? json_number_or_null(r->comparison.index->sum) : nlohmann::json(nullptr);
  j["coverage"] = r->comparison.index ? json_number_or_null(r->comparison.index->coverage) : nlohmann::json(nullptr);
  j["paper_sum"] = r->paper && r->paper->sum ? nlohmann::json(*r->paper->sum) : nlohmann::json(nullptr);
  return j;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

}  // namespace

// ------------------------------------------------------------------ options

std::vector<double> ReproductionOptions::default_map_alpha_rad() {
  std::vector<double> a = linspace_step(-2.0, 12.0, 0.1);
  for (double& v : a) v *= kDegToRad;
  return a;
}

std::vector<double> ReproductionOptions::default_map_speed_m_s() { return linspace_step(120.0, 300.0, 1.0); }

void ReproductionOptions::Validate() const {
  if (duration_s != 0.0) require_in_range("ReproductionOptions.duration_s", duration_s, 1e-3, 1e6, "s");
  require_in_range("ReproductionOptions.output_rate_hz", output_rate_hz, 1e-3, 1e4, "Hz");
  factory.Validate();
  error_index.Validate();
  for (size_t i = 0; i < models.size(); ++i) {
    if (models[i].empty()) throw InputError(fmt::format("ReproductionOptions.models[{}] is empty", i));
  }
  if (map_alpha_rad.empty() || map_speed_m_s.empty()) {
    throw InputError("ReproductionOptions: the trim map axes must not be empty");
  }
  require_finite("ReproductionOptions.map_altitude_m", map_altitude_m);
  for (const std::string& id : experiments) {
    if (std::find(kExperimentIds.begin(), kExperimentIds.end(), id) == kExperimentIds.end()) {
      throw InputError(fmt::format("unknown experiment '{}' (allowed: {})", id, fmt::join(kExperimentIds, ", ")));
    }
  }
  if (threads < 0 || threads > 1024) {
    throw InputError(fmt::format("ReproductionOptions.threads = {} is outside [0, 1024]", threads));
  }
  SimulationOptions s = sim;
  s.output_rate_hz = output_rate_hz;
  if (duration_s != 0.0) s.duration_s = duration_s;
  s.Validate();
}

bool ReproductionOptions::selected(std::string_view id) const {
  return experiments.empty() || std::find(experiments.begin(), experiments.end(), id) != experiments.end();
}

std::string_view to_string(ExperimentStatus status) { return enum_name(status); }

const ReproductionRun* ReproductionResult::run(const std::string& key) const {
  const auto it = runs.find(key);
  return it == runs.end() ? nullptr : &it->second;
}

// ------------------------------------------------------------------ claims

namespace {

/// J of "no response" for a deflection (the yardstick), NaN if unknown.
double still_sum(const ReproductionResult& R, const std::string& defl) {
  const auto it = R.responses.find(defl);
  if (it == R.responses.end() || !it->second.still.index) return kNaN;
  return it->second.still.index->sum;
}

ClaimVerdict claim_inside_map(const ReproductionResult& R) {
  ClaimVerdict c;
  if (!R.options.selected("table3")) {
    c.verdict = "not evaluated";
    c.reason = "Table 3 was not run.";
    return c;
  }
  std::vector<std::string> bad, good;
  nlohmann::json rows = nlohmann::json::array();
  double worst = 0.0;
  for (size_t s = 0; s < 3; ++s) {
    for (const char* d : {"1", "2", "3"}) {
      const ErrorTableRow* r = find_row(R.table3, R.options.models[s], d);
      nlohmann::json e = row_evidence(r);
      const std::string name = fmt::format("{} defl. {}", r ? r->model_label : R.options.models[s], d);
      const std::optional<double> j = r ? complete_sum(r->comparison) : std::nullopt;
      const double yard = still_sum(R, d);
      if (e.is_object()) e["still_sum"] = json_number_or_null(yard);
      rows.push_back(e);
      if (!j) {
        bad.push_back(fmt::format("{} has no complete run ({})", name, r ? r->message : "not run"));
        continue;
      }
      if (!std::isfinite(yard) || !(yard > 0)) {
        bad.push_back(fmt::format("{}: no nonlinear response to compare with", name));
        continue;
      }
      worst = std::max(worst, *j / yard);
      if (*j > 0.1 * yard) {
        bad.push_back(fmt::format("{}: J = {} is more than a tenth of the response's {}", name, sci(*j), sci(yard)));
      } else {
        good.push_back(name);
      }
    }
  }
  c.evidence["rows"] = rows;
  c.evidence["worst_ratio_to_response"] = worst;
  c.evidence["criterion"] =
      "every model completes deflections 1-3 with J <= 0.1 x J_still, the J of holding the trim state (the size of "
      "the nonlinear response)";
  // How far the runs left the acceptable map.
  std::vector<std::string> left;
  for (size_t s = 0; s < 2; ++s) {
    for (const char* d : {"1", "2", "3"}) {
      const ErrorTableRow* r = find_row(R.table3, R.options.models[s], d);
      const ReproductionRun* run = r ? R.run(r->run_key) : nullptr;
      if (run && run->run.simulated && run->run.result.summary.trim_failures > 0) {
        left.push_back(fmt::format("{} defl. {} from t = {} s ({} failed trims)", run->run.label, d,
                                   format_or_na(run->run.result.summary.first_trim_failure_time_s, "{:.2f}"),
                                   run->run.result.summary.trim_failures));
      }
    }
  }
  c.evidence["left_trim_map"] = left;
  std::string caveat;
  if (!left.empty()) {
    caveat = fmt::format(
        " Caveat: in this data set the deflections do not stay inside the acceptable trim map: at {:g} m/s the "
        "acceptable alpha band is only {}-{} deg (Fig. 2), and the re-trimming models meet trims outside the "
        "limits: {}. Those trims still converge (only a control limit is exceeded), so with the '{}' policy the "
        "models keep tracking.",
        R.fig2.band_speed_m_s, format_or_na(R.fig2.band_alpha_min_deg, "{:.1f}"),
        format_or_na(R.fig2.band_alpha_max_deg, "{:.1f}"), join(left, "; "), to_string(R.options.trim_failure_policy));
  }
  if (bad.empty()) {
    c.verdict = "holds";
    c.reason = fmt::format("All nine runs (3 models x deflections 1-3) complete with J at most {:.1e} of the "
                           "response's own J_still (criterion: 0.1).{}", worst, caveat);
  } else if (!good.empty()) {
    c.verdict = "partly holds";
    c.reason = fmt::format("{} of 9 runs track; not: {}.{}", good.size(), join(bad, "; "), caveat);
  } else {
    c.verdict = "does not hold";
    c.reason = fmt::format("No run tracks: {}.{}", join(bad, "; "), caveat);
  }
  return c;
}

ClaimVerdict claim_state_jacobian(const ReproductionResult& R) {
  ClaimVerdict c;
  if (!R.options.selected("table3")) {
    c.verdict = "not evaluated";
    c.reason = "Table 3 was not run.";
    return c;
  }
  const std::string& ms = R.options.models[0];
  const std::string& mj = R.options.models[1];
  const std::string& mf = R.options.models[2];
  std::vector<std::string> fails, notes;
  bool equal_ok = true, gap_ok = true, magnitude_ok = true;
  int equal_n = 0, gap_n = 0, mag_n = 0;
  nlohmann::json ev = nlohmann::json::array();
  for (const char* d : {"1", "2", "3"}) {
    const ErrorTableRow* rs = find_row(R.table3, ms, d);
    const ErrorTableRow* rj = find_row(R.table3, mj, d);
    const ErrorTableRow* rf = find_row(R.table3, mf, d);
    const auto js = rs ? complete_sum(rs->comparison) : std::nullopt;
    const auto jj = rj ? complete_sum(rj->comparison) : std::nullopt;
    const auto jf = rf ? complete_sum(rf->comparison) : std::nullopt;
    nlohmann::json e = {{"deflection", d}, {"state", row_evidence(rs)}, {"jacobian", row_evidence(rj)},
                        {"function", row_evidence(rf)}};
    // (a) nearly equal
    if (js && jj && *js > 0 && *jj > 0) {
      const double ratio = std::max(*js, *jj) / std::min(*js, *jj);
      e["state_jacobian_ratio"] = ratio;
      ++equal_n;
      if (ratio > 2.0) {
        equal_ok = false;
        fails.push_back(fmt::format("defl. {}: state {} and Jacobian {} differ by a factor {:.2f}", d, sci(*js),
                                    sci(*jj), ratio));
      }
    } else {
      equal_ok = false;
      fails.push_back(fmt::format("defl. {}: state or Jacobian has no complete run", d));
    }
    // (b) about two orders of magnitude closer than function substitution (defl 1 and 3)
    if (std::string(d) != "2") {
      if (js && jj && jf && *jf > 0) {
        const double gap = decades(*jf, std::max(*js, *jj));
        e["function_gap_decades"] = gap;
        ++gap_n;
        if (gap < 1.0 || gap > 3.0) {
          gap_ok = false;
          fails.push_back(fmt::format("defl. {}: function substitution is {:.1f} decades from state/Jacobian "
                                      "(claim: about 2)", d, gap));
        } else {
          notes.push_back(fmt::format("defl. {}: state {}, Jacobian {}, function {} ({:.1f} decades)", d, sci(*js),
                                      sci(*jj), sci(*jf), gap));
        }
      } else {
        gap_ok = false;
        fails.push_back(fmt::format("defl. {}: a model has no complete run", d));
      }
      // (c) magnitudes like the paper's (within a decade)
      for (const ErrorTableRow* r : {rs, rj, rf}) {
        const auto j = r ? complete_sum(r->comparison) : std::nullopt;
        if (!j || !r->paper || !r->paper->sum) {
          magnitude_ok = false;
          continue;
        }
        ++mag_n;
        const double dd = decades(*j, *r->paper->sum);
        if (std::abs(dd) > 1.0) {
          magnitude_ok = false;
          fails.push_back(fmt::format("{} defl. {}: J = {} vs the paper's {} ({:+.1f} decades)", r->model_label, d,
                                      sci(*j), sci(*r->paper->sum), dd));
        }
      }
    }
    ev.push_back(e);
  }
  c.evidence["deflections"] = ev;
  c.evidence["criteria"] = {
      {"nearly_equal", "state/Jacobian ratio <= 2 for deflections 1-3"},
      {"gap", "function substitution 1 to 3 decades above state/Jacobian for deflections 1 and 3"},
      {"magnitude", "each J within one decade of the paper's for deflections 1 and 3"}};
  c.evidence["nearly_equal"] = equal_ok && equal_n == 3;
  c.evidence["gap"] = gap_ok && gap_n == 2;
  c.evidence["magnitude"] = magnitude_ok && mag_n == 6;
  const int passed = int(equal_ok && equal_n == 3) + int(gap_ok && gap_n == 2) + int(magnitude_ok && mag_n == 6);
  const std::string detail = notes.empty() ? "" : " " + join(notes, "; ") + ".";
  if (passed == 3) {
    c.verdict = "holds";
    c.reason = fmt::format("State and Jacobian agree within a factor 2 for deflections 1-3, function "
                           "substitution is 1-3 decades less accurate for deflections 1 and 3, and every J is "
                           "within a decade of the paper's.{}", detail);
  } else if (passed > 0) {
    c.verdict = "partly holds";
    c.reason = fmt::format("{}.{}", join(fails, "; "), detail);
  } else {
    c.verdict = "does not hold";
    c.reason = fmt::format("{}.", join(fails, "; "));
  }
  return c;
}

ClaimVerdict claim_strong(const ReproductionResult& R) {
  ClaimVerdict c;
  const FigureRecord* fs = find_figure(R.figures, "fig4");
  const FigureRecord* fj = find_figure(R.figures, "fig6");
  const FigureRecord* ff = find_figure(R.figures, "fig8");
  if (fs == nullptr || fj == nullptr || ff == nullptr) {
    c.verdict = "not evaluated";
    c.reason = "Figs. 4, 6 and 8 (the strong doublet) were not all run.";
    return c;
  }
  auto run_of = [&](const FigureRecord* f) -> const ModelRun* {
    const ReproductionRun* r = f->series.size() > 1 ? R.run(f->series[1].second) : nullptr;
    return r ? &r->run : nullptr;
  };
  const ModelRun* rs = run_of(fs);
  const ModelRun* rj = run_of(fj);
  const ModelRun* rf = run_of(ff);
  const ReproductionRun* nl = fs->series.empty() ? nullptr : R.run(fs->series[0].second);
  auto j_of = [](const FigureRecord* f) -> double {
    return f->comparison.index ? f->comparison.index->sum : kNaN;
  };
  const double Js = j_of(fs), Jj = j_of(fj), Jf = j_of(ff);
  nlohmann::json ev;
  auto run_ev = [](const ModelRun* r, double J) {
    if (r == nullptr) return nlohmann::json(nullptr);
    nlohmann::json e = {{"model", r->label}, {"status", r->status}, {"J", json_number_or_null(J)}};
    e["trim_failures"] = r->simulated ? nlohmann::json(r->result.summary.trim_failures) : nlohmann::json(nullptr);
    e["first_trim_failure_time_s"] = r->simulated ? json_number_or_null(r->result.summary.first_trim_failure_time_s)
                                                  : nlohmann::json(nullptr);
    e["final_time_s"] = r->simulated ? json_number_or_null(r->result.summary.final_time_s) : nlohmann::json(nullptr);
    return e;
  };
  ev["state"] = run_ev(rs, Js);
  ev["jacobian"] = run_ev(rj, Jj);
  ev["function"] = run_ev(rf, Jf);
  // The nonlinear response: how far it goes.
  std::string nl_text;
  if (nl && nl->run.simulated && !nl->run.result.states.empty()) {
    double amin = 1e300, amax = -1e300, vmin = 1e300, vmax = -1e300, tmin = 1e300, tmax = -1e300;
    for (const StateVectord& x : nl->run.result.states) {
      amin = std::min(amin, x(StateIndex::kAlpha) * kRadToDeg);
      amax = std::max(amax, x(StateIndex::kAlpha) * kRadToDeg);
      vmin = std::min(vmin, x(StateIndex::kSpeed));
      vmax = std::max(vmax, x(StateIndex::kSpeed));
      tmin = std::min(tmin, x(StateIndex::kPitch) * kRadToDeg);
      tmax = std::max(tmax, x(StateIndex::kPitch) * kRadToDeg);
    }
    ev["nonlinear"] = {{"alpha_min_deg", amin}, {"alpha_max_deg", amax}, {"speed_min_m_s", vmin},
                       {"speed_max_m_s", vmax}, {"theta_min_deg", tmin}, {"theta_max_deg", tmax},
                       {"clamped_lookups", nl->run.result.summary.clamped_lookups}};
    nl_text = fmt::format(
        " The nonlinear response itself is violent here: alpha {:.1f} to {:.1f} deg, V {:.0f} to {:.0f} m/s, "
        "theta {:.1f} to {:.1f} deg, with {} table lookups beyond the aerodynamic data{}.",
        amin, amax, vmin, vmax, tmin, tmax, nl->run.result.summary.clamped_lookups,
        nl->run.result.summary.first_clamped_table.empty() ? ""
                                                           : " (first: " + nl->run.result.summary.first_clamped_table + ")");
  }
  const double yard = still_sum(R, "strong");
  ev["still_sum"] = json_number_or_null(yard);
  auto follows = [&](const ModelRun* r, double J) {
    return r && r->completed() && std::isfinite(J) && std::isfinite(yard) && J <= 0.1 * yard;
  };
  const bool f_follows = follows(rf, Jf);
  auto left_map = [](const ModelRun* r) { return r && r->simulated && r->result.summary.trim_failures > 0; };
  const bool both_left = left_map(rs) && left_map(rj);
  const bool both_fail = !follows(rs, Js) && !follows(rj, Jj);
  ev["function_follows"] = f_follows;
  ev["state_jacobian_left_trim_map"] = both_left;
  ev["state_jacobian_do_not_follow"] = both_fail;
  ev["criteria"] = {{"follows", "completes with J <= 0.1 x J_still, the J of holding the trim state"},
                    {"left_trim_map", "state and Jacobian both record failed trims"},
                    {"do_not_follow", "state and Jacobian each stop early, fail, or have J > 0.1 x J_still"}};
  c.evidence = ev;
  auto describe = [&](const ModelRun* r, double J) {
    if (r == nullptr) return std::string("not run");
    std::string s = fmt::format("{} {}", r->label, r->status);
    if (std::isfinite(J)) {
      s += fmt::format(", J = {}", sci(J));
      if (std::isfinite(yard) && yard > 0) s += fmt::format(" ({:.2f} of J_still)", J / yard);
    }
    if (r->simulated && r->result.summary.trim_failures > 0) {
      s += fmt::format(", first failed trim at t = {} s", format_or_na(r->result.summary.first_trim_failure_time_s, "{:.2f}"));
    }
    if (r->simulated && !r->completed()) s += fmt::format(", stopped at t = {:.2f} s", r->result.summary.final_time_s);
    if (!r->simulated) s += ": " + r->message;
    return s;
  };
  const std::string facts =
      fmt::format("{}; {}; {} (J_still of the response {}, so 'follows' needs J <= {}).", describe(rs, Js),
                  describe(rj, Jj), describe(rf, Jf), sci(yard), sci(0.1 * yard));
  if (f_follows && both_left && both_fail) {
    c.verdict = "holds";
    c.reason = fmt::format("Only function substitution follows the nonlinear response: {}{}", facts, nl_text);
  } else if (!f_follows) {
    c.verdict = "does not hold";
    c.reason = fmt::format(
        "{}unction substitution does not follow the nonlinear response{}: {}{} The "
        "Function Substitution model is exact only at its grid points and holds theta_eq fixed (its eq. 27-30 "
        "approximations lose accuracy for large pitch excursions), and outside its decomposition grid its "
        "coefficients are held; a response this large is beyond what any of the three models represents.",
        both_left ? "State and Jacobian do leave the trim map (failed trims), but f" : "F",
        both_fail ? " (nor do state and Jacobian)" : " (while state or Jacobian does)", facts, nl_text);
  } else {
    c.verdict = "partly holds";
    c.reason = fmt::format("Function substitution follows the nonlinear response, but {}: {}{}",
                           both_left ? "so do state and Jacobian (they do not diverge or fail)"
                                     : "state and Jacobian do not both leave the trim map",
                           facts, nl_text);
  }
  return c;
}

ClaimVerdict claim_points_similar(const ReproductionResult& R) {
  ClaimVerdict c;
  if (!R.options.selected("table4")) {
    c.verdict = "not evaluated";
    c.reason = "Table 4 was not run.";
    return c;
  }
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
  const size_t n_models = R.paper.function_trim_points.size();
  bool similar = true;
  int evaluated = 0;
  std::vector<std::string> notes;
  nlohmann::json ev = nlohmann::json::array();
  for (const char* d : {"1", "2", "3"}) {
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
    nlohmann::json e = {{"deflection", d}, {"ours", ours}, {"paper", paper}};
    const double spread_paper =
        paper.size() >= 2 ? decades(*std::max_element(paper.begin(), paper.end()), *std::min_element(paper.begin(), paper.end()))
                          : kNaN;
    e["paper_spread_decades"] = json_number_or_null(spread_paper);
    if (ours.size() >= 2) {
      ++evaluated;
      const double spread = decades(*std::max_element(ours.begin(), ours.end()), *std::min_element(ours.begin(), ours.end()));
      const double allowed = std::max(1.0, std::isfinite(spread_paper) ? spread_paper : 1.0);
      e["spread_decades"] = spread;
      e["allowed_decades"] = allowed;
      notes.push_back(fmt::format("defl. {}: {} (spread {:.1f} decades; the paper's {} decades)", d, join(names, ", "),
                                  spread, format_or_na(spread_paper, "{:.1f}")));
      if (spread > allowed) similar = false;
    } else {
      e["spread_decades"] = nullptr;
    }
    ev.push_back(e);
  }
  c.evidence["deflections"] = ev;
  c.evidence["missing_models"] = missing;
  c.evidence["criterion"] =
      "per deflection, the spread log10(max J / min J) over the models is at most max(1, the paper's own spread)";
  const std::string missing_text =
      missing.empty() ? "" : fmt::format(" Not available: {}.", join(missing, "; "));
  if (evaluated == 0) {
    c.verdict = "not evaluated";
    c.reason = fmt::format("Fewer than two Function Substitution models ran.{}", missing_text);
  } else if (!similar) {
    c.verdict = "does not hold";
    c.reason = fmt::format("The errors differ by more than the paper's own spread: {}.{}", join(notes, "; "),
                           missing_text);
  } else if (missing.empty() && n_models >= 3 && evaluated == 3) {
    c.verdict = "holds";
    c.reason = fmt::format("{}.", join(notes, "; "));
  } else {
    c.verdict = "partly holds";
    c.reason = fmt::format("The models that could be built give similar errors ({}), but not all Table 2 models "
                           "are available.{}", join(notes, "; "), missing_text);
  }
  return c;
}

ClaimVerdict claim_retrim(const ReproductionResult& R) {
  ClaimVerdict c;
  const std::string& ms = R.options.models[0];
  const std::string& mj = R.options.models[1];
  const ReproductionRun* rs = nullptr;
  const ReproductionRun* rj = nullptr;
  for (const auto& [key, r] : R.runs) {
    if (r.deflection == "1" && r.run.label == ms && rs == nullptr) rs = &r;
    if (r.deflection == "1" && r.run.label == mj && rj == nullptr) rj = &r;
  }
  const FunctionModelRecord* fm = R.function_models.empty() ? nullptr : &R.function_models.front();
  if (rs == nullptr || rj == nullptr || !rs->run.simulated || !rj->run.simulated || fm == nullptr || !fm->built) {
    c.verdict = "not evaluated";
    c.reason = "The deflection-1 runs of the re-trimming models or a Function Substitution model are missing.";
    return c;
  }
  const long ns = rs->run.result.summary.rhs_evaluations;
  const long nj = rj->run.result.summary.rhs_evaluations;
  c.evidence = {{"state_trims_per_run", ns},
                {"jacobian_trims_per_run", nj},
                {"function_trims", 1},
                {"function_lps", fm->summary.lps},
                {"function_grid_points", fm->summary.points},
                {"note", "one trim per right-hand-side evaluation; wall times are in timing.json"}};
  c.verdict = "partly holds";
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

}  // namespace

// ------------------------------------------------------------------ run

ReproductionResult run_reproduction(std::shared_ptr<const Aircraft> aircraft, const AeroOptions& aero,
                                    const PaperData& paper, const ReproductionOptions& options) {
  if (!aircraft) throw InputError("run_reproduction: the aircraft is null");
  options.Validate();
  const auto t_start = std::chrono::steady_clock::now();
  const std::atomic<bool>* cancel = options.cancel;

  ReproductionResult R;
  R.paper = paper;
  R.options = options;
  R.options.cancel = nullptr;
  R.sim = options.sim;
  R.sim.duration_s = options.duration_s != 0.0 ? options.duration_s : paper.duration_s;
  R.sim.output_rate_hz = options.output_rate_hz;
  R.sim.Validate();
  R.aircraft_name = aircraft->params.name;
  R.mass_kg = aircraft->params.mass_kg;
  R.iyy_kg_m2 = aircraft->params.iyy_kg_m2;
  R.xcg_mac = aircraft->params.xcg_mac;
  R.aero = aero;  // the paper's reduced model by default; Fig. 1 runs both
  const int threads = options.threads > 0 ? options.threads : std::max(1, omp_get_max_threads());
  R.threads = threads;

  const bool sel_fig1 = options.selected("fig1");
  const bool sel_fig2 = options.selected("fig2");
  const bool sel_t3 = options.selected("table3");
  const bool sel_t4 = options.selected("table4");

  // Inputs of every deflection, parsed once.
  std::map<std::string, InputSignals> signals;
  std::map<std::string, std::string> signal_errors;
  std::vector<PaperDeflection> all_defl = paper.deflections;
  all_defl.push_back(paper.figure1);
  for (const PaperDeflection& d : all_defl) {
    try {
      signals[d.id] = parse_input_specs(d.inputs, ".");
    } catch (const std::exception& e) {
      signal_errors[d.id] = fmt::format("the inputs of {} do not parse: {}", deflection_name(d.id), e.what());
    }
  }

  // The paper's trim point.
  const PaperTrimPoint& tp = paper.trim_point;
  try {
    R.trim = trim_level_flight(*aircraft, R.aero, tp.alpha_deg * kDegToRad, tp.speed_m_s, tp.altitude_m);
    if (!R.trim.converged) R.trim_error = "the trim at the paper's point did not converge: " + R.trim.message;
  } catch (const std::exception& e) {
    R.trim_error = fmt::format("the trim at the paper's point ({}) failed: {}", point_text(tp), e.what());
  }

  ModelFactoryOptions base_factory = options.factory;
  base_factory.trim_failure_policy = options.trim_failure_policy;
  base_factory.trim_alpha_rad = tp.alpha_deg * kDegToRad;
  base_factory.trim_speed_m_s = tp.speed_m_s;
  base_factory.trim_altitude_m = tp.altitude_m;

  // ---------------------------------------------------------------- jobs
  std::vector<Build> builds;
  std::vector<Job> jobs;
  std::map<std::string, std::string> canonical_to_key;  // dedupe identical runs

  auto build_index = [&](const std::string& model, const PaperTrimPoint& point, const std::string& label,
                         const ModelFactoryOptions& factory) -> int {
    const std::string key = fmt::format("{}@{:.9g}/{:.9g}/{:.9g}", model, point.alpha_deg, point.speed_m_s,
                                        point.altitude_m);
    for (size_t i = 0; i < builds.size(); ++i) {
      if (builds[i].key == key) return static_cast<int>(i);
    }
    Build b;
    b.key = key;
    b.label = label;
    b.model = model;
    b.point = point;
    b.factory = factory;
    b.aero = R.aero;
    builds.push_back(std::move(b));
    return static_cast<int>(builds.size() - 1);
  };

  // Adds a run from the paper's trim; returns its key.
  auto add_job = [&](const std::string& label, const std::string& model, const std::string& defl,
                     const PaperTrimPoint& model_point) -> std::string {
    ModelFactoryOptions f = base_factory;
    f.trim_alpha_rad = model_point.alpha_deg * kDegToRad;
    f.trim_speed_m_s = model_point.speed_m_s;
    f.trim_altitude_m = model_point.altitude_m;
    const bool shared = model == "function";
    int b = -1;
    std::string canonical = model + "|" + defl;
    if (shared) {
      b = build_index(model, model_point, label, f);
      canonical = builds[static_cast<size_t>(b)].key + "|" + defl;
    }
    if (const auto it = canonical_to_key.find(canonical); it != canonical_to_key.end()) return it->second;
    Job j;
    j.label = label;
    j.model = model;
    j.deflection = defl;
    j.key = label + "/" + defl;
    j.file_tag = label + "_" + deflection_tag(defl);
    j.factory = f;
    j.aero = R.aero;
    j.build = b;
    if (!R.trim_error.empty()) {
      j.precondition_error = "no start state: " + R.trim_error;
    } else {
      j.x0 = R.trim.state.to_vector();
      j.u0 = R.trim.controls.to_vector();
    }
    if (const auto e = signal_errors.find(defl); e != signal_errors.end()) {
      j.precondition_error = e->second;
    } else if (const auto s = signals.find(defl); s != signals.end()) {
      j.signals = &s->second;
    } else {
      j.precondition_error = fmt::format("the paper data has no deflection '{}'", defl);
    }
    canonical_to_key[canonical] = j.key;
    jobs.push_back(std::move(j));
    return jobs.back().key;
  };

  // Nonlinear references.
  std::map<std::string, std::string> nl_key;
  auto need_nl = [&](const std::string& defl) {
    if (!nl_key.count(defl)) nl_key[defl] = add_job("nonlinear", "nonlinear", defl, tp);
    return nl_key[defl];
  };

  // Figures 3-8 and Table 3.
  std::array<std::map<std::string, std::string>, 3> slot_key;
  for (size_t s = 0; s < 3; ++s) {
    const std::string& m = options.models[s];
    std::vector<std::string> defls;
    if (sel_t3) defls = {"1", "2", "3"};
    if (options.selected(fmt::format("fig{}", 3 + 2 * s)) && std::find(defls.begin(), defls.end(), "1") == defls.end()) {
      defls.push_back("1");
    }
    if (options.selected(fmt::format("fig{}", 4 + 2 * s))) defls.push_back("strong");
    for (const std::string& d : defls) {
      need_nl(d);
      slot_key[s][d] = add_job(m, m, d, tp);
    }
  }
  // Table 4.
  std::map<std::string, std::map<std::string, std::string>> t4_key;
  if (sel_t4) {
    for (const PaperTrimPoint& p : paper.function_trim_points) {
      for (const char* d : {"1", "2", "3"}) {
        need_nl(d);
        t4_key[p.model][d] = add_job(p.model, "function", d, p);
      }
      // Table 2 trims: does each point trim acceptably here?
      try {
        R.table2_trims.push_back(
            trim_level_flight(*aircraft, R.aero, p.alpha_deg * kDegToRad, p.speed_m_s, p.altitude_m));
      } catch (const std::exception& e) {
        TrimResult t;
        t.message = e.what();
        t.state.alpha_rad = p.alpha_deg * kDegToRad;
        t.state.speed_m_s = p.speed_m_s;
        t.state.altitude_m = p.altitude_m;
        t.controls = Input{kNaN, kNaN, kNaN};
        R.table2_trims.push_back(t);
      }
    }
  }
  // Fig. 1: each aero model from its own conventional trim.
  if (sel_fig1) {
    for (const bool complete : {false, true}) {
      Job j;
      j.label = complete ? "complete" : "reduced";
      j.model = "nonlinear";
      j.deflection = "figure1";
      j.key = std::string("fig1_") + j.label + "/figure1";
      j.file_tag = std::string("fig1_") + j.label;
      j.factory = base_factory;
      j.aero = R.aero;
      j.aero.model = complete ? AeroModelKind::kComplete : AeroModelKind::kReduced;
      TrimResult& t = complete ? R.fig1.complete_trim : R.fig1.reduced_trim;
      try {
        t = trim_conventional(*aircraft, j.aero, tp.speed_m_s, tp.altitude_m, 0.0, FixedEffector::kElevator, 0.0);
        if (!t.converged) {
          j.precondition_error = fmt::format("the conventional trim of the {} model did not converge: {}", j.label,
                                             t.message);
        }
        j.x0 = t.state.to_vector();
        j.u0 = t.controls.to_vector();
      } catch (const std::exception& e) {
        j.precondition_error = fmt::format("the conventional trim of the {} model failed: {}", j.label, e.what());
      }
      if (const auto e = signal_errors.find("figure1"); e != signal_errors.end()) {
        j.precondition_error = e->second;
      } else {
        j.signals = &signals.at("figure1");
      }
      (complete ? R.fig1.complete_key : R.fig1.reduced_key) = j.key;
      jobs.push_back(std::move(j));
    }
  }

  // ---------------------------------------------------------------- phase A: trim map
  if (sel_fig2) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
      TrimMapOptions mo;
      mo.alpha_rad = options.map_alpha_rad;
      mo.speed_m_s = options.map_speed_m_s;
      mo.altitude_m = {options.map_altitude_m};
      mo.threads = threads;
      mo.cancel = cancel;
      R.fig2.map = compute_trim_map(*aircraft, R.aero, mo);
      R.fig2.computed = !R.fig2.map.cancelled;
    } catch (const std::exception& e) {
      R.fig2.computed = false;
      R.fig2.map.message = e.what();
    }
    R.trim_map_time_s = seconds_since(t0);
  }

  // ---------------------------------------------------------------- phase B: builds and independent runs
  {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<int> tasks;  // >= 0: build index; < 0: -(job index) - 1
    for (size_t i = 0; i < builds.size(); ++i) tasks.push_back(static_cast<int>(i));
    for (size_t i = 0; i < jobs.size(); ++i) {
      if (jobs[i].build < 0) tasks.push_back(-static_cast<int>(i) - 1);
    }
    const int n = static_cast<int>(tasks.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int k = 0; k < n; ++k) {
      if (cancelled(cancel)) continue;
      const int t = tasks[static_cast<size_t>(k)];
      if (t >= 0) {
        Build& b = builds[static_cast<size_t>(t)];
        const auto tb = std::chrono::steady_clock::now();
        try {
          b.built = make_model(b.model, aircraft, b.aero, b.factory);
        } catch (const std::exception& e) {
          b.error = fmt::format("building model '{}' at {} failed: {}", b.model, point_text(b.point), e.what());
        }
        b.time_s = seconds_since(tb);
      } else {
        Job& j = jobs[static_cast<size_t>(-t - 1)];
        if (!j.precondition_error.empty()) {
          j.result = failed_run(j, j.precondition_error);
        } else {
          j.result = run_model(j.label, j.model, aircraft, j.aero, j.factory, j.x0, j.u0, *j.signals, R.sim, cancel);
        }
      }
    }
    R.builds_time_s = seconds_since(t0);
  }

  // ---------------------------------------------------------------- phase C: runs of shared models
  {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<size_t> shared;
    for (size_t i = 0; i < jobs.size(); ++i) {
      if (jobs[i].build >= 0) shared.push_back(i);
    }
    const int n = static_cast<int>(shared.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int k = 0; k < n; ++k) {
      if (cancelled(cancel)) continue;
      Job& j = jobs[shared[static_cast<size_t>(k)]];
      const Build& b = builds[static_cast<size_t>(j.build)];
      if (!j.precondition_error.empty()) {
        j.result = failed_run(j, j.precondition_error);
      } else if (!b.built) {
        j.result = failed_run(j, b.error);
        j.result.status = std::string(kBuildFailed);
      } else {
        j.result = run_built_model(j.label, j.model, *b.built, j.x0, j.u0, *j.signals, R.sim, cancel);
        j.result.build_time_s = 0.0;
      }
    }
    R.shared_runs_time_s = seconds_since(t0);
  }
  if (cancelled(cancel)) {
    R.cancelled = true;
    R.wall_time_s = seconds_since(t_start);
    return R;
  }

  // ---------------------------------------------------------------- phase D: analysis
  const auto t_analysis = std::chrono::steady_clock::now();
  for (Job& j : jobs) {
    ReproductionRun r;
    r.key = j.key;
    r.file_tag = j.file_tag;
    r.deflection = j.deflection;
    r.aero = j.aero;
    r.run = std::move(j.result);
    R.runs[j.key] = std::move(r);
  }
  for (Build& b : builds) {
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
    R.function_models.push_back(std::move(m));
  }

  for (const auto& [defl, key] : nl_key) {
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
      rr.still = compare_runs(ref->run, still, options.error_index);
      auto lo = [](double& v, double y) { v = std::isfinite(v) ? std::min(v, y) : y; };
      auto hi = [](double& v, double y) { v = std::isfinite(v) ? std::max(v, y) : y; };
      for (const StateVectord& x : ref->run.result.states) {
        lo(rr.alpha_min_deg, x(StateIndex::kAlpha) * kRadToDeg);
        hi(rr.alpha_max_deg, x(StateIndex::kAlpha) * kRadToDeg);
        lo(rr.theta_min_deg, x(StateIndex::kPitch) * kRadToDeg);
        hi(rr.theta_max_deg, x(StateIndex::kPitch) * kRadToDeg);
        lo(rr.speed_min_m_s, x(StateIndex::kSpeed));
        hi(rr.speed_max_m_s, x(StateIndex::kSpeed));
        lo(rr.altitude_min_m, x(StateIndex::kAltitude));
        hi(rr.altitude_max_m, x(StateIndex::kAltitude));
      }
    } else {
      rr.still.message = ref ? ref->run.message : "not run";
    }
    R.responses[defl] = rr;
  }

  auto comparison_of = [&](const std::string& defl, const std::string& key) {
    const ReproductionRun* ref = R.run(nl_key.count(defl) ? nl_key.at(defl) : "");
    const ReproductionRun* other = R.run(key);
    RunComparison c;
    if (ref == nullptr || other == nullptr) {
      c.message = "not run";
      return c;
    }
    return compare_runs(ref->run, other->run, options.error_index);
  };
  auto make_row = [&](const std::string& label, const std::string& paper_model, const std::string& defl,
                      const std::string& key) {
    ErrorTableRow row;
    row.model_label = label;
    row.paper_model = paper_model;
    row.deflection = defl;
    row.run_key = key;
    const ReproductionRun* run = R.run(key);
    row.status = run ? run->run.status : "skipped";
    row.comparison = comparison_of(defl, key);
    row.message = run && !run->run.completed() ? run->run.message : row.comparison.message;
    if (const PaperTable3Row* p = paper.table3_row(paper_model, defl)) row.paper = *p;
    return row;
  };
  if (sel_t3) {
    for (size_t s = 0; s < 3; ++s) {
      for (const char* d : {"1", "2", "3"}) {
        R.table3.push_back(make_row(options.models[s], kSlotPaperModel[s], d, slot_key[s][d]));
      }
    }
  }
  if (sel_t4) {
    for (const PaperTrimPoint& p : paper.function_trim_points) {
      for (const char* d : {"1", "2", "3"}) R.table4.push_back(make_row(p.model, p.model, d, t4_key[p.model][d]));
    }
  }

  // Figures.
  auto input_events = [&](const std::string& defl) {
    std::vector<FigureEvent> ev;
    if (const auto s = signals.find(defl); s != signals.end()) {
      for (double t : s->second.discontinuities(0.0, R.sim.duration_s)) ev.push_back({t, "input", "input change"});
    }
    return ev;
  };
  auto run_events = [&](const std::string& key, std::vector<FigureEvent>& ev) {
    const ReproductionRun* r = R.run(key);
    if (r == nullptr || !r->run.simulated) return;
    const SimulationSummary& s = r->run.result.summary;
    if (s.trim_failures > 0 && std::isfinite(s.first_trim_failure_time_s)) {
      ev.push_back({s.first_trim_failure_time_s, "trim_failure",
                    fmt::format("{}: first failed trim ({} in all)", r->run.label, s.trim_failures)});
    }
    if (!s.completed()) ev.push_back({s.final_time_s, "stopped", fmt::format("{} stopped", r->run.label)});
  };
  if (sel_fig1) {
    FigureRecord f;
    f.id = "fig1";
    f.title = fmt::format("Fig. 1: {} (each model from its conventional trim at {:g} m/s, {:g} m, elevator 0)",
                          paper.figure1.label, tp.speed_m_s, tp.altitude_m);
    f.file = "figures/fig1_aero_models.png";
    f.model_label = "complete";
    f.deflection = "figure1";
    f.series = {{"reduced (paper eqs. 23-26)", R.fig1.reduced_key}, {"complete (Hanke build-up)", R.fig1.complete_key}};
    f.events = input_events("figure1");
    const ReproductionRun* rr = R.run(R.fig1.reduced_key);
    const ReproductionRun* rc = R.run(R.fig1.complete_key);
    if (rr && rc && rr->run.simulated && rc->run.simulated && !rr->run.result.states.empty() &&
        !rc->run.result.states.empty()) {
      ModelRun shifted = rc->run;
      const StateVectord offset = rr->run.result.states.front() - rc->run.result.states.front();
      for (StateVectord& x : shifted.result.states) x += offset;
      R.fig1.shifted = compare_runs(rr->run, shifted, options.error_index);
      auto peaks = [](const ModelRun& r) {
        std::array<double, 5> p{};
        const StateVectord& x0 = r.result.states.front();
        for (const StateVectord& x : r.result.states) {
          const StateVectord d = (x - x0).cwiseAbs();
          p[0] = std::max(p[0], d(StateIndex::kAlpha) * kRadToDeg);
          p[1] = std::max(p[1], d(StateIndex::kPitchRate) * kRadToDeg);
          p[2] = std::max(p[2], d(StateIndex::kSpeed));
          p[3] = std::max(p[3], d(StateIndex::kPitch) * kRadToDeg);
          p[4] = std::max(p[4], d(StateIndex::kAltitude));
        }
        return p;
      };
      R.fig1.reduced_peak = peaks(rr->run);
      R.fig1.complete_peak = peaks(rc->run);
    } else {
      R.fig1.shifted.message = "a run of Fig. 1 is missing";
    }
    f.comparison = R.fig1.shifted;
    run_events(R.fig1.reduced_key, f.events);
    run_events(R.fig1.complete_key, f.events);
    R.figures.push_back(std::move(f));
  }
  if (sel_fig2) {
    FigureRecord f;
    f.id = "fig2";
    f.title = fmt::format("Fig. 2: acceptable trim map at {:g} m (paper trim mode, alpha x V)", options.map_altitude_m);
    f.file = "figures/fig2_trim_map.png";
    f.deflection = "";
    R.figures.push_back(std::move(f));
    if (R.fig2.computed) {
      const TrimMapResult& m = R.fig2.map;
      R.fig2.paper_point_reason =
          std::string(to_string(m.nearest(tp.alpha_deg * kDegToRad, tp.speed_m_s, m.altitude_m.front()).reason));
      size_t iv = 0;
      for (size_t i = 0; i < m.speed_m_s.size(); ++i) {
        if (std::abs(m.speed_m_s[i] - tp.speed_m_s) < std::abs(m.speed_m_s[iv] - tp.speed_m_s)) iv = i;
      }
      R.fig2.band_speed_m_s = m.speed_m_s[iv];
      R.fig2.band_alpha_min_deg = R.fig2.band_alpha_max_deg = kNaN;
      R.fig2.alpha_min_deg = R.fig2.alpha_max_deg = R.fig2.speed_min_m_s = R.fig2.speed_max_m_s = kNaN;
      for (size_t v = 0; v < m.speed_m_s.size(); ++v) {
        for (size_t a = 0; a < m.alpha_rad.size(); ++a) {
          if (!m.at(a, v, 0).acceptable) continue;
          const double ad = m.alpha_rad[a] * kRadToDeg;
          auto lo = [](double& x, double y) { x = std::isfinite(x) ? std::min(x, y) : y; };
          auto hi = [](double& x, double y) { x = std::isfinite(x) ? std::max(x, y) : y; };
          lo(R.fig2.alpha_min_deg, ad);
          hi(R.fig2.alpha_max_deg, ad);
          lo(R.fig2.speed_min_m_s, m.speed_m_s[v]);
          hi(R.fig2.speed_max_m_s, m.speed_m_s[v]);
          if (v == iv) {
            lo(R.fig2.band_alpha_min_deg, ad);
            hi(R.fig2.band_alpha_max_deg, ad);
          }
        }
      }
    }
  }
  for (size_t s = 0; s < 3; ++s) {
    for (const char* d : {"1", "strong"}) {
      const int number = static_cast<int>(3 + 2 * s + (std::string(d) == "strong" ? 1 : 0));
      const std::string id = fmt::format("fig{}", number);
      if (!options.selected(id)) continue;
      FigureRecord f;
      f.id = id;
      f.model_label = options.models[s];
      f.deflection = d;
      const std::string defl_label =
          signals.count(d) ? paper.deflection(d).label : std::string(d);
      f.title = fmt::format("Fig. {}: nonlinear vs {} ({}), {}: {}", number, kSlotTitle[s], options.models[s],
                            deflection_name(d), defl_label);
      f.file = fmt::format("figures/{}_{}_{}.png", id, options.models[s], deflection_tag(d));
      f.series = {{"nonlinear", nl_key[d]}, {options.models[s], slot_key[s][d]}};
      f.comparison = comparison_of(d, slot_key[s][d]);
      f.events = input_events(d);
      run_events(slot_key[s][d], f.events);
      R.figures.push_back(std::move(f));
    }
  }

  // Experiment records.
  for (std::string_view id_view : kExperimentIds) {
    const std::string id(id_view);
    ExperimentRecord e;
    e.id = id;
    if (!options.selected(id)) {
      e.status = ExperimentStatus::kSkipped;
      e.message = "not selected";
      e.title = id;
      R.experiments.push_back(e);
      continue;
    }
    if (id == "fig1") {
      e.title = "Fig. 1: complete vs reduced aerodynamic model";
      const ReproductionRun* rr = R.run(R.fig1.reduced_key);
      const ReproductionRun* rc = R.run(R.fig1.complete_key);
      const bool ok_runs = rr && rc && rr->run.completed() && rc->run.completed();
      const bool ok_trims = R.fig1.reduced_trim.acceptable && R.fig1.complete_trim.acceptable;
      e.status = ok_runs ? (ok_trims ? ExperimentStatus::kOk : ExperimentStatus::kPartial)
                         : (rr && rc && rr->run.simulated && rc->run.simulated ? ExperimentStatus::kPartial
                                                                                : ExperimentStatus::kFailed);
      std::vector<std::string> parts;
      for (const ReproductionRun* r : {rr, rc}) {
        if (r && !r->run.completed()) parts.push_back(r->run.label + ": " + r->run.message);
      }
      e.message = parts.empty()
                      ? fmt::format("conventional trims: reduced alpha {} deg, complete alpha {} deg; both runs completed; "
                                    "J (complete, shifted to the reduced trim, vs reduced) = {}",
                                    format_or_na(R.fig1.reduced_trim.state.alpha_rad * kRadToDeg, "{:.3f}"),
                                    format_or_na(R.fig1.complete_trim.state.alpha_rad * kRadToDeg, "{:.3f}"),
                                    R.fig1.shifted.index ? sci(R.fig1.shifted.index->sum) : "n/a")
                      : join(parts, "; ");
      if (rr) e.wall_time_s += rr->run.build_time_s + rr->run.simulate_time_s;
      if (rc) e.wall_time_s += rc->run.build_time_s + rc->run.simulate_time_s;
    } else if (id == "fig2") {
      e.title = "Fig. 2: trim map";
      e.wall_time_s = R.trim_map_time_s;
      if (R.fig2.computed) {
        e.status = ExperimentStatus::kOk;
        e.message = fmt::format("{} of {} points acceptable ({:.2f} %); the paper's trim point is '{}'",
                                R.fig2.map.acceptable, R.fig2.map.points.size(),
                                100.0 * R.fig2.map.acceptable_fraction(), R.fig2.paper_point_reason);
      } else {
        e.status = ExperimentStatus::kFailed;
        e.message = "the trim map could not be computed: " + R.fig2.map.message;
      }
    } else if (id.rfind("fig", 0) == 0) {
      const FigureRecord* f = find_figure(R.figures, id);
      e.title = f ? f->title : id;
      const ReproductionRun* ref = f ? R.run(f->series[0].second) : nullptr;
      const ReproductionRun* q = f ? R.run(f->series[1].second) : nullptr;
      if (ref) e.wall_time_s += ref->run.simulate_time_s;
      if (q) e.wall_time_s += q->run.build_time_s + q->run.simulate_time_s;
      if (!ref || !q || !ref->run.completed() || !q->run.simulated) {
        e.status = ExperimentStatus::kFailed;
        e.message = !ref ? "not run" : !ref->run.completed() ? "nonlinear: " + ref->run.message
                                                             : (q ? q->run.model + ": " + q->run.message : "not run");
      } else if (!q->run.completed()) {
        e.status = ExperimentStatus::kPartial;
        e.message = fmt::format("{} ended early: {}; J over the {:.1f} % it covered = {}", q->run.label,
                                q->run.message, f->comparison.index ? 100.0 * f->comparison.index->coverage : 0.0,
                                f->comparison.index ? sci(f->comparison.index->sum) : "n/a");
      } else {
        e.status = ExperimentStatus::kOk;
        e.message = fmt::format("J = {}{}", f->comparison.index ? sci(f->comparison.index->sum) : "n/a",
                                q->run.result.summary.trim_failures > 0
                                    ? fmt::format("; {} failed trims from t = {} s (continued with the unacceptable trims)",
                                                  q->run.result.summary.trim_failures,
                                                  format_or_na(q->run.result.summary.first_trim_failure_time_s, "{:.2f}"))
                                    : "");
      }
    } else {
      const std::vector<ErrorTableRow>& rows = id == "table3" ? R.table3 : R.table4;
      e.title = id == "table3" ? "Table 3: error index of the three quasi-LPV models"
                               : "Table 4: Function Substitution at the three Table 2 trim points";
      int full = 0, some = 0;
      std::vector<std::string> problems;
      std::set<std::string> seen;
      for (const ErrorTableRow& r : rows) {
        if (complete_sum(r.comparison)) {
          ++full;
        } else {
          if (r.comparison.index) ++some;
          const std::string p = fmt::format("{} defl. {}: {}", r.model_label, r.deflection, r.message);
          if (seen.insert(r.model_label + r.message).second) problems.push_back(p);
        }
        if (const ReproductionRun* run = R.run(r.run_key)) {
          e.wall_time_s += run->run.simulate_time_s;
        }
      }
      e.status = full == static_cast<int>(rows.size()) ? ExperimentStatus::kOk
                 : full + some > 0                     ? ExperimentStatus::kPartial
                                                       : ExperimentStatus::kFailed;
      e.message = fmt::format("{} of {} rows complete{}{}", full, rows.size(), problems.empty() ? "" : "; ",
                              join(problems, "; "));
    }
    R.experiments.push_back(e);
  }

  // Claims.
  for (const PaperClaim& pc : paper.claims) {
    ClaimVerdict v;
    if (pc.id == "inside_map_all_track") v = claim_inside_map(R);
    else if (pc.id == "state_jacobian_close") v = claim_state_jacobian(R);
    else if (pc.id == "strong_only_function") v = claim_strong(R);
    else if (pc.id == "function_points_similar") v = claim_points_similar(R);
    else if (pc.id == "retrim_slow") v = claim_retrim(R);
    else {
      v.verdict = "not evaluated";
      v.reason = fmt::format("aerolpv has no check for the claim id '{}'", pc.id);
    }
    v.id = pc.id;
    v.text = pc.text;
    R.claims.push_back(std::move(v));
  }
  R.analysis_time_s = seconds_since(t_analysis);
  R.wall_time_s = seconds_since(t_start);
  return R;
}

// ------------------------------------------------------------------ JSON

namespace {

nlohmann::json comparison_row_json(const ErrorTableRow& r) {
  nlohmann::json j;
  j["model"] = r.model_label;
  j["paper_model"] = r.paper_model;
  j["deflection"] = r.deflection;
  j["run"] = r.run_key.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.run_key);
  j["status"] = r.status;
  j["message"] = r.message;
  j["ours"] = r.comparison.to_json();
  if (r.paper) {
    nlohmann::json p;
    for (size_t i = 0; i < 5; ++i) p[fmt::format("J{}", i + 1)] = r.paper->j[i] ? nlohmann::json(*r.paper->j[i]) : nlohmann::json(nullptr);
    p["sum"] = r.paper->sum ? nlohmann::json(*r.paper->sum) : nlohmann::json(nullptr);
    j["paper"] = p;
    const auto ours = complete_sum(r.comparison);
    j["sum_decades_vs_paper"] =
        ours && r.paper->sum && *ours > 0 ? json_number_or_null(std::log10(*ours / *r.paper->sum)) : nlohmann::json(nullptr);
  } else {
    j["paper"] = nullptr;
    j["sum_decades_vs_paper"] = nullptr;
  }
  return j;
}

nlohmann::json strip_times(nlohmann::json j) {
  j.erase("setup_time_s");
  j.erase("solve_time_s");
  j.erase("wall_time_s");
  return j;
}

nlohmann::json peaks_json(const std::array<double, 5>& p) {
  return {{"alpha_deg", json_number_or_null(p[0])}, {"q_deg_s", json_number_or_null(p[1])},
          {"speed_m_s", json_number_or_null(p[2])}, {"theta_deg", json_number_or_null(p[3])},
          {"altitude_m", json_number_or_null(p[4])}};
}

}  // namespace

nlohmann::json ReproductionResult::results_json() const {
  nlohmann::json j;
  j["schema"] = "aerolpv-reproduction-1";
  j["aerolpv_version"] = std::string(kVersion);
  j["paper"] = {{"source", paper.source},
                {"files", {paper.table3_file, paper.experiments_file}},
                {"trim_point", {{"alpha_deg", paper.trim_point.alpha_deg}, {"speed_m_s", paper.trim_point.speed_m_s},
                                {"altitude_m", paper.trim_point.altitude_m}}},
                {"duration_s", paper.duration_s}};
  nlohmann::json defl = nlohmann::json::array();
  for (const PaperDeflection& d : paper.deflections) defl.push_back({{"id", d.id}, {"label", d.label}, {"inputs", d.inputs}});
  defl.push_back({{"id", paper.figure1.id}, {"label", paper.figure1.label}, {"inputs", paper.figure1.inputs}});
  j["paper"]["deflections"] = defl;

  nlohmann::json cfg;
  cfg["aircraft"] = {{"name", aircraft_name}, {"mass_kg", mass_kg}, {"iyy_kg_m2", iyy_kg_m2}, {"xcg_mac", xcg_mac}};
  cfg["aero"] = {{"model", std::string(to_string(aero.model))},
                 {"drag_correction", aero.cruise_drag_correction},
                 {"cm_correction", aero.cm_mach_correction}};
  cfg["simulation"] = {{"integrator", std::string(to_string(sim.integrator))},
                       {"duration_s", sim.duration_s},
                       {"output_rate_hz", sim.output_rate_hz},
                       {"samples", static_cast<long>(std::llround(sim.duration_s * sim.output_rate_hz)) + 1},
                       {"rtol", sim.rtol},
                       {"atol", sim.atol},
                       {"max_step_s", sim.max_step_s},
                       {"fixed_step_s", sim.fixed_step_s}};
  cfg["error_index"] = {{"quadrature", "composite trapezoidal rule on the output samples"},
                        {"theta_floor_deg", options.error_index.theta_floor_rad * kRadToDeg},
                        {"altitude_floor_m", options.error_index.altitude_floor_m},
                        {"speed_floor_m_s", options.error_index.speed_floor_m_s},
                        {"order", {"J1 alpha", "J2 V", "J3 h", "J4 theta", "J5 q"}}};
  cfg["models"] = options.models;
  cfg["trim_failure_policy"] = std::string(to_string(options.trim_failure_policy));
  cfg["trim_failure_criterion"] = std::string(to_string(options.factory.trim_failure_criterion));
  const FunctionDecompositionOptions& g = options.factory.function_grid;
  cfg["function_substitution"] = {
      {"gamma", options.factory.gamma},
      {"decomposition", std::string(to_string(options.factory.decomposition_method))},
      {"lambda", options.factory.lambda},
      {"grid_alpha_deg", {g.alpha_rad.front() * kRadToDeg, g.alpha_rad.back() * kRadToDeg, g.alpha_rad.size()}},
      {"grid_speed_m_s", {g.speed_m_s.front(), g.speed_m_s.back(), g.speed_m_s.size()}},
      {"grid_altitude_m", {g.altitude_m.front(), g.altitude_m.back(), g.altitude_m.size()}},
      {"insert_trim_point", g.insert_trim_point}};
  cfg["trim_map"] = {{"alpha_deg", {options.map_alpha_rad.front() * kRadToDeg, options.map_alpha_rad.back() * kRadToDeg,
                                    options.map_alpha_rad.size()}},
                     {"speed_m_s", {options.map_speed_m_s.front(), options.map_speed_m_s.back(), options.map_speed_m_s.size()}},
                     {"altitude_m", options.map_altitude_m}};
  nlohmann::json sel = nlohmann::json::array();
  for (std::string_view id : kExperimentIds) {
    if (options.selected(id)) sel.push_back(std::string(id));
  }
  cfg["experiments"] = sel;
  j["configuration"] = cfg;

  j["trim"] = trim_error.empty() ? trim.to_json() : nlohmann::json({{"error", trim_error}});

  nlohmann::json ex = nlohmann::json::array();
  for (const ExperimentRecord& e : experiments) {
    ex.push_back({{"id", e.id}, {"title", e.title}, {"status", std::string(to_string(e.status))}, {"message", e.message}});
  }
  j["experiments"] = ex;

  nlohmann::json runs_j = nlohmann::json::object();
  for (const auto& [key, r] : runs) {
    nlohmann::json rj = r.run.to_json();
    rj["deflection"] = r.deflection;
    rj["csv"] = r.run.simulated ? nlohmann::json("data/" + r.file_tag + ".csv") : nlohmann::json(nullptr);
    runs_j[key] = rj;
  }
  j["runs"] = runs_j;

  nlohmann::json fm = nlohmann::json::array();
  for (const FunctionModelRecord& m : function_models) {
    nlohmann::json mj = {{"label", m.label},
                         {"trim_point", {{"alpha_deg", m.point.alpha_deg}, {"speed_m_s", m.point.speed_m_s},
                                         {"altitude_m", m.point.altitude_m}}},
                         {"built", m.built},
                         {"message", m.message}};
    mj["trim"] = m.built ? m.trim.to_json() : nlohmann::json(nullptr);
    mj["decomposition"] = m.built ? strip_times(m.summary.to_json()) : nlohmann::json(nullptr);
    fm.push_back(mj);
  }
  j["function_models"] = fm;
  nlohmann::json t2 = nlohmann::json::array();
  for (const TrimResult& t : table2_trims) t2.push_back(t.to_json());
  j["table2_trims"] = t2;

  if (options.selected("fig1")) {
    nlohmann::json f;
    f["trim_mode"] = "conventional: 203 m/s, 7000 m, level, elevator fixed at 0 deg (alpha free)";
    f["reduced_trim"] = fig1.reduced_trim.to_json();
    f["complete_trim"] = fig1.complete_trim.to_json();
    f["reduced_run"] = fig1.reduced_key;
    f["complete_run"] = fig1.complete_key;
    f["shifted_error_index"] = fig1.shifted.to_json();
    f["reduced_peak_deviation"] = peaks_json(fig1.reduced_peak);
    f["complete_peak_deviation"] = peaks_json(fig1.complete_peak);
    j["fig1"] = f;
  }
  if (options.selected("fig2")) {
    nlohmann::json f;
    f["computed"] = fig2.computed;
    f["message"] = fig2.map.message;
    if (fig2.computed) {
      const TrimMapResult& m = fig2.map;
      f["points"] = m.points.size();
      f["acceptable"] = m.acceptable;
      f["converged"] = m.converged;
      f["acceptable_fraction"] = m.acceptable_fraction();
      nlohmann::json counts = nlohmann::json::object();
      for (int r = 0; r < kNumTrimMapReasons; ++r) {
        counts[std::string(to_string(static_cast<TrimMapReason>(r)))] = m.reason_counts[static_cast<size_t>(r)];
      }
      f["reason_counts"] = counts;
      f["paper_point_reason"] = fig2.paper_point_reason;
      f["band_speed_m_s"] = fig2.band_speed_m_s;
      f["band_alpha_min_deg"] = json_number_or_null(fig2.band_alpha_min_deg);
      f["band_alpha_max_deg"] = json_number_or_null(fig2.band_alpha_max_deg);
      f["acceptable_alpha_min_deg"] = json_number_or_null(fig2.alpha_min_deg);
      f["acceptable_alpha_max_deg"] = json_number_or_null(fig2.alpha_max_deg);
      f["acceptable_speed_min_m_s"] = json_number_or_null(fig2.speed_min_m_s);
      f["acceptable_speed_max_m_s"] = json_number_or_null(fig2.speed_max_m_s);
      f["csv"] = fmt::format("data/trim_map_{:g}m.csv", options.map_altitude_m);
    }
    j["fig2"] = f;
  }

  nlohmann::json figs = nlohmann::json::array();
  for (const FigureRecord& f : figures) {
    nlohmann::json fj = {{"id", f.id}, {"title", f.title}, {"file", f.file}, {"model", f.model_label},
                         {"deflection", f.deflection}};
    nlohmann::json series = nlohmann::json::array();
    for (const auto& [label, key] : f.series) {
      const ReproductionRun* r = run(key);
      series.push_back({{"label", label},
                        {"run", key},
                        {"csv", r && r->run.simulated ? nlohmann::json("data/" + r->file_tag + ".csv")
                                                      : nlohmann::json(nullptr)},
                        {"status", r ? r->run.status : std::string("not run")},
                        {"message", r ? r->run.message : std::string()}});
    }
    fj["series"] = series;
    nlohmann::json ev = nlohmann::json::array();
    for (const FigureEvent& e : f.events) ev.push_back({{"time_s", e.time_s}, {"kind", e.kind}, {"text", e.text}});
    fj["events"] = ev;
    if (f.id == "fig2") {
      fj["csv"] = fmt::format("data/trim_map_{:g}m.csv", options.map_altitude_m);
      fj["altitude_m"] = options.map_altitude_m;
      fj["error_index"] = nullptr;
    } else {
      fj["error_index"] = f.comparison.to_json();
    }
    figs.push_back(fj);
  }
  j["figures"] = figs;

  nlohmann::json t3 = nlohmann::json::array(), t4 = nlohmann::json::array();
  for (const ErrorTableRow& r : table3) t3.push_back(comparison_row_json(r));
  for (const ErrorTableRow& r : table4) t4.push_back(comparison_row_json(r));
  j["table3"] = t3;
  j["table4"] = t4;

  nlohmann::json resp = nlohmann::json::object();
  for (const auto& [id, r] : responses) {
    nlohmann::json rj = {{"run", r.run_key}, {"still_error_index", r.still.to_json()}};
    rj["alpha_deg"] = {json_number_or_null(r.alpha_min_deg), json_number_or_null(r.alpha_max_deg)};
    rj["theta_deg"] = {json_number_or_null(r.theta_min_deg), json_number_or_null(r.theta_max_deg)};
    rj["speed_m_s"] = {json_number_or_null(r.speed_min_m_s), json_number_or_null(r.speed_max_m_s)};
    rj["altitude_m"] = {json_number_or_null(r.altitude_min_m), json_number_or_null(r.altitude_max_m)};
    resp[id] = rj;
  }
  j["responses"] = resp;

  nlohmann::json cl = nlohmann::json::array();
  for (const ClaimVerdict& c : claims) {
    cl.push_back({{"id", c.id}, {"text", c.text}, {"verdict", c.verdict}, {"reason", c.reason}, {"evidence", c.evidence}});
  }
  j["claims"] = cl;
  return j;
}

nlohmann::json ReproductionResult::timing_json() const {
  nlohmann::json j;
  j["threads"] = threads;
  j["total_s"] = wall_time_s;
  j["phases_s"] = {{"trim_map", trim_map_time_s},
                   {"model_builds_and_independent_runs", builds_time_s},
                   {"function_substitution_runs", shared_runs_time_s},
                   {"analysis", analysis_time_s}};
  nlohmann::json ex = nlohmann::json::object();
  for (const ExperimentRecord& e : experiments) {
    if (e.status != ExperimentStatus::kSkipped) ex[e.id] = e.wall_time_s;
  }
  j["experiments_simulation_cpu_s"] = ex;  // simulations only; model builds are in function_model_builds
  nlohmann::json b = nlohmann::json::array();
  for (const FunctionModelRecord& m : function_models) {
    b.push_back({{"label", m.label},
                 {"build_s", m.build_time_s},
                 {"decomposition_setup_s", m.built ? nlohmann::json(m.summary.setup_time_s) : nlohmann::json(nullptr)},
                 {"decomposition_solve_s", m.built ? nlohmann::json(m.summary.solve_time_s) : nlohmann::json(nullptr)}});
  }
  j["function_model_builds"] = b;
  nlohmann::json r = nlohmann::json::object();
  double sim_total = 0.0;
  for (const auto& [key, run] : runs) {
    r[key] = {{"build_s", run.run.build_time_s}, {"simulate_s", run.run.simulate_time_s}};
    sim_total += run.run.simulate_time_s;
  }
  j["runs"] = r;
  j["simulations_cpu_s"] = sim_total;
  return j;
}

std::string ReproductionResult::TimingReport() const {
  std::ostringstream os;
  double sim_total = 0.0, retrim = 0.0, nonlinear = 0.0, function = 0.0;
  long n_retrim = 0, n_nl = 0, n_f = 0;
  for (const auto& [key, r] : runs) {
    sim_total += r.run.simulate_time_s;
    if (r.run.model == "nonlinear") {
      nonlinear += r.run.simulate_time_s;
      ++n_nl;
    } else if (r.run.model == "function") {
      function += r.run.simulate_time_s;
      ++n_f;
    } else {
      retrim += r.run.simulate_time_s + r.run.build_time_s;
      ++n_retrim;
    }
  }
  double builds = 0.0;
  for (const FunctionModelRecord& m : function_models) builds += m.build_time_s;
  os << fmt::format("reproduction: {:.2f} s wall on {} thread(s)\n", wall_time_s, threads);
  os << fmt::format("  trim map (Fig. 2)                       {:7.2f} s wall\n", trim_map_time_s);
  os << fmt::format("  model builds + independent runs         {:7.2f} s wall\n", builds_time_s);
  os << fmt::format("  Function Substitution runs              {:7.2f} s wall\n", shared_runs_time_s);
  os << fmt::format("  error indices, tables, claims           {:7.2f} s wall\n", analysis_time_s);
  os << fmt::format("  (cpu) {} Function Substitution builds   {:7.2f} s\n", function_models.size(), builds);
  for (const FunctionModelRecord& m : function_models) {
    os << fmt::format("        {:<12} {:7.2f} s{}\n", m.label, m.build_time_s,
                      m.built ? fmt::format(" (F on the grid {:.2f} s, LPs {:.2f} s)", m.summary.setup_time_s,
                                            m.summary.solve_time_s)
                              : " (failed)");
  }
  auto mean_ms = [](double total, long n) { return n > 0 ? 1e3 * total / static_cast<double>(n) : 0.0; };
  os << fmt::format("  (cpu) {} simulations                   {:7.2f} s\n", runs.size(), sim_total);
  os << fmt::format("        nonlinear             {:3} runs {:7.3f} s ({:.1f} ms per run)\n", n_nl, nonlinear,
                    mean_ms(nonlinear, n_nl));
  os << fmt::format("        re-trimming           {:3} runs {:7.3f} s ({:.1f} ms per run, a trim at every evaluation)\n",
                    n_retrim, retrim, mean_ms(retrim, n_retrim));
  os << fmt::format("        Function Substitution {:3} runs {:7.3f} s ({:.1f} ms per run, after its decomposition)\n",
                    n_f, function, mean_ms(function, n_f));
  return os.str();
}

std::string ReproductionResult::BriefReport() const {
  std::ostringstream os;
  for (const ExperimentRecord& e : experiments) {
    if (e.status == ExperimentStatus::kSkipped) continue;
    os << fmt::format("{:<7} {:<8} {}\n", e.id, to_string(e.status), e.message);
  }
  for (const ClaimVerdict& c : claims) os << fmt::format("claim {:<24} {}\n", c.id, c.verdict);
  return os.str();
}

}  // namespace aerolpv
