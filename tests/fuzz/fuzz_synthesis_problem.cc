// SPDX-License-Identifier: Apache-2.0
// Fuzz target: read_synthesis_problem (the JSON problem of `aerolpv
// lpv-synthesize`): the plant inline or in a file, weight blocks, sums,
// channels, controller kind, bases and options. A plant file named in the
// input is looked up next to the problem, in the scratch directory, which
// holds a small plant, "plant.json" (the seeds use it); names with a '/'
// are skipped, so that the target reads no file outside its directory.
// On success: the generalized plant holds the promises checked in
// fuzz_lpv_system.h, and every basis text was parsed.
#include <string>

#include <nlohmann/json.hpp>

#include "aerolpv/lpv/synthesis_problem.h"
#include "fuzz_lpv_system.h"

namespace {

// A 2-state, 2-input, 2-output plant on 3 grid points with a rate bound.
void write_plant(const std::filesystem::path& path) {
  using aerolpv::lpv::GriddedLpvSystem;
  aerolpv::lpv::SchedulingParameter rho{"rho", "rad", {-1.0, 0.0, 1.0}, -2.0, 2.0};
  const GriddedLpvSystem plant = GriddedLpvSystem::from_function({rho}, [](const Eigen::VectorXd& r) {
    Eigen::MatrixXd A(2, 2), B(2, 2), C(2, 2), D = Eigen::MatrixXd::Zero(2, 2);
    A << -1.0, r(0), 0.0, -2.0;
    B << 1.0, 0.0, 0.0, 1.0;
    C << 1.0, 0.0, 0.0, 1.0 + 0.5 * r(0);
    return aerolpv::lti::make_state_space(A, B, C, D, {"x1", "x2"}, {"d", "u"}, {"e", "y"});
  });
  aerolpv::lpv::write_lpv_system(plant, path);
}

bool names_only_local_files(const nlohmann::json& j) {
  if (!j.is_object() || !j.contains("plant") || !j["plant"].is_object() || !j["plant"].contains("file")) return true;
  const nlohmann::json& f = j["plant"]["file"];
  return !f.is_string() || f.get<std::string>().find('/') == std::string::npos;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fz = aerolpv::fuzz;
  static const bool plant_written = [] {
    write_plant(fz::scratch_dir() / "plant.json");
    return true;
  }();
  (void)plant_written;
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded() || !names_only_local_files(j)) return 0;
  const auto file = fz::scratch_dir() / "problem.json";
  fz::write_bytes(file, data, size);
  try {
    const aerolpv::lpv::SynthesisProblem p = aerolpv::lpv::read_synthesis_problem(file);
    fz::check_lpv_system(p.plant);
    FUZZ_CHECK(p.options.x_basis.size() == p.x_basis.size() && p.options.y_basis.size() == p.y_basis.size(),
               "one parsed function per basis text");
  } catch (const aerolpv::Error&) {
    // the documented answer to bad data
  }
  return 0;
}
