// SPDX-License-Identifier: Apache-2.0
// The body shared by the LPV system file targets (fuzz_lpv_system_json,
// fuzz_lpv_system_mat): write the input to a scratch file, read it with
// read_lpv_system_file, and on success check what a validated system
// promises: one node per grid point, every node with the same names and
// the matrix sizes they imply, finite entries, and a mask of the grid's size.
#pragma once

#include <cstddef>
#include <cstdint>

#include "aerolpv/core/error.h"
#include "aerolpv/lpv/lpv_system_file.h"
#include "fuzz_common.h"

namespace aerolpv::fuzz {

inline void check_lpv_system(const lpv::GriddedLpvSystem& s) {
  size_t grid_points = 1;
  for (const auto& p : s.parameters()) {
    FUZZ_CHECK(!p.grid.empty(), "every parameter has grid points");
    FUZZ_CHECK(!(p.rate_min > p.rate_max), "rate_min <= rate_max");
    grid_points *= p.grid.size();
  }
  FUZZ_CHECK(static_cast<size_t>(s.num_nodes()) == grid_points, "one node per grid point");
  FUZZ_CHECK(s.mask().empty() || s.mask().size() == grid_points, "a mask entry per node");
  const Eigen::Index n = s.num_states(), m = s.num_inputs(), p = s.num_outputs();
  for (const auto& node : s.nodes()) {
    FUZZ_CHECK(node.A.rows() == n && node.A.cols() == n && node.B.rows() == n && node.B.cols() == m &&
                   node.C.rows() == p && node.C.cols() == n && node.D.rows() == p && node.D.cols() == m,
               "node matrices sized by the names");
    FUZZ_CHECK(node.A.allFinite() && node.B.allFinite() && node.C.allFinite() && node.D.allFinite(),
               "finite node matrices");
  }
}

inline int read_lpv_system_and_check(const char* file_name, const uint8_t* data, size_t size) {
  const auto file = scratch_dir() / file_name;
  write_bytes(file, data, size);
  try {
    check_lpv_system(lpv::read_lpv_system_file(file));
  } catch (const Error&) {
    // the documented answer to bad data
  }
  return 0;
}

}  // namespace aerolpv::fuzz
