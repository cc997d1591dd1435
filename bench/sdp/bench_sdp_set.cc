// SPDX-License-Identifier: Apache-2.0
// The SDP benchmark set (issue 25; results in docs/performance.md, "SDP
// benchmark set"). Fixed seeds, one run:
//
//   aerolpv_bench_sdp OUT_DIR [--repeats N] [--cvxopt-repeats N] [--backend interior_point|dsdp]
//                             [--no-cvxopt] [--quick]
//
// * 33 random stable gridded systems (2-12 states, 1-3 inputs and outputs,
//   4-20 nodes, one parameter on [-1, 1] with rate bound 1), each analysed
//   rate-unbounded (constant P) and rate-bounded with the affine [1 rho] and
//   the quadratic [1 rho rho^2] basis (lpv_norm's bounded-real-lemma LMIs);
// * the LPVTools grid-analysis example (delta commutator), rate-unbounded and
//   with rate bound 0.1 and the basis [1 d d^2 d^3];
// * the Wu et al. rotation synthesis, state and output feedback
//   (examples/lpv/rotation_problem.json, tests/fixtures/lpv/rotation_state_feedback.json):
//   the stage-1 SDP, and the whole synthesis;
// * the syntheses of the 747 control study (studies/b747_lpv_control,
//   study_syntheses, with the study's own options): the LTI design at the
//   paper's point, the pointwise design at each of the 13 active nodes, and
//   the rate-unbounded and rate-bounded LPV designs.
//
// For each problem: aerolpv's time (the SDP: conversion, solve and
// verification, as SdpSummary measures them, steady clock; and the whole
// lpv_norm or synthesis call in CPU time; medians of --repeats runs), its
// status and optimum; then bench/sdp_cvxopt.py solves the same
// LMIs with cvxopt's solvers.sdp in the same run (the norm problems built
// there from the system files alone; the syntheses from aerolpv's SDPA
// export) and reports its solve time (CPU time of its process, one BLAS
// thread), and the table is printed and written to OUT_DIR/results.json.
// The ratio cvxopt / aerolpv divides cvxopt's CPU time by the CPU time of
// aerolpv's whole lpv_norm call (more work than the SDP alone: it also
// computes the nodal H-infinity norms and certifies the bound), so that the
// load of a shared machine does not enter; for the syntheses by the stage-1
// SDP time (steady clock, which under load only counts against aerolpv).
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/lpv/basis.h"
#include "aerolpv/lpv/lpv_norm.h"
#include "aerolpv/lpv/lpv_system_file.h"
#include "aerolpv/lpv/synthesis_problem.h"
#include "aerolpv/lti/state_space.h"
#include "b747_lpv_control/design_model.h"
#include "b747_lpv_control/designs.h"
#include "b747_lpv_control/interconnection.h"
#include "b747_lpv_control/study.h"

namespace {

namespace fs = std::filesystem;
using namespace aerolpv;
using nlohmann::json;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// A random stable gridded system: A(rho) = A0 + rho A1 - shift I with the
// shift making every node Hurwitz (a Gershgorin bound plus a margin),
// B(rho) = B0 + rho B1, C, D random; rate bound 1.
lpv::GriddedLpvSystem random_system(int n, int m, int p, int nodes, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  auto mat = [&](int r, int c) {
    Eigen::MatrixXd M(r, c);
    for (int j = 0; j < c; ++j)
      for (int i = 0; i < r; ++i) M(i, j) = g(rng);
    return M;
  };
  const Eigen::MatrixXd A0 = mat(n, n), A1 = 0.5 * mat(n, n), B0 = mat(n, m), B1 = 0.3 * mat(n, m);
  const Eigen::MatrixXd C = mat(p, n), D = 0.2 * mat(p, m);
  double shift = 0.0;
  for (int k = 0; k < nodes; ++k) {
    const double rho = -1.0 + 2.0 * k / (nodes - 1);
    const Eigen::MatrixXd A = A0 + rho * A1;
    for (int i = 0; i < n; ++i) shift = std::max(shift, A.row(i).cwiseAbs().sum());
  }
  shift = 0.6 * shift + 0.5;  // not always diagonally dominant: shift only about half of it
  std::vector<double> grid;
  for (int k = 0; k < nodes; ++k) grid.push_back(-1.0 + 2.0 * k / (nodes - 1));
  lpv::SchedulingParameter rho{"rho", "", grid, -1.0, 1.0};
  std::vector<std::string> xs, us, ys;
  for (int i = 0; i < n; ++i) xs.push_back(fmt::format("x{}", i + 1));
  for (int i = 0; i < m; ++i) us.push_back(fmt::format("u{}", i + 1));
  for (int i = 0; i < p; ++i) ys.push_back(fmt::format("y{}", i + 1));
  // Make every node stable: grow the shift until all are Hurwitz.
  for (;;) {
    bool stable = true;
    for (double r : grid) {
      const Eigen::MatrixXd A = A0 + r * A1 - shift * Eigen::MatrixXd::Identity(n, n);
      stable = stable && A.eigenvalues().real().maxCoeff() < -0.05;
    }
    if (stable) break;
    shift *= 1.2;
  }
  return lpv::GriddedLpvSystem::from_function({rho}, [&](const Eigen::VectorXd& r) {
    const Eigen::MatrixXd A = A0 + r(0) * A1 - shift * Eigen::MatrixXd::Identity(n, n);
    return lti::make_state_space(A, B0 + r(0) * B1, C, D, xs, us, ys);
  });
}

struct Problem {
  std::string name, family;
  // norm problems
  lpv::GriddedLpvSystem system;
  std::vector<int> powers;  // basis rho^k; empty: constant P
  fs::path system_file;
  // synthesis problems (its SDP options but the backend are the problem's own)
  std::shared_ptr<const lpv::SynthesisProblem> synthesis;
};

struct Outcome {
  std::string status, detail;
  double optimum = 0.0;
  double sdp_s = 0.0;        ///< the SDP: conversion, solve, verification (SdpSummary, steady clock)
  double whole_cpu_s = 0.0;  ///< the whole lpv_norm / synthesis call, CPU time of this process
  int iterations = 0, variables = 0, lmis = 0;
};

Outcome run_norm(const Problem& pr, const sdp::SdpOptions& sdp_options, int repeats) {
  lpv::LpvNormOptions o;
  o.sdp = sdp_options;
  if (!pr.powers.empty()) {
    for (int k : pr.powers) {
      o.basis.push_back(k == 0 ? lpv::constant_basis(1)
                               : lpv::parse_basis_function(k == 1 ? "rho" : fmt::format("rho^{}", k), pr.system));
    }
  }
  Outcome out;
  std::vector<double> sdp_times, whole;
  for (int r = 0; r < repeats; ++r) {
    const double c0 = cpu_seconds();
    const lpv::LpvNormResult res = lpv::lpv_norm(pr.system, o);
    whole.push_back(cpu_seconds() - c0);
    sdp_times.push_back(res.sdp.assembly_time_s + res.sdp.solve_time_s + res.sdp.verification_time_s);
    out.status = std::string(sdp::to_string(res.sdp.status));
    out.detail = std::string(lpv::to_string(res.status));
    out.optimum = res.sdp.primal_objective;
    out.iterations = res.sdp.iterations;
    out.variables = res.sdp.num_variables;
    out.lmis = res.sdp.num_lmis;
  }
  out.sdp_s = median(sdp_times);
  out.whole_cpu_s = median(whole);
  return out;
}

// The stage-1 SDP of a synthesis (back-off 0) and the whole synthesis with
// the problem's own options (the backend set); the SDPA export of stage 1
// for cvxopt.
Outcome run_synthesis(const Problem& pr, sdp::SdpBackend backend, int repeats, const fs::path& sdpa) {
  Outcome out;
  std::vector<double> sdp_times, whole;
  for (int r = 0; r < repeats; ++r) {
    lpv::SynthesisProblem p = *pr.synthesis;
    p.options.sdp.backend = backend;
    const double c0 = cpu_seconds();
    const lpv::SynthesisResult res = lpv::solve_synthesis_problem(p);
    whole.push_back(cpu_seconds() - c0);
    sdp_times.push_back(res.stage1.assembly_time_s + res.stage1.solve_time_s + res.stage1.verification_time_s);
    out.status = std::string(sdp::to_string(res.stage1.status));
    out.detail = fmt::format("synthesis {}, gamma {:.6g}, stage 2 {}", lpv::to_string(res.status), res.gamma,
                             sdp::to_string(res.stage2.status));
    out.optimum = res.stage1.primal_objective;
    out.iterations = res.stage1.iterations;
    out.variables = res.stage1.num_variables;
    out.lmis = res.stage1.num_lmis;
  }
  // The export: stage 1 only (back-off 0 leaves no stage 2).
  lpv::SynthesisProblem p = *pr.synthesis;
  p.options.sdp.backend = backend;
  p.options.backoff = 0.0;
  p.options.sdp.sdpa_path = sdpa;
  (void)lpv::solve_synthesis_problem(p);
  out.sdp_s = median(sdp_times);
  out.whole_cpu_s = median(whole);
  return out;
}

// The 747 control study's syntheses, as the study sets them up.
std::vector<Problem> control_study_problems() {
  namespace bc = studies::b747_control;
  const Aircraft ac = load_b747(fs::path(AEROLPV_BENCH_SOURCE_DIR) / "data");
  const bc::ControlStudyOptions o;
  const AeroOptions aero = bc::study_aero_options();
  const bc::DesignModel dm = bc::build_design_model(ac, aero, o.envelope);
  const bc::StudySyntheses all = bc::study_syntheses(ac, aero, dm, bc::study_actuators(ac), o.design);
  std::vector<Problem> out;
  for (const bc::StudySynthesis& s : all.syntheses) {
    auto p = std::make_shared<lpv::SynthesisProblem>();
    p->name = "747 control study, " + s.name;
    p->plant = s.plant;
    p->channels = bc::study_channels();
    p->controller = lpv::ControllerKind::kOutputFeedback;
    p->options = s.options;
    Problem pr;
    pr.name = p->name + ", stage 1";
    pr.family = "747 control study";
    pr.synthesis = std::move(p);
    out.push_back(std::move(pr));
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: aerolpv_bench_sdp OUT_DIR [--repeats N] [--cvxopt-repeats N] "
                         "[--backend interior_point|dsdp] [--no-cvxopt] [--quick]\n");
    return 2;
  }
  const fs::path out_dir = argv[1];
  int repeats = 3, cvx_repeats = 1;
  bool cvxopt = true, quick = false;
  sdp::SdpOptions sdp_options;
  sdp_options.backend = sdp::SdpBackend::kInteriorPoint;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--cvxopt-repeats" && i + 1 < argc) {
      cvx_repeats = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--backend" && i + 1 < argc) {
      const std::string b = argv[++i];
      sdp_options.backend = b == "dsdp" ? sdp::SdpBackend::kDsdp : sdp::SdpBackend::kInteriorPoint;
    } else if (a == "--no-cvxopt") {
      cvxopt = false;
    } else if (a == "--quick") {
      quick = true;
    } else {
      std::fprintf(stderr, "aerolpv_bench_sdp: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  fs::create_directories(out_dir);

  std::vector<Problem> problems;
  // 33 systems: states 2..12 (each three times), inputs/outputs 1..3, nodes 4..20.
  std::mt19937 pick(2025);
  const int num_systems = quick ? 6 : 33;
  for (int s = 0; s < num_systems; ++s) {
    const int n = 2 + (s % 11);
    const int m = 1 + static_cast<int>(pick() % 3), p = 1 + static_cast<int>(pick() % 3);
    const int nodes = 4 + static_cast<int>(pick() % 17);
    const unsigned seed = 1000u + static_cast<unsigned>(s);
    const lpv::GriddedLpvSystem sys = random_system(n, m, p, nodes, seed);
    const fs::path file = out_dir / fmt::format("random_{:02d}.json", s);
    lpv::write_lpv_system(sys, file);
    const std::string base = fmt::format("random_{:02d} (n={}, m={}, p={}, N={})", s, n, m, p, nodes);
    problems.push_back({base + " unbounded", "random, rate-unbounded", sys, {}, file, {}});
    problems.push_back({base + " affine", "random, rate-bounded affine", sys, {0, 1}, file, {}});
    problems.push_back({base + " quadratic", "random, rate-bounded quadratic", sys, {0, 1, 2}, file, {}});
  }
  {  // LPVTools' grid-analysis example: the delta commutator on 10 points of [-1, 1].
    lpv::SchedulingParameter delta{"rho", "", {}, -0.1, 0.1};
    for (int k = 0; k < 10; ++k) delta.grid.push_back(-1.0 + 2.0 * k / 9.0);
    const lpv::GriddedLpvSystem H = lpv::GriddedLpvSystem::from_function({delta}, [](const Eigen::VectorXd& r) {
      const double d = r(0);
      Eigen::MatrixXd A = -Eigen::MatrixXd::Identity(2, 2), B(2, 1), C(1, 2), D = Eigen::MatrixXd::Zero(1, 1);
      B << 1.0, d;
      C << d, -1.0;
      return lti::make_state_space(A, B, C, D, {"x_Gd", "x_Gdeltad"}, {"d"}, {"e"});
    });
    const fs::path file = out_dir / "grid_analysis.json";
    lpv::write_lpv_system(H, file);
    problems.push_back({"LPVTools grid analysis, rate-unbounded", "grid analysis", H, {}, file, {}});
    problems.push_back({"LPVTools grid analysis, rate 0.1, [1 d d^2 d^3]", "grid analysis", H, {0, 1, 2, 3}, file, {}});
  }
  const fs::path src = AEROLPV_BENCH_SOURCE_DIR;
  const auto from_file = [](const fs::path& file) {
    return std::make_shared<const lpv::SynthesisProblem>(lpv::read_synthesis_problem(file));
  };
  problems.push_back({"Wu rotation, state feedback, stage 1", "synthesis", {}, {}, {},
                      from_file(src / "tests/fixtures/lpv/rotation_state_feedback.json")});
  problems.push_back({"Wu rotation, output feedback, stage 1", "synthesis", {}, {}, {},
                      from_file(src / "examples/lpv/rotation_problem.json")});
  if (!quick) {
    for (Problem& p : control_study_problems()) problems.push_back(std::move(p));
  }

  json manifest = {{"problems", json::array()}};
  std::vector<Outcome> ours;
  for (size_t i = 0; i < problems.size(); ++i) {
    const Problem& pr = problems[i];
    Outcome o;
    json entry = {{"name", pr.name}};
    if (pr.synthesis == nullptr) {
      o = run_norm(pr, sdp_options, repeats);
      entry["kind"] = "norm";
      entry["system"] = pr.system_file.string();
      entry["powers"] = pr.powers;
      entry["strictness"] = lpv::LpvNormOptions().strictness;
    } else {
      const fs::path sdpa = out_dir / fmt::format("synthesis_{}.dat-s", i);
      o = run_synthesis(pr, sdp_options.backend, repeats, sdpa);
      entry["kind"] = "sdpa";
      entry["sdpa"] = sdpa.string();
    }
    ours.push_back(o);
    manifest["problems"].push_back(entry);
    std::fprintf(stderr, "aerolpv %-58s %-9s %.10g  %3d it  %8.2f ms\n", pr.name.c_str(), o.status.c_str(), o.optimum,
                 o.iterations, 1e3 * o.sdp_s);
  }
  const fs::path manifest_file = out_dir / "manifest.json";
  std::ofstream(manifest_file) << manifest.dump(1) << "\n";

  std::map<std::string, json> theirs;
  if (cvxopt) {
    const std::string cmd = fmt::format("OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 /usr/bin/python3 '{}' '{}' {}",
                                        (src / "bench/sdp_cvxopt.py").string(), manifest_file.string(), cvx_repeats);
    FILE* pipe = popen(cmd.c_str(), "r");
    if (pipe == nullptr) {
      std::fprintf(stderr, "aerolpv_bench_sdp: cannot run %s\n", cmd.c_str());
      return 1;
    }
    std::string text;
    char buf[4096];
    size_t got = 0;
    while ((got = std::fread(buf, 1, sizeof buf, pipe)) > 0) text.append(buf, got);
    if (pclose(pipe) != 0) std::fprintf(stderr, "aerolpv_bench_sdp: the cvxopt script failed\n");
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
      if (line.empty()) continue;
      const json j = json::parse(line);
      theirs[j["name"].get<std::string>()] = j;
    }
  }

  // The table, and the summary over the problems both solved.
  json results = json::array();
  std::vector<double> ratios;
  double worst = 1e300;
  std::string worst_name;
  std::map<std::string, int> status_counts;
  std::printf("| problem | vars | LMIs | aerolpv status | aerolpv optimum | aerolpv SDP ms | aerolpv whole call ms (CPU) | "
              "cvxopt status | cvxopt optimum | cvxopt ms (CPU) | rel. diff | cvxopt / aerolpv |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (size_t i = 0; i < problems.size(); ++i) {
    const Outcome& o = ours[i];
    ++status_counts[o.status];
    json r = {{"name", problems[i].name}, {"family", problems[i].family}, {"status", o.status}, {"detail", o.detail},
              {"optimum", o.optimum}, {"sdp_s", o.sdp_s}, {"whole_cpu_s", o.whole_cpu_s},
              {"iterations", o.iterations}, {"variables", o.variables}, {"lmis", o.lmis}};
    std::string cstat = "-", copt = "-", cms = "-", diff = "-", ratio = "-";
    const auto it = theirs.find(problems[i].name);
    if (it != theirs.end()) {
      const json& c = it->second;
      r["cvxopt"] = c;
      cstat = c["status"].get<std::string>();
      const double ct = c["cpu_s"].get<double>();
      cms = fmt::format("{:.1f}", 1e3 * ct);
      if (c.contains("primal_objective") && c["primal_objective"].is_number()) {
        const double v = c["primal_objective"].get<double>();
        copt = fmt::format("{:.10g}", v);
        const double rel = std::abs(v - o.optimum) / std::max(1.0, std::abs(v));
        diff = fmt::format("{:.1e}", rel);
        r["relative_difference"] = rel;
      }
      // aerolpv's time for the ratio: CPU time of the whole lpv_norm call
      // (nodal H-infinity norms and the certification included) for the
      // norm problems, robust to the load of a shared machine; the stage-1
      // SDP time for the syntheses.
      const double ours_s = problems[i].synthesis == nullptr ? o.whole_cpu_s : o.sdp_s;
      if (ours_s > 0.0) {
        const double q = ct / ours_s;
        ratio = fmt::format("{:.1f}", q);
        r["ratio"] = q;
        if (cstat == "optimal" && o.status == "optimal") {
          ratios.push_back(q);
          if (q < worst) {
            worst = q;
            worst_name = problems[i].name;
          }
        }
      }
    }
    std::printf("| %s | %d | %d | %s | %.10g | %.2f | %.1f | %s | %s | %s | %s | %s |\n", problems[i].name.c_str(),
                o.variables, o.lmis, o.status.c_str(), o.optimum, 1e3 * o.sdp_s, 1e3 * o.whole_cpu_s, cstat.c_str(),
                copt.c_str(), cms.c_str(), diff.c_str(), ratio.c_str());
    results.push_back(r);
  }
  std::string counts;
  for (const auto& [k, v] : status_counts) counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", v, k);
  std::printf("\n%zu problems; aerolpv statuses: %s\n", problems.size(), counts.c_str());
  if (!ratios.empty()) {
    std::printf("cvxopt / aerolpv (cvxopt's solve CPU time / aerolpv's whole-call CPU time, both optimal, %zu problems): "
                "median %.2f, worst %.2f (%s)\n",
                ratios.size(), median(ratios), worst, worst_name.c_str());
  }
  std::ofstream(out_dir / "results.json") << json{{"problems", results},
                                                  {"backend", std::string(sdp::to_string(sdp_options.backend))},
                                                  {"repeats", repeats}, {"cvxopt_repeats", cvx_repeats}}
                                                 .dump(1)
                                          << "\n";
  return 0;
}
