// SPDX-License-Identifier: Apache-2.0
/// @file
/// The five JSBSim jets of the reference data (tests/fixtures/jsbsim_reference)
/// and the properties each reference run fixed (its flight controls removed),
/// shared by the JSBSim comparison tests.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace aerolpv::test {

struct ReferenceJet {
  const char* name;
  std::map<std::string, double> given;  ///< properties the reference run fixed
};

inline const std::vector<ReferenceJet>& reference_jets() {
  static const std::vector<ReferenceJet> kJets = {
      {"737", {}},
      {"B747", {}},
      {"A320", {}},
      {"MD11", {}},
      {"f16", {{"fcs/lef-pos-rad", 0.0}, {"fcs/flaperon-mix-rad", 0.0}}},
  };
  return kJets;
}

}  // namespace aerolpv::test
