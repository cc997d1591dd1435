// SPDX-License-Identifier: Apache-2.0
/// @file
/// Loading an aircraft (description JSON plus tables) from a data directory,
/// and finding the built-in Boeing 747 data with no configuration. The
/// tables are the Hanke build-up's (aircraft/hanke747/hanke_aero.h).
#pragma once

#include <filesystem>
#include <string>

#include "aerolpv/model/aircraft.h"

namespace aerolpv {

/// The directory that holds the built-in data (it has `b747/aircraft.json`).
/// Search order: the environment variable `AEROLPV_DATA_DIR`;
/// `../share/aerolpv/data` next to the running executable (so a relocated
/// install, e.g. an unpacked .deb, uses its own data); the data directory of
/// the install prefix configured at build time; the source tree the library
/// was built from.
/// @throws DataError listing the places tried if none has the data.
std::filesystem::path default_data_dir();

/// Loads `<aircraft_dir>/aircraft.json` and every table it names, validating
/// each (see table_csv.h) and checking that every required field is present,
/// finite and in range.
/// @throws DataError naming the file (and line or field) of the first problem.
Aircraft load_aircraft(const std::filesystem::path& aircraft_dir);

/// The built-in Boeing 747-100/200: `load_aircraft(default_data_dir() / "b747")`,
/// or from `data_dir_override / "b747"` when the override is not empty.
Aircraft load_b747(const std::filesystem::path& data_dir_override = {});

}  // namespace aerolpv
