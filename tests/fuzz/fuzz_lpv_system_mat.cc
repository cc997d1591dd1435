// SPDX-License-Identifier: Apache-2.0
// Fuzz target: read_lpv_system_file on a MATLAB .mat file (parsed by
// matio); checks in fuzz_lpv_system.h.
#include "fuzz_lpv_system.h"

// As in fuzz_lpv_mat.cc: matio trusts the sizes in a crafted header, so an
// allocation above 1 GB returns null (as libc does when memory is short)
// instead of aborting under ASan.
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1:max_allocation_size_mb=1024";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return aerolpv::fuzz::read_lpv_system_and_check("system.mat", data, size);
}
