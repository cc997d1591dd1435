// SPDX-License-Identifier: Apache-2.0
// Fuzz target: read_lpv_mat (an LPV export as a MATLAB .mat file, parsed by
// matio); checks in fuzz_lpv_export.h.
#include "aerolpv/io/mat_export.h"
#include "fuzz_lpv_export.h"

// matio trusts the sizes in a variable's header: a crafted file of 3 kB
// makes it calloc 6.7 or 27 GB (found by this target within seconds). In a
// normal process such a calloc fails (or maps lazily), matio reports the
// variable missing and read_lpv_mat throws DataError
// (tests/reliability/fuzz_regressions_test.cc). Under ASan it would abort,
// or poison gigabytes of shadow memory for seconds, so this target makes
// every allocation above 1 GB return null, as libc does when memory is
// short; libFuzzer's RSS limit still catches memory that is really used.
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1:max_allocation_size_mb=1024";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return aerolpv::fuzz::read_export_and_check(
      "export.mat", [](const auto& f) { return aerolpv::read_lpv_mat(f); }, data, size);
}
