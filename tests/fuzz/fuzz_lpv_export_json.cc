// Fuzz target: read_lpv_export_json (the JSON form of an LPV export, read
// back by the Python package's read_lpv_export). On success the export has
// passed LpvExport::Validate: a non-empty increasing grid and per-point
// arrays of the grid's size.
#include "aerolpv/core/error.h"
#include "aerolpv/io/lpv_export.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = aerolpv::fuzz::scratch_dir() / "export.json";
  aerolpv::fuzz::write_bytes(file, data, size);
  try {
    const aerolpv::LpvExport e = aerolpv::read_lpv_export_json(file);
    FUZZ_CHECK(e.size() > 0, "a validated export has a grid");
    FUZZ_CHECK(e.a.size() == e.size() && e.b.size() == e.size() && e.x_eq.size() == e.size() &&
                   e.u_eq.size() == e.size() && e.mask.size() == e.size(),
               "one A, B, x_eq, u_eq and mask entry per grid point");
  } catch (const aerolpv::Error&) {
    // the documented answer to bad data
  }
  return 0;
}
