// SPDX-License-Identifier: Apache-2.0
/// @file
/// The files of a reproduction and its report in Markdown and HTML
/// (marcos_balas_2001/report.h), rendered from one document model
/// (marcos_balas_2001/report_document.h), so both formats carry the same text,
/// tables and figures.

#include "marcos_balas_2001/report.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/io/html_text.h"
#include "aerolpv/io/simulation_csv.h"
#include "aerolpv/version.h"
#include "marcos_balas_2001/report_document.h"

namespace aerolpv {

namespace {

using units::kRadToDeg;

using marcos_balas_2001::Block;
using marcos_balas_2001::Document;
using marcos_balas_2001::Table;

// ------------------------------------------------------------------ helpers

std::string e4(double v) { return format_or_na(v, "{:.4e}"); }
std::string e2(double v) { return format_or_na(v, "{:.2e}"); }
std::string f1(double v) { return format_or_na(v, "{:.1f}"); }
std::string f2(double v) { return format_or_na(v, "{:.2f}"); }
std::string f3(double v) { return format_or_na(v, "{:.3f}"); }
std::string opt_e4(const std::optional<double>& v) { return v ? e4(*v) : std::string("n/a"); }

std::string csv_num(double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : std::string(); }
std::string csv_opt(const std::optional<double>& v) { return v ? csv_num(*v) : std::string(); }
std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string defl_text(const std::string& d) {
  if (d == "strong") return "strong";
  return d;
}

const ReportFigure* figure_status(const ReportOptions& o, const std::string& id) {
  for (const ReportFigure& f : o.figures) {
    if (f.id == id) return &f;
  }
  return nullptr;
}

void add_figure(Document& doc, const ReproductionResult& R, const ReportOptions& o, const std::string& id) {
  for (const FigureRecord& f : R.figures) {
    if (f.id != id) continue;
    const ReportFigure* s = figure_status(o, id);
    if (s && s->drawn) {
      doc.image(f.file, f.title);
    } else {
      doc.p(fmt::format("*{} — figure not drawn: {}.*", f.title,
                        s ? s->message : (o.figures_note.empty() ? std::string("no plotting was run") : o.figures_note)));
    }
  }
}

std::string index_line(const RunComparison& c) {
  if (!c.index) return "no error index: " + c.message;
  const ErrorIndex& e = *c.index;
  return fmt::format("J1 {} · J2 {} · J3 {} · J4 {} · J5 {} · **sum {}**{}", e4(e.j[0]), e4(e.j[1]), e4(e.j[2]), e4(e.j[3]),
                     e4(e.j[4]), e4(e.sum),
                     e.coverage < 1.0 ? fmt::format(" (over {:.2f} of {:.2f} s, coverage {:.3f})", e.t_common_s,
                                                    e.t_final_s, e.coverage)
                                      : "") +
         (e.floored_samples > 0 ? fmt::format("; a floor replaced the scale at {} of {} samples", e.floored_samples, e.samples)
                                : "");
}

std::string run_line(const ReproductionResult& R, const std::string& key) {
  const ReproductionRun* r = R.run(key);
  if (r == nullptr) return "not run";
  const ModelRun& m = r->run;
  if (!m.simulated) return fmt::format("`{}`: **{}** — {}", m.label, enum_name(m.status), m.message);
  const SimulationSummary& s = m.result.summary;
  std::string out = fmt::format("`{}`: {} at t = {:.2f} s, {} steps, {} right-hand-side evaluations", m.label, enum_name(m.status),
                                s.final_time_s, s.accepted_steps, s.rhs_evaluations);
  if (s.trim_failures > 0) {
    out += fmt::format(", {} failed trims (first at t = {} s)", s.trim_failures, f2(s.first_trim_failure_time_s));
  }
  if (s.clamped_lookups > 0) {
    out += fmt::format(", {} lookups held at a table end (first: {})", s.clamped_lookups,
                       s.first_clamped_table.empty() ? std::string("n/a") : s.first_clamped_table);
  }
  if (!m.completed()) out += " — " + m.message;
  return out;
}

Table trim_table(const std::vector<std::pair<std::string, const TrimResult*>>& trims) {
  Table t;
  t.header = {"trim", "mode", "alpha (deg)", "V (m/s)", "h (m)", "elevator (deg)", "stabilizer (deg)",
              "thrust (N/engine)", "acceptable", "note"};
  for (const auto& [name, tr] : trims) {
    std::string note = tr->message;
    for (const TrimLimitViolation& v : tr->violations) note += "; " + v.describe();
    t.rows.push_back({name, std::string(to_string(tr->mode)), f3(tr->state.alpha_rad * kRadToDeg), f1(tr->state.speed_m_s),
                      format_or_na(tr->state.altitude_m, "{:.0f}"), f3(tr->controls.elevator_rad * kRadToDeg),
                      f3(tr->controls.stabilizer_rad * kRadToDeg), format_or_na(tr->controls.thrust_n, "{:.0f}"),
                      tr->acceptable ? "yes" : "no", note});
  }
  return t;
}

Table error_table(const ReproductionResult& R, const std::vector<ErrorTableRow>& rows) {
  (void)R;
  Table t;
  t.header = {"model", "defl.", "source", "status", "J1 (alpha)", "J2 (V)", "J3 (h)", "J4 (theta)", "J5 (q)", "sum",
              "ours / paper"};
  for (const ErrorTableRow& r : rows) {
    std::vector<std::string> ours = {"`" + r.model_label + "`", defl_text(r.deflection), "aerolpv",
                                     std::string(to_string(r.status))};
    std::string ratio = "n/a";
    if (r.comparison.index) {
      const ErrorIndex& e = *r.comparison.index;
      for (size_t i = 0; i < 5; ++i) ours.push_back(e4(e.j[i]));
      ours.push_back("**" + e4(e.sum) + "**" + (e.coverage < 1.0 ? fmt::format(" (coverage {:.3f})", e.coverage) : ""));
      if (r.paper && r.paper->sum && *r.paper->sum > 0 && e.coverage >= 1.0 - 1e-12) {
        ratio = format_or_na(e.sum / *r.paper->sum, "{:.3g}");
      }
    } else {
      for (int i = 0; i < 6; ++i) ours.push_back("n/a");
    }
    ours.push_back(ratio);
    t.rows.push_back(ours);
    std::vector<std::string> paper = {"", "", "paper", r.paper ? "`" + r.paper_model + "`" : "no paper row"};
    for (size_t i = 0; i < 5; ++i) paper.push_back(r.paper ? opt_e4(r.paper->j[i]) : "n/a");
    paper.push_back(r.paper ? opt_e4(r.paper->sum) : "n/a");
    paper.push_back("");
    t.rows.push_back(paper);
  }
  return t;
}

/// Lists the rows more than one decade from the paper's sum.
void add_deviations(Document& doc, const std::vector<ErrorTableRow>& rows) {
  std::vector<std::string> items;
  for (const ErrorTableRow& r : rows) {
    if (!r.comparison.index || !r.paper || !r.paper->sum || r.comparison.index->coverage < 1.0 - 1e-12 ||
        !(r.comparison.index->sum > 0)) {
      continue;
    }
    const double d = std::log10(r.comparison.index->sum / *r.paper->sum);
    if (std::abs(d) > 1.0) {
      items.push_back(fmt::format("`{}` deflection {}: {} vs the paper's {} ({:+.1f} decades)", r.model_label,
                                  r.deflection, e4(r.comparison.index->sum), e4(*r.paper->sum), d));
    }
  }
  if (items.empty()) {
    doc.p("Every complete row is within one decade of the paper's sum.");
  } else {
    doc.p("Rows more than one decade from the paper's sum:");
    doc.list(items);
  }
}

/// Who wrote the report and where its numbers come from.
void add_introduction(Document& doc, const ReproductionResult& R, const ReportOptions& o) {
  doc.p(fmt::format(
      "Written by `aerolpv reproduce`{} (aerolpv {}). Every number in this report was computed by the run that wrote it (all "
      "of them are also in [results.json](results.json); wall times only in the Timing section and "
      "[timing.json](timing.json)). The paper's published values, deflections and claims are read at run time "
      "from `paper/{}` and `paper/{}` in the aerolpv data directory. Verdicts compare orders of magnitude and "
      "orderings, not digits: the aircraft data behind the paper (FTLAB747) is not public, aerolpv uses the "
      "Hanke tables with a 675,000 lb weight (docs/model.md).",
      o.command.empty() ? "" : " (`" + o.command + "`)", kVersion, R.paper.table3_file, R.paper.experiments_file));
}

/// The experiments' statuses and the claims' verdicts.
void add_summary(Document& doc, const ReproductionResult& R) {
  doc.h(2, "Summary");
  {
    Table t;
    t.header = {"experiment", "status", "what happened"};
    for (const ExperimentRecord& e : R.experiments) {
      t.rows.push_back({e.title, std::string(to_string(e.status)), e.message});
    }
    doc.table(t);
    Table c;
    c.header = {"claim of the paper", "verdict here"};
    for (const ClaimVerdict& v : R.claims) c.rows.push_back({v.text, "**" + std::string(to_string(v.verdict)) + "**"});
    doc.table(c);
    doc.p("The reasons are in [Claims](#claims) below.");
  }
}

/// Aircraft, start trim, time grid, error index and models.
void add_setup(Document& doc, const ReproductionResult& R) {
  const PaperTrimPoint& tp = R.paper.trim_point;
  doc.h(2, "Set-up");
  {
    std::vector<std::string> items;
    items.push_back(fmt::format("Aircraft: {}, mass {:.0f} kg, Iyy {:.4e} kg m², cg {:.2f} MAC; aerodynamic model "
                                "`{}` (the paper's eqs. 23-26) except Fig. 1.",
                                R.aircraft_name, R.mass_kg, R.iyy_kg_m2, R.xcg_mac, to_string(R.aero.model)));
    if (R.trim_error.empty()) {
      items.push_back(fmt::format(
          "Start of every run except Fig. 1: the paper-mode trim at alpha {:g} deg, V {:g} m/s, h {:g} m (q = 0, "
          "theta = alpha): elevator {:.3f} deg, stabilizer {:.3f} deg, thrust {:.0f} N per engine, residual {} g, {}.",
          tp.alpha_deg, tp.speed_m_s, tp.altitude_m, R.trim.controls.elevator_rad * kRadToDeg,
          R.trim.controls.stabilizer_rad * kRadToDeg, R.trim.controls.thrust_n, e2(R.trim.residual_norm),
          R.trim.acceptable ? "inside all limits" : "NOT inside the limits: " + R.trim.message));
    } else {
      items.push_back("Start trim: **" + R.trim_error + "**");
    }
    items.push_back(fmt::format(
        "Time grid: {:g} s at {:g} Hz ({} samples, t = k / rate); integrator {} (rtol {:g}, atol {:g}, restarted at "
        "every input edge, so steps and pulses are exact). All runs of one deflection share the grid.",
        R.sim.duration_s, R.sim.output_rate_hz, std::llround(R.sim.duration_s * R.sim.output_rate_hz) + 1,
        to_string(R.sim.integrator), R.sim.rtol, R.sim.atol));
    items.push_back(fmt::format(
        "Error index (eqs. 34-35): J_i = (1/t_f) ∫ (y_i − ỹ_i)² / S_i dt with S = [(π/180)², V_nl², h_nl², θ_nl², "
        "(π/180)²] for (alpha, V, h, theta, q), composite trapezoidal rule on the output samples; floors "
        "max(y², floor²) of {:g} deg for theta, {:g} m for h, {:g} m/s for V where the scale crosses zero (the "
        "tables count the samples where a floor acted); a run that stopped early is compared over the span it "
        "covered, with coverage < 1 shown. The sum column is the paper's \"average\".",
        R.options.error_index.theta_floor_rad * kRadToDeg, R.options.error_index.altitude_floor_m,
        R.options.error_index.speed_floor_m_s));
    const FunctionDecompositionOptions& g = R.options.factory.function_grid;
    items.push_back(fmt::format(
        "Quasi-LPV models: `{}`, `{}`, `{}`. Function Substitution: Gamma {:g}, `{}` LPs on alpha {:g}..{:g} deg "
        "({}) x V {:g}..{:g} m/s ({}) x h {:g}..{:g} m ({}) plus the trim point's coordinates. Re-trimming models "
        "(State Transformation, Jacobian): a trim outside the acceptable map ({}) → `{}`.",
        R.options.models.state_transformation, R.options.models.jacobian, R.options.models.function_substitution, R.options.factory.gamma,
        to_string(R.options.factory.decomposition_method), g.alpha_rad.front() * kRadToDeg, g.alpha_rad.back() * kRadToDeg,
        g.alpha_rad.size(), g.speed_m_s.front(), g.speed_m_s.back(), g.speed_m_s.size(), g.altitude_m.front(),
        g.altitude_m.back(), g.altitude_m.size(), to_string(R.options.factory.trim_failure_criterion),
        to_string(R.options.trim_failure_policy)));
    doc.list(items);
  }
}

/// Fig. 1: the two aerodynamic models, each from its conventional trim.
void add_figure1(Document& doc, const ReproductionResult& R, const ReportOptions& o) {
  const PaperTrimPoint& tp = R.paper.trim_point;
  if (R.options.selected("fig1")) {
    doc.h(2, "Fig. 1: complete vs reduced aerodynamic model");
    doc.p(fmt::format(
        "The paper's experiment: {}. The paper trims with alpha as the independent variable, but the complete (flexible-airplane) "
        "model has no acceptable trim at alpha = {:g} deg: at the same alpha it needs elevator and stabilizer far "
        "outside their travel. As the paper says, \"the difference in AoA is due to software constraints: the trim "
        "subroutine used alpha as independent variable\"; here **each model is trimmed in the conventional mode at "
        "{:g} m/s, {:g} m, level, with the elevator fixed at 0 deg** (alpha, stabilizer and thrust solved), and the "
        "step is applied from its own trim.",
        R.paper.figure1.label, tp.alpha_deg, tp.speed_m_s, tp.altitude_m));
    doc.table(trim_table({{"reduced", &R.fig1.reduced_trim}, {"complete", &R.fig1.complete_trim}}));
    Table pk;
    pk.header = {"largest deviation from the trim", "alpha (deg)", "q (deg/s)", "V (m/s)", "theta (deg)", "h (m)"};
    pk.rows.push_back({"reduced", f3(R.fig1.reduced_peak[0]), f3(R.fig1.reduced_peak[1]), f2(R.fig1.reduced_peak[2]),
                       f3(R.fig1.reduced_peak[3]), f1(R.fig1.reduced_peak[4])});
    pk.rows.push_back({"complete", f3(R.fig1.complete_peak[0]), f3(R.fig1.complete_peak[1]), f2(R.fig1.complete_peak[2]),
                       f3(R.fig1.complete_peak[3]), f1(R.fig1.complete_peak[4])});
    doc.table(pk);
    doc.p("Error index of the complete model's response, shifted to start from the reduced model's trim, against "
          "the reduced model (compares the responses, not the two trims): " +
          index_line(R.fig1.shifted) + ".");
    doc.list({run_line(R, R.fig1.reduced_key), run_line(R, R.fig1.complete_key)});
    add_figure(doc, R, o, "fig1");
  }
}

/// Fig. 2: the trim map and its reasons.
void add_figure2(Document& doc, const ReproductionResult& R, const ReportOptions& o) {
  const PaperTrimPoint& tp = R.paper.trim_point;
  if (R.options.selected("fig2")) {
    doc.h(2, "Fig. 2: the trim map");
    if (R.fig2.computed) {
      const TrimMapResult& m = R.fig2.map;
      doc.p(fmt::format(
          "Paper-mode trim (alpha, V, h given; elevator, stabilizer, thrust solved) on alpha {:g}..{:g} deg x V "
          "{:g}..{:g} m/s ({} points) at h = {:g} m: **{} acceptable ({:.2f} %)**, {} converged. The paper's trim "
          "point ({:g} deg, {:g} m/s) is `{}`. At {:g} m/s the acceptable band is alpha {}..{} deg; the whole "
          "acceptable region spans alpha {}..{} deg and V {}..{} m/s. The paper calls its region \"meager\"; so is "
          "this one.",
          m.alpha_rad.front() * kRadToDeg, m.alpha_rad.back() * kRadToDeg, m.speed_m_s.front(), m.speed_m_s.back(),
          m.points.size(), m.altitude_m.front(), m.acceptable, 100.0 * m.acceptable_fraction(), m.converged,
          tp.alpha_deg, tp.speed_m_s, R.fig2.paper_point_reason, R.fig2.band_speed_m_s, f1(R.fig2.band_alpha_min_deg),
          f1(R.fig2.band_alpha_max_deg), f1(R.fig2.alpha_min_deg), f1(R.fig2.alpha_max_deg), format_or_na(R.fig2.speed_min_m_s, "{:.0f}"),
          format_or_na(R.fig2.speed_max_m_s, "{:.0f}")));
      Table t;
      t.header = {"primary reason", "points"};
      for (int r = 0; r < kNumTrimMapReasons; ++r) {
        if (m.reason_counts[static_cast<size_t>(r)] > 0) {
          t.rows.push_back({std::string(to_string(static_cast<TrimMapReason>(r))),
                            std::to_string(m.reason_counts[static_cast<size_t>(r)])});
        }
      }
      doc.table(t);
    } else {
      doc.p("**The trim map could not be computed:** " + R.fig2.map.message);
    }
    add_figure(doc, R, o, "fig2");
  }
}

/// Figs. 3-8: nonlinear vs each quasi-LPV model.
void add_slot_figures(Document& doc, const ReproductionResult& R, const ReportOptions& o) {
  bool any_qlpv_fig = false;
  for (const FigureRecord& f : R.figures) any_qlpv_fig = any_qlpv_fig || (f.id != "fig1" && f.id != "fig2");
  if (any_qlpv_fig) {
    doc.h(2, "Figs. 3-8: nonlinear vs quasi-LPV responses");
    doc.p("Each figure overlays the nonlinear model (solid) and one quasi-LPV model (dashed), both from the "
          "paper's trim, on the same grid. Grey dotted lines are input edges, red dashed lines the first failed "
          "trim of a re-trimming model (it continued with the unacceptable trim unless the policy is `stop`).");
    for (const FigureRecord& f : R.figures) {
      if (f.id == "fig1" || f.id == "fig2") continue;
      doc.h(3, f.title);
      doc.list({"error index: " + index_line(f.comparison), run_line(R, f.series[1].second),
                run_line(R, f.series[0].second)});
      add_figure(doc, R, o, f.id);
    }
  }
}

/// The responses: the yardstick of the errors.
void add_responses(Document& doc, const ReproductionResult& R) {
  if (!R.responses.empty()) {
    doc.h(2, "The nonlinear responses");
    doc.p("The yardstick for the errors below: J_still is the error index of holding the trim state for the whole "
          "run, i.e. the size of the nonlinear response in the units of J. A model *tracks* when its J is at most "
          "a tenth of J_still. The ranges show where the relative scalings of J (V, h, theta) meet their floors.");
    Table t;
    t.header = {"deflection", "J_still", "alpha (deg)", "theta (deg)", "V (m/s)", "h (m)", "floored samples"};
    for (const auto& [defl, r] : R.responses) {
      const std::string label = defl == "strong" ? "strong doublet" : defl;
      t.rows.push_back({label, r.still.index ? e4(r.still.index->sum) : "n/a",
                        f2(r.alpha_min_deg) + " .. " + f2(r.alpha_max_deg), f2(r.theta_min_deg) + " .. " + f2(r.theta_max_deg),
                        f1(r.speed_min_m_s) + " .. " + f1(r.speed_max_m_s), f1(r.altitude_min_m) + " .. " + f1(r.altitude_max_m),
                        r.still.index ? std::to_string(r.still.index->floored_samples) : "n/a"});
    }
    doc.table(t);
  }
}

/// Table 3: the three quasi-LPV models beside the paper's.
void add_table3(Document& doc, const ReproductionResult& R) {
  if (R.options.selected("table3")) {
    doc.h(2, "Table 3: error index of the three quasi-LPV models");
    doc.p(fmt::format("Deflections 1-3 of Table 1 from the paper's trim; `{}` is built at the paper's trim point "
                      "(the paper's `function1`). For each model and deflection the first line is ours, the second "
                      "the paper's (J1 of its state and Jacobian blocks was lost in the paper's text); the last "
                      "column is our sum over the paper's.",
                      R.options.models.function_substitution));
    doc.table(error_table(R, R.table3));
    add_deviations(doc, R.table3);
  }
}

/// Table 4: Function Substitution at the Table 2 points beside the paper's.
void add_table4(Document& doc, const ReproductionResult& R) {
  if (R.options.selected("table4")) {
    doc.h(2, "Table 4: Function Substitution at the three Table 2 trim points");
    doc.p("Each model is built at its Table 2 trim point and simulated from the paper's trim point (2.29 deg, "
          "203 m/s, 7000 m), as in the paper. Building needs an acceptable paper-mode trim at the model's point:");
    std::vector<std::pair<std::string, const TrimResult*>> trims;
    for (size_t i = 0; i < R.table2_trims.size() && i < R.paper.function_trim_points.size(); ++i) {
      trims.emplace_back(R.paper.function_trim_points[i].model, &R.table2_trims[i]);
    }
    doc.table(trim_table(trims));
    std::vector<std::string> models;
    for (const FunctionModelRecord& m : R.function_models) {
      models.push_back(fmt::format("`{}` at {:g} deg, {:g} m/s, {:g} m: {}", m.label, m.point.alpha_deg,
                                   m.point.speed_m_s, m.point.altitude_m,
                                   m.built ? "built — " + m.message : "**not built** — " + m.message));
    }
    doc.list(models);
    doc.table(error_table(R, R.table4));
    add_deviations(doc, R.table4);
  }
}

/// A verdict and its reason per claim.
void add_claims(Document& doc, const ReproductionResult& R) {
  doc.h(2, "Claims");
  doc.p("Each claim of the paper (the list in the paper data), checked against this run's numbers.");
  for (const ClaimVerdict& v : R.claims) {
    doc.h(3, fmt::format("{}: {}", v.id, to_string(v.verdict)));
    doc.p("*Paper:* " + v.text + ".");
    doc.p("*Here:* " + v.reason);
  }
}

/// The timing breakdown (the only numbers not in results.json).
void add_timing(Document& doc, const ReproductionResult& R, const ReportOptions& o) {
  doc.h(2, "Timing");
  {
    std::string t = R.TimingReport();
    if (o.write_time_s > 0) t += fmt::format("  writing the data files                  {:7.2f} s\n", o.write_time_s);
    if (o.plot_time_s > 0) t += fmt::format("  plotting (not part of the reproduction) {:7.2f} s\n", o.plot_time_s);
    doc.pre(t);
    doc.p("Wall times vary between runs and machines; they are the only numbers not in results.json.");
  }
}

/// What else the output directory holds.
void add_files(Document& doc, const ReportOptions& o) {
  doc.h(2, "Files");
  doc.list({"[results.json](results.json): every number above; [timing.json](timing.json): wall times",
            "[tables/table3.md](tables/table3.md), [tables/table3.csv](tables/table3.csv), "
            "[tables/table4.md](tables/table4.md), [tables/table4.csv](tables/table4.csv), "
            "[tables/claims.md](tables/claims.md)",
            "`data/*.csv`: each simulation (time_s, alpha_deg, q_deg_s, speed_m_s, theta_deg, altitude_m, inputs, "
            "derived quantities) and the trim map",
            "`figures/*.png`: drawn by `python3 -m aerolpv.plot report` from results.json and the CSVs" +
                (o.plot_backend.empty() ? std::string() : " (" + o.plot_backend + ")")});
}

Document build_document(const ReproductionResult& R, const ReportOptions& o) {
  Document doc;
  doc.title = "Reproduction of Marcos & Balas (2001), LPV modelling of the B747-100/200 longitudinal motion";
  add_introduction(doc, R, o);
  add_summary(doc, R);
  add_setup(doc, R);
  add_figure1(doc, R, o);
  add_figure2(doc, R, o);
  add_slot_figures(doc, R, o);
  add_responses(doc, R);
  add_table3(doc, R);
  add_table4(doc, R);
  add_claims(doc, R);
  add_timing(doc, R, o);
  add_files(doc, o);
  return doc;
}

void write_text(const std::filesystem::path& file, const std::string& text) { write_file_atomically(file, text); }

}  // namespace

// ------------------------------------------------------------------ public

std::string error_table_markdown(const ReproductionResult& result, const std::vector<ErrorTableRow>& rows) {
  Document d;
  d.table(error_table(result, rows));
  std::string md = to_markdown(d);
  return md.substr(md.find('\n') + 2);  // drop the (empty) title
}

std::string error_table_csv(const std::vector<ErrorTableRow>& rows) {
  std::ostringstream os;
  os << "model,paper_model,deflection,source,status,J1,J2,J3,J4,J5,sum,coverage,floored_samples,message\n";
  for (const ErrorTableRow& r : rows) {
    os << csv_quote(r.model_label) << ',' << csv_quote(r.paper_model) << ',' << r.deflection << ",aerolpv,"
       << csv_quote(std::string(to_string(r.status)));
    if (r.comparison.index) {
      const ErrorIndex& e = *r.comparison.index;
      for (double j : e.j) os << ',' << csv_num(j);
      os << ',' << csv_num(e.sum) << ',' << csv_num(e.coverage) << ',' << e.floored_samples;
    } else {
      os << ",,,,,,,,";
    }
    os << ',' << csv_quote(r.message) << '\n';
    os << csv_quote(r.model_label) << ',' << csv_quote(r.paper_model) << ',' << r.deflection << ",paper,";
    if (r.paper) {
      for (const auto& j : r.paper->j) os << ',' << csv_opt(j);
      os << ',' << csv_opt(r.paper->sum) << ",,,\n";
    } else {
      os << ",,,,,,,,,no paper row\n";
    }
  }
  return os.str();
}

std::string reproduction_markdown(const ReproductionResult& result, const ReportOptions& options) {
  return to_markdown(build_document(result, options));
}

std::string reproduction_html(const ReproductionResult& result, const ReportOptions& options) {
  return to_html(build_document(result, options));
}

void write_reproduction_data(const ReproductionResult& R, const Aircraft& aircraft, const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const fs::path& d : {dir, dir / "data", dir / "tables", dir / "figures"}) {
    fs::create_directories(d, ec);
    if (ec || !fs::is_directory(d)) {
      throw OutputError(fmt::format("cannot create the directory '{}': {}", d.string(), ec.message()));
    }
  }
  for (const auto& [key, r] : R.runs) {
    if (!r.run.simulated) continue;
    AtomicFile f(dir / "data" / (r.file_tag + ".csv"));
    write_simulation_csv(aircraft, r.aero, r.run.result, f.stream());
    f.commit();
  }
  if (R.fig2.computed) {
    AtomicFile f(dir / "data" / fmt::format("trim_map_{:g}m.csv", R.options.map_altitude_m));
    write_trim_map_csv(R.fig2.map, f.stream());
    f.commit();
  }
  if (R.options.selected("table3")) {
    write_text(dir / "tables" / "table3.md",
               "# Table 3: error index of the three quasi-LPV models (aerolpv vs the paper)\n\n" +
                   error_table_markdown(R, R.table3));
    write_text(dir / "tables" / "table3.csv", error_table_csv(R.table3));
  }
  if (R.options.selected("table4")) {
    write_text(dir / "tables" / "table4.md",
               "# Table 4: Function Substitution at the Table 2 trim points (aerolpv vs the paper)\n\n" +
                   error_table_markdown(R, R.table4));
    write_text(dir / "tables" / "table4.csv", error_table_csv(R.table4));
  }
  {
    std::ostringstream os;
    os << "# Claims of Marcos & Balas (2001), checked by aerolpv\n\n";
    for (const ClaimVerdict& c : R.claims) {
      os << "## " << c.id << ": " << to_string(c.verdict) << "\n\n*Paper:* " << c.text << ".\n\n*Here:* " << c.reason << "\n\n";
    }
    write_text(dir / "tables" / "claims.md", os.str());
  }
  write_text(dir / "results.json", R.results_json().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

void write_reproduction_timing(const ReproductionResult& result, const nlohmann::json& extra,
                               const std::filesystem::path& dir) {
  nlohmann::json j = result.timing_json();
  if (extra.is_object()) {
    for (const auto& [k, v] : extra.items()) j[k] = v;
  }
  write_text(dir / "timing.json", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

void write_reproduction_report(const ReproductionResult& result, const ReportOptions& options,
                               const std::filesystem::path& dir) {
  const Document doc = build_document(result, options);
  write_text(dir / "report.md", to_markdown(doc));
  write_text(dir / "report.html", to_html(doc));
}

}  // namespace aerolpv
