// SPDX-License-Identifier: Apache-2.0
// The body shared by the LPV export reader targets (fuzz_lpv_export_json,
// fuzz_lpv_mat): write the input to a scratch file, read it, and on success
// check what a validated export promises: a grid, and one A, B, x_eq, u_eq
// and mask entry per grid point.
#pragma once

#include <cstddef>
#include <cstdint>

#include "aerolpv/core/error.h"
#include "aerolpv/io/lpv_export.h"
#include "fuzz_common.h"

namespace aerolpv::fuzz {

template <class Read>
int read_export_and_check(const char* file_name, Read read, const uint8_t* data, size_t size) {
  const auto file = scratch_dir() / file_name;
  write_bytes(file, data, size);
  try {
    const LpvExport e = read(file);
    FUZZ_CHECK(e.size() > 0, "a validated export has a grid");
    FUZZ_CHECK(e.a.size() == e.size() && e.b.size() == e.size() && e.x_eq.size() == e.size() &&
                   e.u_eq.size() == e.size() && e.mask.size() == e.size(),
               "one A, B, x_eq, u_eq and mask entry per grid point");
  } catch (const Error&) {
    // the documented answer to bad data
  }
  return 0;
}

}  // namespace aerolpv::fuzz
