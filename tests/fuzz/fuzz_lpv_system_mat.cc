// SPDX-License-Identifier: Apache-2.0
// Fuzz target: read_lpv_system_file on a MATLAB .mat file (parsed by
// matio); checks in fuzz_lpv_system.h.
#include "fuzz_lpv_system.h"

// As in fuzz_lpv_mat.cc: matio trusts the sizes in a crafted header, so a
// large allocation returns null (as libc does when memory is short) instead
// of aborting under ASan. The limit is 64 MB here, not 1 GB: ASan fills a
// freshly calloc'ed large block, and matio's callocs of hundreds of MB from
// a 2 kB file took 1-7 s each under ASan (libFuzzer timeouts in the first
// runs; 46 ms and a DataError in the normal build). An LPV system file of
// 64 MB is far beyond what the toolkit writes.
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1:max_allocation_size_mb=64";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return aerolpv::fuzz::read_lpv_system_and_check("system.mat", data, size);
}
