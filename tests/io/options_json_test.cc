// SPDX-License-Identifier: Apache-2.0
// The option schema (core/options_schema.h, core/options_json.h) on the real
// Options structs: JSON round trip, validation that names the field, unknown
// keys and wrong types rejected.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/options_json.h"
#include "aerolpv/lpv/lpv_norm.h"
#include "aerolpv/lpv/lpv_synthesis.h"

namespace aerolpv {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(OptionsJson, RoundTripKeepsEveryField) {
  lpv::SynthesisOptions o;
  o.backoff = 0.02;
  o.same_basis_for_y = false;
  o.sdp.gap_tolerance = 1e-6;
  o.sdp.max_iterations = 77;
  o.sdp.sdpa_path = "/tmp/x.dat-s";
  const nlohmann::json j = options_to_json(o);
  EXPECT_EQ(j["backoff"], 0.02);
  EXPECT_EQ(j["sdp"]["max_iterations"], 77);
  EXPECT_EQ(j["sdp"]["sdpa_path"], "/tmp/x.dat-s");
  lpv::SynthesisOptions back;
  options_from_json(j, &back, "synthesis");
  EXPECT_EQ(back.backoff, 0.02);
  EXPECT_FALSE(back.same_basis_for_y);
  EXPECT_EQ(back.sdp.gap_tolerance, 1e-6);
  EXPECT_EQ(back.sdp.max_iterations, 77);
  EXPECT_EQ(back.sdp.sdpa_path, "/tmp/x.dat-s");
  EXPECT_EQ(options_to_json(back), j);
}

TEST(OptionsJson, AbsentFieldsKeepTheirValues) {
  lpv::SynthesisOptions o;
  options_from_json(nlohmann::json{{"sdp", {{"verbose", true}}}}, &o, "synthesis");
  EXPECT_TRUE(o.sdp.verbose);
  EXPECT_EQ(o.backoff, lpv::SynthesisOptions{}.backoff);
  EXPECT_EQ(o.sdp.gap_tolerance, sdp::SdpOptions{}.gap_tolerance);
}

TEST(OptionsJson, ErrorsNameTheFieldTheValueAndTheRange) {
  lpv::SynthesisOptions o;
  EXPECT_EQ(error_of([&] { options_from_json(nlohmann::json{{"backoff", -1}}, &o, "synthesis"); }),
            "synthesis.backoff = -1 must be a number in [0, 10]");
  EXPECT_EQ(error_of([&] { options_from_json(nlohmann::json{{"sdp", {{"gap_tolerance", 0}}}}, &o, "synthesis"); }),
            "synthesis.sdp.gap_tolerance = 0 must be a number in (0, 0.5]");
  EXPECT_EQ(error_of([&] { options_from_json(nlohmann::json{{"sdp", {{"max_iterations", 2.5}}}}, &o, "s"); }),
            "s.sdp.max_iterations = 2.5 must be an integer in [1, 100000]");
  EXPECT_EQ(error_of([&] { options_from_json(nlohmann::json{{"backoff", "big"}}, &o, "s"); }),
            "s.backoff = \"big\" must be a number in [0, 10]");
  EXPECT_EQ(error_of([&] { options_from_json(nlohmann::json{{"same_basis_for_y", 1}}, &o, "s"); }),
            "s.same_basis_for_y = 1 must be true or false");
  const std::string unknown = error_of([&] { options_from_json(nlohmann::json{{"back_off", 0.1}}, &o, "s"); });
  EXPECT_NE(unknown.find("unknown option 's.back_off'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("backoff"), std::string::npos) << unknown;
  EXPECT_NE(error_of([&] { options_from_json(nlohmann::json{{"sdp", 3}}, &o, "s"); }).find("s.sdp must be a JSON object"),
            std::string::npos);
  // A failed read names the field; the struct keeps valid values only for the fields read before.
  EXPECT_EQ(o.backoff, lpv::SynthesisOptions{}.backoff);
}

TEST(OptionsSchema, ValidationGuardsTheSolvers) {
  lpv::SynthesisOptions o;
  o.sdp.variable_bound = std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of([&] { validate_options(o, "synthesis options"); }),
            "synthesis options.sdp.variable_bound = inf is outside (0, 1e+15]");
  lpv::LpvNormOptions n;
  n.strictness = std::nan("");
  EXPECT_EQ(error_of([&] { validate_options(n, "LPV norm options"); }),
            "LPV norm options.strictness = nan is outside [0, 1]");
}

}  // namespace
}  // namespace aerolpv
