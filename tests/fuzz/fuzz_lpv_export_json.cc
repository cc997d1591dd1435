// SPDX-License-Identifier: Apache-2.0
// Fuzz target: read_lpv_export_json (the JSON form of an LPV export, read
// back by the Python package's read_lpv_export); checks in fuzz_lpv_export.h.
#include "fuzz_lpv_export.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return aerolpv::fuzz::read_export_and_check(
      "export.json", [](const auto& f) { return aerolpv::read_lpv_export_json(f); }, data, size);
}
