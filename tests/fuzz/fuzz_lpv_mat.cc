// Fuzz target: read_lpv_mat (an LPV export as a MATLAB .mat file, parsed by
// matio); checks in fuzz_lpv_export.h.
#include "aerolpv/io/mat_export.h"
#include "fuzz_lpv_export.h"

// matio trusts the sizes in a variable's header: a crafted file makes it
// calloc tens of GB (found by this target after a few seconds). In a normal
// process that calloc fails, matio reports the variable missing and
// read_lpv_mat throws DataError (tests/reliability/fuzz_regressions_test.cc);
// ASan's allocator would abort instead, so here it returns null like libc.
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return aerolpv::fuzz::read_export_and_check(
      "export.mat", [](const auto& f) { return aerolpv::read_lpv_mat(f); }, data, size);
}
