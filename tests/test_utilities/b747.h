// SPDX-License-Identifier: Apache-2.0
/// @file
/// The built-in B747 loaded once for all tests, from the repository's data/.
#pragma once

#include <memory>

#include "aerolpv/model/aircraft.h"

namespace aerolpv::test {

/// The repository's data/b747, loaded on first use.
const std::shared_ptr<const Aircraft>& b747();

}  // namespace aerolpv::test
