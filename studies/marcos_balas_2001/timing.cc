// SPDX-License-Identifier: Apache-2.0
/// @file
/// The reproduction's wall times (timing.json, the Timing section) and its
/// one-line-per-item brief report (marcos_balas_2001/result.h). Nothing here
/// is in results.json.

#include <sstream>

#include <fmt/format.h>

#include "marcos_balas_2001/result.h"

namespace aerolpv {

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
  for (const ClaimVerdict& c : claims) os << fmt::format("claim {:<24} {}\n", c.id, to_string(c.verdict));
  return os.str();
}


}  // namespace aerolpv
