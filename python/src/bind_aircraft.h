// SPDX-License-Identifier: Apache-2.0
/// @file
/// The aircraft as the bindings hold it: a shared, immutable aerolpv::Aircraft
/// (one copy of the tables for every model and thread), bound to Python as
/// `aerolpv.Aircraft`.
#pragma once

#include "bind_common.h"

namespace aerolpv::python {

/// `aerolpv.Aircraft`: a handle on an immutable aircraft.
struct AircraftHandle {
  AircraftPtr ptr;
  const Aircraft& get() const { return *ptr; }
};

}  // namespace aerolpv::python
