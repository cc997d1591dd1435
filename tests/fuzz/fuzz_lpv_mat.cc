// Fuzz target: read_lpv_mat (an LPV export as a MATLAB .mat file, parsed by
// matio). On success the export has passed the reader's size and class
// checks: a non-empty grid and one A and B per grid point.
#include "aerolpv/core/error.h"
#include "aerolpv/io/mat_export.h"
#include "fuzz_common.h"

// matio trusts the sizes in a variable's header: a crafted file makes it
// calloc tens of GB (found by this target after a few seconds). In a normal
// process that calloc fails, matio reports the variable missing and
// read_lpv_mat throws DataError (tests/reliability/fuzz_regressions_test.cc);
// ASan's allocator would abort instead, so here it returns null like libc.
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1"; }

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = aerolpv::fuzz::scratch_dir() / "export.mat";
  aerolpv::fuzz::write_bytes(file, data, size);
  try {
    const aerolpv::LpvExport e = aerolpv::read_lpv_mat(file);
    FUZZ_CHECK(e.size() > 0, "a validated export has a grid");
    FUZZ_CHECK(e.a.size() == e.size() && e.b.size() == e.size() && e.x_eq.size() == e.size() &&
                   e.u_eq.size() == e.size() && e.mask.size() == e.size(),
               "one A, B, x_eq, u_eq and mask entry per grid point");
  } catch (const aerolpv::Error&) {
    // the documented answer to bad data
  }
  return 0;
}
