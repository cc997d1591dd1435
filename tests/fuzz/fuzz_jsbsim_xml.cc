// SPDX-License-Identifier: Apache-2.0
// Fuzz target: a JSBSim aircraft definition (aircraft/NAME/NAME.xml) through
// load_jsbsim_aircraft(). The loader reads from the file system, so the
// input is written as <scratch>/aircraft/fuzzjet/fuzzjet.xml next to a small
// Engines/ folder of our own (the importer tests' toy turbine engine as "fan", and a direct thruster
// "direct", written once; the seeds in corpus/jsbsim_xml/ use them).
//
// The loader opens the engine and thruster files the input names (the
// `file` attributes, JSBSim's search: Engines/, engine/, the aircraft folder,
// ../../engine/). An input with a `file` attribute that is absolute or holds
// ".." is skipped, so the fuzzer reads no file of the machine's; the check
// parses the input as the loader does (pugixml, so entities are decoded).
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <pugixml.hpp>

#include "aerolpv/aircraft/jsbsim_loader.h"
#include "aerolpv/core/error.h"
#include "../aircraft/jsbsim_toy_aircraft.h"  // the toy turbine engine of the importer tests
#include "fuzz_common.h"

namespace {

namespace fs = std::filesystem;


const fs::path& aircraft_file() {
  static const fs::path file = [] {
    const fs::path dir = aerolpv::fuzz::scratch_dir() / "aircraft" / "fuzzjet";
    fs::create_directories(dir / "Engines");
    std::ofstream(dir / "Engines" / "fan.xml") << aerolpv::test::toy_engine_xml();
    std::ofstream(dir / "Engines" / "direct.xml") << "<?xml version=\"1.0\"?>\n<direct name=\"Direct\">\n</direct>\n";
    return dir / "fuzzjet.xml";
  }();
  return file;
}

/// True when some `file` attribute of the document could name a file
/// outside the scratch folder.
bool names_outside_file(const uint8_t* data, size_t size) {
  pugi::xml_document doc;
  if (!doc.load_buffer(data, size, pugi::parse_default, pugi::encoding_auto)) return false;  // the loader refuses it
  for (const pugi::xpath_node& n : doc.select_nodes("//@file")) {
    const std::string v = n.attribute().value();
    if (v.find("..") != std::string::npos || fs::path(v).is_absolute() || v.find('~') != std::string::npos ||
        v.find('\\') != std::string::npos) {
      return true;
    }
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const fs::path& file = aircraft_file();
  if (names_outside_file(data, size)) return -1;  // not added to the corpus
  aerolpv::fuzz::write_bytes(file, data, size);
  try {
    const aerolpv::Aircraft ac = aerolpv::load_jsbsim_aircraft(file);
    FUZZ_CHECK(ac.params.mass_kg > 0 && ac.params.wing_area_m2 > 0, "validated mass and area");
    FUZZ_CHECK(ac.params.engines >= 1, "at least one engine");
  } catch (const aerolpv::Error&) {
    // the documented answer to bad data
  }
  return 0;
}
