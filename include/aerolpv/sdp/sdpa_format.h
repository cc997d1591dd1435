// SPDX-License-Identifier: Apache-2.0
/// @file
/// Writes an LmiProblem in the SDPA sparse format (`.dat-s`), the exchange
/// format read by CSDP, SDPA, SDPT3 and SeDuMi, so that any problem aerolpv
/// builds can be cross-checked with another solver.
///
/// SDPA's problem is `min c'x  s.t.  sum_i x_i G_i - G_0 >= 0`; an LMI
/// `F_0 + sum_i x_i F_i <= -margin I` becomes `G_0 = F_0 + margin I`,
/// `G_i = -F_i`. Each LMI is one block; entries are the upper triangle,
/// 1-based, as `matrix block row col value`.
#pragma once

#include <filesystem>
#include <iosfwd>

#include "aerolpv/sdp/lmi_problem.h"

namespace aerolpv::sdp {

/// Writes the problem to a stream, with `"` comment lines naming the LMIs.
void write_sdpa(const LmiProblem& problem, std::ostream& out);
/// Writes the problem to a file (atomically); throws OutputError if it cannot.
void write_sdpa(const LmiProblem& problem, const std::filesystem::path& path);

}  // namespace aerolpv::sdp
