// SPDX-License-Identifier: Apache-2.0
#include "test_utilities/b747.h"

#include "aerolpv/aircraft/aircraft_loader.h"

namespace aerolpv::test {

const std::shared_ptr<const Aircraft>& b747() {
  static const std::shared_ptr<const Aircraft> aircraft =
      std::make_shared<const Aircraft>(load_aircraft(std::filesystem::path(AEROLPV_TEST_DATA_DIR) / "b747"));
  return aircraft;
}

}  // namespace aerolpv::test
