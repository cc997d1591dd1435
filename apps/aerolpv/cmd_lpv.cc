// SPDX-License-Identifier: Apache-2.0
// aerolpv lpv-norm and lpv-synthesize: LPV analysis and synthesis on files.
//   lpv-norm FILE          induced-L2 bound of an LPV system file or a model
//                          export (lpv/lpv_norm.h)
//   lpv-synthesize PROBLEM a synthesis from a JSON problem
//                          (lpv/synthesis_problem.h), controller written as
//                          .json or .mat (lpv/lpv_system_file.h)
// The options' flags come from their Serialize() descriptions (cli_options.h).
// Reference: docs/cli.md, docs/lpv.md.

#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/core/options_json.h"
#include "aerolpv/lpv/basis.h"
#include "aerolpv/lpv/lpv_from_export.h"
#include "aerolpv/lpv/lpv_norm.h"
#include "aerolpv/lpv/lpv_system_file.h"
#include "aerolpv/lpv/synthesis_problem.h"
#include "aerolpv/lti/state_space.h"
#include "cli_common.h"
#include "cli_options.h"

namespace aerolpv::cli {
namespace {

/// `name=min:max` -> the system with those rate bounds.
lpv::GriddedLpvSystem apply_rate(const lpv::GriddedLpvSystem& s, const std::string& spec) {
  const size_t eq = spec.find('='), colon = spec.rfind(':');
  if (eq == std::string::npos || colon == std::string::npos || colon < eq) {
    throw InputError(fmt::format("--rate '{}' must be NAME=MIN:MAX (parameter unit per second)", spec));
  }
  auto num = [&](const std::string& t) {
    size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(t, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (t.empty() || used != t.size()) throw InputError(fmt::format("--rate '{}': '{}' is not a number", spec, t));
    return v;
  };
  return s.with_rate_bounds(spec.substr(0, eq), num(spec.substr(eq + 1, colon - eq - 1)), num(spec.substr(colon + 1)));
}

std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = list.find(',', start);
    out.push_back(list.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void write_report(const std::string& path, const nlohmann::json& j) {
  if (!path.empty()) write_file_atomically(path, j.dump(1) + "\n");
}

}  // namespace

Command register_lpv_norm(CLI::App& app) {
  struct Args {
    std::string file, inputs, outputs, report;
    std::vector<std::string> rates, basis;
    bool json = false, full = false;
    lpv::LpvNormOptions options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "lpv-norm", "Induced-L2 bound of a gridded LPV system (a system file or a model export; LPVTools' lpvnorm)");
  sub->add_option("file", args->file, "LPV system file (.json/.mat) or model export (aerolpv export)")
      ->required()->check(CLI::ExistingFile);
  sub->add_option("--rate", args->rates,
                  "NAME=MIN:MAX rate bounds of a parameter, in its unit per second (repeatable)");
  sub->add_option("--basis", args->basis,
                  "basis function of P(rho), e.g. 1, rho, rho^2, cos(rho), alpha*speed (repeatable; none: constant P)");
  sub->add_option("--inputs", args->inputs, "comma-separated inputs to analyse (default: all)");
  sub->add_option("--outputs", args->outputs, "comma-separated outputs to analyse (default: all)");
  sub->add_option("--report", args->report, "also write the JSON report to this file (atomically)");
  sub->add_flag("--json", args->json, "print one JSON object instead of the report");
  sub->add_flag("--full", args->full, "print the full report (every node)");
  auto flags = std::make_shared<OptionFlags<lpv::LpvNormOptions>>(sub, "", "Analysis options");
  auto run = [args, flags]() {
    lpv::LpvNormOptions options;
    flags->apply(&options, "lpv-norm options");
    if (!args->report.empty()) check_writable(args->report);
    lpv::GriddedLpvSystem s = lpv::load_lpv_system(args->file);
    for (const auto& r : args->rates) s = apply_rate(s, r);
    if (!args->inputs.empty() || !args->outputs.empty()) {
      const auto in = args->inputs.empty() ? s.input_names() : split_names(args->inputs);
      const auto out = args->outputs.empty() ? s.output_names() : split_names(args->outputs);
      s = s.map([&](const lti::StateSpace& node, int) { return lti::select(node, in, out); });
    }
    options.basis = lpv::parse_basis(args->basis, s);
    const lpv::LpvNormResult r = lpv::lpv_norm(s, options);
    nlohmann::json j = r.to_json();
    j["file"] = args->file;
    j["options"] = options_to_json(options);
    j["basis"] = args->basis;
    write_report(args->report, j);
    if (args->json) {
      print_json_line(j);
    } else {
      std::cout << (args->full ? r.FullReport() : r.BriefReport() + "\n");
    }
    return 0;  // an unstable node or an infeasible SDP is a result, reported in its status
  };
  return {sub, run};
}

Command register_lpv_synthesize(CLI::App& app) {
  struct Args {
    std::string problem, out, report;
    bool json = false, full = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "lpv-synthesize", "Gain-scheduled LPV controller from a JSON problem (LPVTools' lpvsyn / lpvsfsyn)");
  sub->add_option("problem", args->problem, "synthesis problem (JSON; docs/lpv.md)")
      ->required()->check(CLI::ExistingFile);
  sub->add_option("--out", args->out, "controller file, .json or .mat (written only if verified)")->required();
  sub->add_option("--report", args->report, "also write the JSON report to this file (atomically)");
  sub->add_flag("--json", args->json, "print one JSON object instead of the report");
  sub->add_flag("--full", args->full, "print the full report (every node)");
  auto flags = std::make_shared<OptionFlags<lpv::SynthesisOptions>>(
      sub, "", "Synthesis options (override the problem file's \"options\")");
  auto run = [args, flags]() {
    check_writable(args->out);
    if (!args->report.empty()) check_writable(args->report);
    lpv::SynthesisProblem p = lpv::read_synthesis_problem(args->problem);
    flags->apply(&p.options, "lpv-synthesize options");
    const lpv::SynthesisResult r = lpv::solve_synthesis_problem(p);
    if (r.ok()) lpv::write_lpv_system(r.controller, args->out);
    nlohmann::json j = r.to_json();
    j["problem"] = args->problem;
    j["controller_kind"] = std::string(lpv::to_string(p.controller));
    j["controller_file"] = r.ok() ? nlohmann::json(args->out) : nlohmann::json(nullptr);
    j["options"] = options_to_json(p.options);
    j["x_basis"] = p.x_basis;
    j["y_basis"] = p.y_basis;
    write_report(args->report, j);
    if (args->json) {
      print_json_line(j);
    } else {
      std::cout << (args->full ? r.FullReport() : r.BriefReport() + "\n");
      if (!r.ok()) std::cout << r.message << "\n";
    }
    return r.ok() ? 0 : 1;  // no verified controller: nothing written, exit 1
  };
  return {sub, run};
}

}  // namespace aerolpv::cli
