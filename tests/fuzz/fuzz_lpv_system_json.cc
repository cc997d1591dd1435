// SPDX-License-Identifier: Apache-2.0
// Fuzz target: read_lpv_system_file on a .json file (the gridded LPV system
// of `aerolpv lpv-norm` and the controller of `lpv-synthesize`); checks in
// fuzz_lpv_system.h.
#include "fuzz_lpv_system.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return aerolpv::fuzz::read_lpv_system_and_check("system.json", data, size);
}
