// SPDX-License-Identifier: Apache-2.0
/// @file
/// The CLI's names for the library's started program (io/started_program.h),
/// which moved there so that the reproduction study can start its figure
/// script itself (studies/marcos_balas_2001/figures.h).
#pragma once

#include "aerolpv/io/started_program.h"

namespace aerolpv::cli {

using aerolpv::spawn_argv;
using aerolpv::StartedProgram;
using aerolpv::wait_for_exit;

}  // namespace aerolpv::cli
